add_library(asymov_core
  error.cpp
  log.cpp
  memory.cpp
  rng.cpp
  statistics.cpp
  stop_condition.cpp)
target_include_directories(asymov_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(asymov_core PUBLIC fmt::fmt PRIVATE spdlog::spdlog)
