# Post-processing of a hybrid solution: trajectory extraction, shortcutting, coordination of the
# robots in time and the independent fine re-check; the result file of `asymov solve` and its
# viewer content (report.cpp). Uses only the header-only data of the hybrid layer
# (hybrid/solution.hpp, hybrid/action_kinds.hpp, the PlannerResult struct of hybrid/planner.hpp):
# it does not link asymov_hybrid.
find_package(nlohmann_json 3.11 REQUIRED)
file(GLOB post_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asymov_post ${post_sources})
target_include_directories(asymov_post PUBLIC ${ASYMOV_SOURCE_DIR}/src)
target_link_libraries(asymov_post PUBLIC asymov_io asymov_motion asymov_geometry asymov_core
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
