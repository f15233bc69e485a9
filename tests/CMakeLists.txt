# What every test may use (support/): running the program (run_program.hpp) and temporary files
# (temp_dir.hpp), included as "support/...".
add_library(asymov_test_support STATIC support/run_program.cpp support/temp_dir.cpp)
target_include_directories(asymov_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asymov_test_support PUBLIC GTest::gtest)
target_compile_definitions(asymov_test_support PRIVATE ASYMOV_BINARY="$<TARGET_FILE:asymov>")

# asymov_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable; each test case is a ctest test.
# Tests find bundled data through ASYMOV_SOURCE_DIR; they run the program through support/run_program.hpp.
function(asymov_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} asymov_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ASYMOV_SOURCE_DIR="${ASYMOV_SOURCE_DIR}")
  # Several tests run the program itself; build it first.
  add_dependencies(${name} asymov)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(layer support core pddl task geometry motion io hybrid post cli e2e viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The size rules of docs/architecture.md: no function in src/ over 100 lines, no file over 800.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME style.sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_sizes.py
                                  ${PROJECT_SOURCE_DIR}/src)
