# Reading figures back (SVG elements, PNG pixels) for the plots' tests and
# the femservo plot process test.
add_library(femservo_plots_test_util svg_reader.cc png_stats.cc)
add_library(femservo::plots_test_util ALIAS femservo_plots_test_util)
target_link_libraries(femservo_plots_test_util PUBLIC femservo::plots PRIVATE ${OpenCV_LIBS})
target_include_directories(femservo_plots_test_util SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

femservo_add_test(NAME plots_test LABEL viewer
  SOURCES plots_test.cc
  LIBS femservo::plots femservo::plots_test_util)
