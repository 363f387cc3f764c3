# Process-level tests of the perception processes: real binaries on a unique
# LCM URL, a fake SIM_OBJECT_TRUTH / CAMERA_RGBD publisher, collected outputs.
femservo_add_test(NAME perception_process_test LABEL perception TIMEOUT 300
  SOURCES pipeline_test.cc rejects_test.cc frame_loss_test.cc segmenter_calibrate_test.cc segmenter_config_test.cc
    calibrate_command_test.cc
  LIBS femservo::test_harness femservo::perception_lcm femservo::bridge_config)
add_dependencies(perception_process_test femservo femservo_camera_capture femservo_segmenter femservo_marker_tracker)

# The camera backends as processes: realsense on the librealsense2 stand-in
# (femservo_camera_capture_rs_standin, built with the tests), and a sim
# session exported and played back by the files backend.
if(TARGET femservo_camera_capture_rs_standin)
  femservo_add_test(NAME camera_backends_process_test LABEL perception TIMEOUT 300
    SOURCES realsense_process_test.cc files_replay_test.cc
    LIBS femservo::test_harness femservo::perception_lcm)
  add_dependencies(camera_backends_process_test femservo femservo_camera_capture femservo_camera_capture_rs_standin
    femservo_segmenter femservo_marker_tracker)
endif()
