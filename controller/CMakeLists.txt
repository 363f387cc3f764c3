# Controller core (pure C++, no LCM): femservo::control — eq. 26, baselines,
# task sequencing, feasibility.
add_library(femservo_control
  adaptive_gain.cc
  broyden_jacobian.cc
  control_law.cc
  damped_pseudo_inverse.cc
  feasibility.cc
  feature_hold.cc
  servo_controller.cc
  task_failure.cc
  task_sequencer.cc
  workspace_guard.cc)
add_library(femservo::control ALIAS femservo_control)
target_link_libraries(femservo_control PUBLIC femservo::options Eigen3::Eigen)

femservo_add_test(NAME control_test LABEL controller
  SOURCES test/control_law_test.cc test/damped_pseudo_inverse_test.cc test/broyden_jacobian_test.cc
          test/task_sequencer_test.cc test/feasibility_test.cc test/servo_controller_test.cc test/task_end_test.cc
  LIBS femservo::control)
