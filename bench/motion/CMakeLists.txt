# motion_bench: our roadmap against OMPL's PRM and RRTConnect on the same FCL-checked scenes,
# and our collision-check rate against raw FCL. Not run by ctest (see the program's header).
if(NOT TARGET asymov_motion OR NOT TARGET asymov_geometry OR NOT TARGET asymov::ompl)
  return()
endif()
find_package(fcl REQUIRED)
add_executable(motion_bench motion_bench.cpp ompl_baseline.cpp fcl_raw.cpp)
target_link_libraries(motion_bench PRIVATE asymov_motion asymov_geometry asymov::ompl fcl fmt::fmt)
