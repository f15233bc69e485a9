# File formats: the YAML world loader (every error with file:line), the URDF loader and triangle
# mesh readers (assimp, an implementation detail of mesh_reader.cpp).
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)

# URDF: urdfdom (Debian: liburdfdom-dev) and tinyxml2 (libtinyxml2-dev), each behind one imported
# target. Debian 12 ships urdfdom's CMake config (targets urdfdom::urdfdom_model, needing
# console_bridge and urdfdom_headers) and a pkg-config file; either will do.
if(NOT TARGET asymov::urdfdom)
  find_package(urdfdom CONFIG QUIET)
  add_library(asymov::urdfdom INTERFACE IMPORTED)
  if(TARGET urdfdom::urdfdom_model)
    target_link_libraries(asymov::urdfdom INTERFACE urdfdom::urdfdom_model)
  else()
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
    target_link_libraries(asymov::urdfdom INTERFACE PkgConfig::URDFDOM)
  endif()
endif()
if(NOT TARGET asymov::tinyxml2)
  find_package(tinyxml2 CONFIG QUIET)
  add_library(asymov::tinyxml2 INTERFACE IMPORTED)
  if(TARGET tinyxml2::tinyxml2)
    target_link_libraries(asymov::tinyxml2 INTERFACE tinyxml2::tinyxml2)
  else()
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
    target_link_libraries(asymov::tinyxml2 INTERFACE PkgConfig::TINYXML2)
  endif()
endif()

add_library(asymov_io
  generate.cpp
  generate_domains.cpp
  links.cpp
  links_loader.cpp
  links_validation.cpp
  mesh_reader.cpp
  tamp_check.cpp
  tamp_names.cpp
  tamp_robot.cpp
  tamp_xml.cpp
  tamp_xml_world.cpp
  urdf_loader.cpp
  urdf_xml_check.cpp
  world_approach.cpp
  world_grasp_family.cpp
  world_grasp_fingers.cpp
  world_surfaces.cpp
  world_loader.cpp
  world_urdf.cpp
  yaml_reader.cpp)
target_link_libraries(asymov_io PUBLIC asymov_geometry asymov_pddl yaml-cpp PRIVATE assimp::assimp asymov::urdfdom
                                                                                  asymov::tinyxml2)

# The HTML viewer: the page template bundled with npm, and html_export.cpp (viewer/CMakeLists.txt).
add_subdirectory(${ASYMOV_SOURCE_DIR}/viewer ${CMAKE_BINARY_DIR}/viewer)
