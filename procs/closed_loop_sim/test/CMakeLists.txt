# The closed-loop simulator on the shipped scenarios (label controller): the
# paper's experiments through the full perception path, model != world.
femservo_add_test(NAME closed_loop_test LABEL controller TIMEOUT 900
  SOURCES closed_loop_test.cc
  LIBS femservo::closed_loop)
