# Tests of the viewer page (viewer/): the replay model under node's test runner, the C++ export
# (GoogleTest), and the generated pages in Debian's headless Chromium
# (viewer/test/browser.test.mjs). The browser tests exit 77, reported as skipped, when
# /usr/bin/chromium is absent on a developer machine; with CI=true they fail instead.
find_package(nlohmann_json 3.11 REQUIRED)
asymov_add_test(viewer_html_export_test SOURCES html_export_test.cpp LIBS asymov_io nlohmann_json::nlohmann_json)
add_dependencies(viewer_html_export_test asymov)

if(NOT ASYMOV_HAVE_VIEWER)
  message(STATUS "viewer: node/npm missing, the viewer's node and browser tests are not registered")
  return()
endif()

set(viewer_dir ${ASYMOV_SOURCE_DIR}/viewer)
add_test(NAME viewer.replay_model
         COMMAND ${ASYMOV_NODE_EXECUTABLE} --test ${viewer_dir}/test/replay.test.mjs)

foreach(scenario world replay solution big)
  add_test(NAME viewer.browser.${scenario}
           COMMAND ${ASYMOV_NODE_EXECUTABLE} ${viewer_dir}/test/browser.test.mjs ${scenario}
                   --asymov $<TARGET_FILE:asymov> --source ${ASYMOV_SOURCE_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/${scenario})
  set_tests_properties(viewer.browser.${scenario} PROPERTIES
    ENVIRONMENT "ASYMOV_NODE_MODULES=${ASYMOV_VIEWER_NODE_MODULES}"
    SKIP_RETURN_CODE 77
    TIMEOUT 180
    # One Chromium at a time: the machine has two cores.
    RESOURCE_LOCK chromium)
endforeach()
# Frame times are measured: nothing else runs meanwhile.
set_tests_properties(viewer.browser.big PROPERTIES RUN_SERIAL ON)
