# The closed-loop simulator on the shipped scenarios (label controller): the
# paper's experiments through the full perception path, model != world.
femservo_add_test(NAME closed_loop_test LABEL controller TIMEOUT 900
  SOURCES closed_loop_test.cc
  LIBS femservo::closed_loop)

# Tasks end well or say why: lost markers, workspace walls, large stretches,
# unseen features, the stiffness range, dropouts (label controller).
femservo_add_test(NAME task_outcomes_test LABEL controller TIMEOUT 900
  SOURCES task_outcomes_test.cc
  LIBS femservo::closed_loop)

# The simulator's parts alone (schedules, trace, metrics, errors): fast, no run.
femservo_add_test(NAME closed_loop_parts_test LABEL controller
  SOURCES periodic_schedule_test.cc trace_csv_test.cc convergence_metrics_test.cc feature_errors_test.cc
  LIBS femservo::closed_loop)

# The simulator's plots through the shared plotting code (procs/plots).
femservo_add_test(NAME sim_plots_test LABEL viewer
  SOURCES sim_plots_test.cc
  LIBS femservo::closed_loop femservo::plots_test_util)
