file(GLOB pddl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asymov_pddl ${pddl_sources})
target_link_libraries(asymov_pddl PUBLIC asymov_core)
