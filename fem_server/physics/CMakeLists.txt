# femservo::fem (owned by the physics work of issue 3). Header-only until written.
add_library(femservo_fem INTERFACE)
add_library(femservo::fem ALIAS femservo_fem)
target_link_libraries(femservo_fem INTERFACE femservo::fem_mesh)
