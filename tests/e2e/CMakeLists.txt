# End-to-end tests: run the real asymov program on the bundled inputs.
file(GLOB e2e_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${e2e_tests})
  get_filename_component(name ${src} NAME_WE)
  asymov_add_test(e2e_${name} SOURCES ${src} LIBS asymov_task)
endforeach()
