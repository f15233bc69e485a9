file(GLOB hybrid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asymov_hybrid ${hybrid_sources})
target_link_libraries(asymov_hybrid PUBLIC asymov_io asymov_motion asymov_task asymov_pddl asymov_core)
