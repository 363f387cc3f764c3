# femservo::fem_mesh (owned by the mesh work of issue 3). Header-only until written.
add_library(femservo_fem_mesh INTERFACE)
add_library(femservo::fem_mesh ALIAS femservo_fem_mesh)
target_link_libraries(femservo_fem_mesh INTERFACE femservo::options Eigen3::Eigen)
