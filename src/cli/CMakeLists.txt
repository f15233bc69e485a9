# The command line's option handling, a library so that tests can parse command lines in process:
# the classical search options, the hybrid planner options shared by solve and bench, -v/-q.
add_library(asymov_cli
  planner_options.cpp
  search_options.cpp
  verbosity.cpp)
target_link_libraries(asymov_cli PUBLIC asymov_hybrid asymov_task asymov_core CLI11::CLI11 PRIVATE fmt::fmt)

# The program: main.cpp, one cmd_<name>.cpp per subcommand (each registers itself), solve_common.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solve_common.cpp)
add_executable(asymov ${cli_sources})
target_link_libraries(asymov PRIVATE asymov_cli asymov_core CLI11::CLI11 fmt::fmt)
# Each layer that brings subcommands links here once it exists.
foreach(lib asymov_pddl asymov_task asymov_geometry asymov_motion asymov_io asymov_hybrid asymov_post)
  if(TARGET ${lib})
    target_link_libraries(asymov PRIVATE ${lib})
  endif()
endforeach()
