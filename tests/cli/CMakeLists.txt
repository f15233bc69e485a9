# The command line's option handling, parsed in process (no program run).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${cli_tests})
  get_filename_component(name ${src} NAME_WE)
  asymov_add_test(cli_${name} SOURCES ${src} LIBS asymov_cli)
endforeach()
