# The launcher's console of its children and the recorder's log writer: pure
# enough to test alone (tests/foundation/tool_parts_test.cc).
add_library(femservo_tool_parts child_console.cc log_writer.cc task_follower.cc)
target_link_libraries(femservo_tool_parts PUBLIC femservo::options)
add_executable(femservo
  main.cc
  arm_command.cc
  task_command.cc
  operator_key.cc
  child_process.cc
  deployment.cc
  dump_command.cc
  keygen_command.cc
  push_command.cc
  simclock_command.cc sim_time_launch.cc
  launch_command.cc
  launcher.cc
  record_command.cc session_logger.cc
  replay_command.cc replay_compare.cc replay_rerun.cc
  spy_command.cc
  status_command.cc latency_report.cc
  systemd_units.cc
  view_command.cc
  doctor_command.cc doctor_checks.cc)
target_link_libraries(femservo PRIVATE femservo_tool_parts femservo::common femservo::runtime femservo::command_auth)
# femservo calibrate needs the perception core (ViSP hand-eye, AprilTag);
# export-frames the sequence writer of camera_capture (defined later, in
# procs/camera_capture, which is built whenever perception is).
if(TARGET femservo::perception_lcm)
  target_sources(femservo PRIVATE calibrate_command.cc export_frames_command.cc)
  target_link_libraries(femservo PRIVATE femservo::perception_lcm femservo_tum_sequence)
  target_compile_definitions(femservo PRIVATE FEMSERVO_WITH_PERCEPTION)
endif()
# femservo plot needs the plots library (it needs OpenCV for PNG).
if(TARGET femservo::plots)
  target_sources(femservo PRIVATE plot_command.cc session_from_log.cc)
  target_link_libraries(femservo PRIVATE femservo::plots)
  target_compile_definitions(femservo PRIVATE FEMSERVO_WITH_PLOTS)
endif()
set(types_jar "${FEMSERVO_LCMTYPES_JAR}")
if(NOT types_jar)
  set(types_jar "")
endif()
target_compile_definitions(femservo PRIVATE FEMSERVO_LCMTYPES_JAR="${types_jar}")
