# One library per layer; each depends only on the layers listed before it (docs/architecture.md).
foreach(layer core pddl task geometry motion io hybrid post cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
