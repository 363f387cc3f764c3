# femservo::fem_mesh: Gmsh I/O, validation, boundary surface, node selection
# (the mesh half of issue 3). Pure C++: Eigen and libgmsh, no LCM.

# Debian's libgmsh-dev (4.8.4) ships no CMake config: find it by path.
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "femservo::fem_mesh needs libgmsh (Debian: apt install libgmsh-dev); "
                      "found gmsh.h: '${GMSH_INCLUDE_DIR}', libgmsh: '${GMSH_LIBRARY}'")
endif()
add_library(femservo_gmsh INTERFACE)
target_include_directories(femservo_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(femservo_gmsh INTERFACE ${GMSH_LIBRARY})

add_library(femservo_fem_mesh
  gmsh_loader.cc
  gmsh_probe.cc
  gmsh_model_reader.cc
  gmsh_session.cc
  mesh_geometry.cc
  mesh_validation.cc
  node_selection.cc
  obj_reader.cc
  surface.cc
  surface_mesher.cc)
add_library(femservo::fem_mesh ALIAS femservo_fem_mesh)
target_link_libraries(femservo_fem_mesh
  PUBLIC femservo::options Eigen3::Eigen
  PRIVATE femservo_gmsh)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(test)
endif()
