# asymov_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable; each test case is a ctest test.
# Tests find bundled data through ASYMOV_SOURCE_DIR and the program through ASYMOV_BINARY.
function(asymov_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ASYMOV_SOURCE_DIR="${ASYMOV_SOURCE_DIR}"
    ASYMOV_BINARY="$<TARGET_FILE:asymov>")
  # Several tests run the program itself; build it first.
  add_dependencies(${name} asymov)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(layer core pddl task geometry motion io hybrid post cli e2e viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
