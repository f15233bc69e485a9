# One test executable per *_test.cpp file, so that each part of the layer builds on its own.
file(GLOB task_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${task_tests})
  get_filename_component(name ${src} NAME_WE)
  asymov_add_test(task_${name} SOURCES ${src} LIBS asymov_task)
endforeach()
