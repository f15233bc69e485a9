# The motion layer: configuration spaces, local planner, roadmaps and their growth, lazy
# validation, shortcutting, IK. OMPL is a private dependency (GNAT nearest neighbours, in
# nearest_neighbors.cpp only); its headers never reach our public headers.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# OMPL 1.5.2 on Debian: the config sets variables only, OMPL_LIBRARIES names Boost libraries
# that are not installed, and OMPL_INCLUDE_DIRS contains /usr/include (harmful as -isystem).
# Wrap libompl.so alone in an imported target (docs/motion.md, "OMPL packaging").
if(NOT TARGET asymov::ompl)
  find_package(ompl REQUIRED)
  find_library(ASYMOV_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH)
  if(NOT ASYMOV_OMPL_LIBRARY)
    message(FATAL_ERROR "libompl.so not found in ${OMPL_LIBRARY_DIRS}")
  endif()
  add_library(asymov::ompl SHARED IMPORTED GLOBAL)
  set_target_properties(asymov::ompl PROPERTIES
    IMPORTED_LOCATION ${ASYMOV_OMPL_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OMPL_INCLUDE_DIR}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OMPL_INCLUDE_DIR})
  target_link_libraries(asymov::ompl INTERFACE Eigen3::Eigen)
  message(STATUS "OMPL ${OMPL_VERSION}: ${ASYMOV_OMPL_LIBRARY}")
endif()

set(motion_sources
  cartesian_path.cpp
  certify.cpp
  config_space.cpp
  graph_search.cpp
  ik.cpp
  k_prm.cpp
  lazy_validation.cpp
  motion_query.cpp
  motion_validator.cpp
  nearest_neighbors.cpp
  path.cpp
  roadmap.cpp
  roadmap_grower.cpp
  sampler.cpp
  shortcut.cpp
  visibility_prm.cpp)

add_library(asymov_motion ${motion_sources})
target_link_libraries(asymov_motion
  PUBLIC asymov_core Eigen3::Eigen
  PRIVATE asymov::ompl fmt::fmt)

# The glue to the geometry layer (robot spaces and checkers, obstacles, grasp∩placement).
if(TARGET asymov_geometry)
  target_sources(asymov_motion PRIVATE grasp_sampler.cpp robot_adapter.cpp)
  target_link_libraries(asymov_motion PUBLIC asymov_geometry)
endif()
