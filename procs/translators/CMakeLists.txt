# The translators of every process edge, in one place and one pattern:
# Check<Message>(msg) -> ValidationResult (the semantic checks beyond the wire
# check LcmNode ran), <Core>FromMessage(msg, ...) and <Core>ToMessage(core, ...).
# One library per core, so a process links only the cores it has; each is
# built when its core is part of FEMSERVO_COMPONENTS.
# The checks that need no core (message_checks.h), for every reader.
add_library(femservo_message_checks message_checks.cc)
add_library(femservo::message_checks ALIAS femservo_message_checks)
target_link_libraries(femservo_message_checks PUBLIC femservo::runtime femservo::common)

if(TARGET femservo::control)
  add_library(femservo_controller_translators controller_translators.cc)
  add_library(femservo::controller_translators ALIAS femservo_controller_translators)
  target_link_libraries(femservo_controller_translators PUBLIC femservo::message_checks femservo::control)
  femservo_add_test(NAME controller_translators_test LABEL controller
    SOURCES test/controller_translators_test.cc
    LIBS femservo::controller_translators)
endif()

if(TARGET femservo::bridge)
  add_library(femservo_bridge_translators bridge_translators.cc)
  add_library(femservo::bridge_translators ALIAS femservo_bridge_translators)
  target_link_libraries(femservo_bridge_translators PUBLIC femservo::runtime femservo::bridge)
  femservo_add_test(NAME bridge_translators_test LABEL bridge
    SOURCES test/bridge_translators_test.cc
    LIBS femservo::bridge_translators)
endif()

if(TARGET femservo::scene_truth)
  add_library(femservo_truth_translator truth_translator.cc)
  add_library(femservo::truth_translator ALIAS femservo_truth_translator)
  target_link_libraries(femservo_truth_translator PUBLIC femservo::message_checks femservo::scene_truth)
endif()

if(TARGET femservo::perception)
  add_library(femservo_perception_translators cloud_translator.cc feature_translator.cc rgbd_frame_translator.cc)
  add_library(femservo::perception_translators ALIAS femservo_perception_translators)
  target_link_libraries(femservo_perception_translators PUBLIC femservo::runtime femservo::perception
    femservo::truth_translator)
  femservo_add_test(NAME perception_translators_test LABEL perception
    SOURCES test/perception_translators_test.cc
    LIBS femservo::perception_translators)
endif()

# The fem_server's edge needs its tracked model (procs/fem_server, added
# after this directory; the link resolves when the build is generated).
if(TARGET femservo::fem)
  add_library(femservo_fem_server_translators fem_server_translators.cc)
  add_library(femservo::fem_server_translators ALIAS femservo_fem_server_translators)
  target_link_libraries(femservo_fem_server_translators PUBLIC femservo::message_checks femservo_fem_server_core)
  femservo_add_test(NAME fem_server_translators_test LABEL fem_server
    SOURCES test/fem_server_translators_test.cc
    LIBS femservo::fem_server_translators)
endif()
