# The live simulated system: camera frame -> GRIPPER_CMD latency while tasks run.
# A script, configured with this tree's paths; bench/run_all runs it like the others.
if(TARGET femservo AND TARGET femservo_fem_server AND TARGET femservo_camera_capture AND TARGET femservo_sim_world)
  configure_file(system_latency_bench.in ${CMAKE_CURRENT_BINARY_DIR}/system_latency_bench @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set_property(GLOBAL APPEND PROPERTY FEMSERVO_BENCHES system_latency_bench)
endif()
