# What fem_server and sim_world share: the object's config and loading.
add_library(femservo_fem_common object_config.cc)
add_library(femservo::fem_common ALIAS femservo_fem_common)
target_link_libraries(femservo_fem_common PUBLIC femservo::runtime femservo::fem femservo::fem_mesh)
