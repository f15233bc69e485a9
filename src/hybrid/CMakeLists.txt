file(GLOB hybrid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asymov_hybrid ${hybrid_sources})
target_link_libraries(asymov_hybrid PUBLIC asymov_io asymov_motion asymov_task asymov_pddl asymov_core)
# The roadmaps file (kept_roadmaps.cpp) is JSON.
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(asymov_hybrid PRIVATE nlohmann_json::nlohmann_json)
