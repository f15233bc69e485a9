file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${io_tests})
  get_filename_component(name ${src} NAME_WE)
  asymov_add_test(io_${name} SOURCES ${src} LIBS asymov_io)
endforeach()
# The end-to-end test runs the asymov program.
if(TARGET io_check_command_test)
  add_dependencies(io_check_command_test asymov)
endif()
