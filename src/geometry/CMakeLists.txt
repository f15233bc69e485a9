# The geometric layer: shapes, robots and kinematics, the world model, composition, collision
# and distance queries. FCL is an implementation detail: no FCL header in a public header.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)

add_library(asymov_geometry
  collision.cpp
  collision_geometry.cpp
  composed_robot.cpp
  contact.cpp
  pose.cpp
  robot.cpp
  shape.cpp
  world.cpp)
target_link_libraries(asymov_geometry PUBLIC asymov_core Eigen3::Eigen PRIVATE fcl)
