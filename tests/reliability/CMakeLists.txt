# Reliability (issue 9): command authority and hostile input, at process
# level against the real robot_bridge and controller binaries.
add_library(femservo_reliability_rig STATIC command_rig.cc hostile_bytes.cc)
target_link_libraries(femservo_reliability_rig PUBLIC femservo::test_harness femservo::command_auth)

if(FEMSERVO_HAVE_SODIUM)
  femservo_add_test(NAME key_file_test LABEL reliability
    SOURCES key_file_test.cc
    LIBS femservo_reliability_rig)
  add_dependencies(key_file_test femservo)
  femservo_add_test(NAME command_authority_test LABEL reliability TIMEOUT 180
    SOURCES command_authority_test.cc controller_restart_test.cc launch_key_test.cc
    LIBS femservo_reliability_rig)
  add_dependencies(command_authority_test femservo femservo_robot_bridge femservo_controller)
  # Issue 20: arming, faults, replay and recording through the operator's tools.
  femservo_add_test(NAME operator_safety_test LABEL reliability TIMEOUT 180
    SOURCES operator_safety_test.cc record_replay_safety_test.cc
    LIBS femservo_reliability_rig)
  add_dependencies(operator_safety_test femservo femservo_robot_bridge femservo_controller)
  femservo_add_test(NAME flood_test LABEL reliability TIMEOUT 180
    SOURCES flood_test.cc
    LIBS femservo_reliability_rig)
  add_dependencies(flood_test femservo_robot_bridge femservo_controller)
endif()

# Loss and delay between two network namespaces (root only; skipped otherwise).
if(TARGET femservo::test_two_hosts AND TARGET femservo_fem_server AND TARGET femservo_camera_capture)
  femservo_add_test(NAME packet_loss_test LABEL reliability TIMEOUT 120 SERIAL
    SOURCES packet_loss_test.cc
    LIBS femservo::test_two_hosts)
  add_dependencies(packet_loss_test ${two_host_processes})
endif()

# Faults (issue 9): the whole simulated system under `femservo launch`, real
# processes killed and cores loaded. Each test runs alone: it takes both cores.
set(fault_binaries femservo femservo_robot_bridge femservo_sim_world femservo_camera_capture femservo_segmenter
    femservo_marker_tracker femservo_fem_server femservo_controller)
set(have_fault_binaries TRUE)
foreach(b ${fault_binaries})
  if(NOT TARGET ${b})
    set(have_fault_binaries FALSE)
  endif()
endforeach()
if(have_fault_binaries)
  add_library(femservo_fault_rig STATIC system_rig.cc robot_watch.cc message_ledger.cc)
  target_link_libraries(femservo_fault_rig PUBLIC femservo::test_harness femservo::test_limit_watch
    femservo::controller_config femservo::fem_server_core)
  femservo_add_test(NAME kill_campaign_test LABEL reliability TIMEOUT 240 SERIAL
    SOURCES kill_campaign_test.cc
    LIBS femservo_fault_rig)
  add_dependencies(kill_campaign_test ${fault_binaries})
  # Issue 25: a target beyond the workspace through `femservo task` (label controller).
  femservo_add_test(NAME task_limits_test LABEL controller TIMEOUT 200 SERIAL
    SOURCES task_limits_test.cc
    LIBS femservo_fault_rig femservo::controller_translators)
  add_dependencies(task_limits_test ${fault_binaries})
  femservo_add_test(NAME cpu_load_test LABEL reliability TIMEOUT 200 SERIAL
    SOURCES cpu_load_test.cc
    LIBS femservo_fault_rig)
  add_dependencies(cpu_load_test ${fault_binaries})
  # Issue 20: femservo launch as a lab runs it (the shipped deployment, a tee, Ctrl-C).
  femservo_add_test(NAME launch_output_test LABEL reliability TIMEOUT 300 SERIAL
    SOURCES launch_output_test.cc
    LIBS femservo_fault_rig femservo_reliability_rig)
  add_dependencies(launch_output_test ${fault_binaries})
  # Issue 6: the whole system on SIM_CLOCK at half of real time.
  femservo_add_test(NAME sim_time_test LABEL reliability TIMEOUT 300 SERIAL
    SOURCES sim_time_test.cc
    LIBS femservo_fault_rig)
  add_dependencies(sim_time_test ${fault_binaries})
endif()
