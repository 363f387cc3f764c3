add_executable(femservo_sim_world main.cc sim_world_config.cc sim_world_node.cc)
target_link_libraries(femservo_sim_world PRIVATE femservo::fem_common)
