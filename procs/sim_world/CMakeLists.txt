# The true object's physics and config as a library (sim_world and the
# closed-loop simulator), and the sim_world process.
add_library(femservo_sim_object sim_object.cc sim_world_config.cc keep_up_monitor.cc)
add_library(femservo::sim_object ALIAS femservo_sim_object)
target_link_libraries(femservo_sim_object PUBLIC femservo::fem_common femservo::scene_truth)

add_executable(femservo_sim_world main.cc sim_world_node.cc)
target_link_libraries(femservo_sim_world PRIVATE femservo::sim_object femservo::truth_translator)

femservo_add_test(NAME keep_up_monitor_test LABEL fem_server
  SOURCES test/keep_up_monitor_test.cc
  LIBS femservo::sim_object)
