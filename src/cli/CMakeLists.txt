file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(asymov ${cli_sources})
target_link_libraries(asymov PRIVATE asymov_core CLI11::CLI11 fmt::fmt)
# Each layer that brings subcommands links here once it exists.
foreach(lib asymov_pddl asymov_task asymov_geometry asymov_motion asymov_io asymov_hybrid asymov_post)
  if(TARGET ${lib})
    target_link_libraries(asymov PRIVATE ${lib})
  endif()
endforeach()
