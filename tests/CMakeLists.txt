# Process-level tests: real binaries on a unique LCM URL, fake publishers.
# An area is built when the processes it tests are built.
add_library(femservo_test_harness STATIC harness/process_harness.cc harness/fake_controller.cc harness/arm_bridge.cc
  harness/fake_servo_inputs.cc harness/test_key.cc)
add_library(femservo::test_harness ALIAS femservo_test_harness)
target_link_libraries(femservo_test_harness PUBLIC femservo::runtime femservo::command_auth GTest::gtest)

# The whole simulated system split over two network namespaces (system and
# reliability tests), with the bridge's limits read from its config.
if(TARGET femservo::bridge_config)
  # The one check of ROBOT_STATE against the bridge's limits (two-host system, reliability rig).
  add_library(femservo_test_limit_watch STATIC harness/limit_watch.cc)
  add_library(femservo::test_limit_watch ALIAS femservo_test_limit_watch)
  target_link_libraries(femservo_test_limit_watch PUBLIC femservo::bridge_config femservo::lcmtypes)
  add_library(femservo_test_two_hosts STATIC harness/netns.cc harness/two_host_system.cc
    harness/two_host_system_queries.cc)
  add_library(femservo::test_two_hosts ALIAS femservo_test_two_hosts)
  target_link_libraries(femservo_test_two_hosts PUBLIC femservo::test_harness femservo::test_limit_watch)
  set(two_host_processes femservo femservo_relay femservo_robot_bridge femservo_sim_world femservo_camera_capture
      femservo_segmenter femservo_marker_tracker femservo_fem_server femservo_controller)
endif()

set(needs_foundation femservo femservo_relay femservo_controller)
set(needs_controller femservo_controller)
set(needs_system femservo femservo_relay femservo_controller)
set(needs_bridge femservo_robot_bridge)
set(needs_perception femservo_camera_capture femservo_segmenter femservo_marker_tracker)
set(needs_fem_server femservo_fem_server femservo_sim_world)
set(needs_reliability femservo femservo_robot_bridge femservo_controller)
foreach(area foundation bridge perception fem_server controller system reliability)
  set(ok TRUE)
  foreach(dep ${needs_${area}})
    if(NOT TARGET ${dep})
      set(ok FALSE)
    endif()
  endforeach()
  if(ok AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The browser viewer (issue 23): its page in headless Chromium, the Foxglove
# protocol with the npm client, its bounds. Needs chromium, node and the npm
# packages of third_party/npm (scripts/install-deps installs all three).
if(TARGET femservo_viewer)
  add_subdirectory(viewer)
endif()
