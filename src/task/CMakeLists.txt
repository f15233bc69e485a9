file(GLOB task_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asymov_task ${task_sources})
target_link_libraries(asymov_task PUBLIC asymov_pddl asymov_core)
