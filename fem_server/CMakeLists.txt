# The object model (pure C++, no LCM).
#   mesh/     femservo::fem_mesh  Gmsh I/O, validation, surface, node selection, reference objects
#   physics/  femservo::fem       corotational FEM, backward Euler, J_D / gamma / J_S
#   tools/    fem_solve           user tool: statics, modes, trajectories of a mesh
foreach(sub mesh physics tools tracking)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
