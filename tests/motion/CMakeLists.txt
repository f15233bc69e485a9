# One test executable per *_test.cpp; disc_world.hpp holds the shared analytic test scenes.
file(GLOB motion_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${motion_tests})
  get_filename_component(name ${src} NAME_WE)
  asymov_add_test(motion_${name} SOURCES ${src} LIBS asymov_motion)
endforeach()
