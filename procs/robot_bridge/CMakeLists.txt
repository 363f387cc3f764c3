# The config reader is a library: the closed-loop simulator reads the same file.
add_library(femservo_bridge_config bridge_process_config.cc)
add_library(femservo::bridge_config ALIAS femservo_bridge_config)
target_link_libraries(femservo_bridge_config PUBLIC femservo::runtime femservo::bridge femservo::command_auth)
# Who may arm the robot (docs/SECURITY.md).
add_library(femservo_arm_authority arm_authority.cc)
target_link_libraries(femservo_arm_authority PUBLIC femservo::command_auth)
add_executable(femservo_robot_bridge main.cc bridge_node.cc bridge_reporter.cc sim_clock_backend.cc)
target_link_libraries(femservo_robot_bridge PRIVATE femservo::bridge_config femservo::bridge_translators femservo_arm_authority)
if(TARGET femservo::bridge_franka)
  target_link_libraries(femservo_robot_bridge PRIVATE femservo::bridge_franka)
  target_compile_definitions(femservo_robot_bridge PRIVATE FEMSERVO_HAVE_LIBFRANKA)
endif()
femservo_add_test(NAME bridge_process_config_test LABEL bridge
  SOURCES test/bridge_process_config_test.cc
  LIBS femservo::bridge_config)
if(FEMSERVO_HAVE_SODIUM)
  femservo_add_test(NAME arm_authority_test LABEL reliability
    SOURCES test/arm_authority_test.cc
    LIBS femservo_arm_authority)
endif()
