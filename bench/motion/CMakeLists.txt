# grasp_node_bench: the samples, IK solves, collision checks and time of one grasp∩placement node of
# the Panda (examples/panda-table). ik_bench: motion/ik's damped least squares against Orocos KDL's
# solvers on the Panda's arm (liborocos-kdl-dev, scripts/packages.txt). Not run by ctest.
if(TARGET asymov_io AND TARGET asymov_motion)
  add_executable(grasp_node_bench grasp_node_bench.cpp)
  target_link_libraries(grasp_node_bench PRIVATE asymov_io asymov_motion asymov_geometry CLI11::CLI11 fmt::fmt)
  target_compile_definitions(grasp_node_bench PRIVATE ASYMOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  find_package(orocos_kdl REQUIRED)
  add_executable(ik_bench ik_bench.cpp)
  target_include_directories(ik_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(ik_bench PRIVATE asymov_io asymov_motion asymov_geometry ${orocos_kdl_LIBRARIES} CLI11::CLI11 fmt::fmt)
  target_compile_definitions(ik_bench PRIVATE ASYMOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# motion_bench: our roadmap against OMPL's PRM and RRTConnect on the same FCL-checked scenes,
# and our collision-check rate against raw FCL. Not run by ctest (see the program's header).
if(NOT TARGET asymov_motion OR NOT TARGET asymov_geometry OR NOT TARGET asymov::ompl)
  return()
endif()
find_package(fcl REQUIRED)
add_executable(motion_bench motion_bench.cpp ompl_baseline.cpp fcl_raw.cpp)
target_link_libraries(motion_bench PRIVATE asymov_motion asymov_geometry asymov::ompl fcl fmt::fmt)
