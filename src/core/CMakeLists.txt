# The commit the build comes from (core/provenance.hpp), written at every build when it changed.
set(ASYMOV_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(asymov_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${ASYMOV_BUILD_INFO} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${ASYMOV_BUILD_INFO}
  COMMENT "asymov: the commit of the build")

add_library(asymov_core
  error.cpp
  log.cpp
  memory.cpp
  provenance.cpp
  rng.cpp
  statistics.cpp
  stop_condition.cpp
  ${ASYMOV_BUILD_INFO})
add_dependencies(asymov_core asymov_build_info)
target_include_directories(asymov_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(asymov_core PUBLIC fmt::fmt PRIVATE spdlog::spdlog)
