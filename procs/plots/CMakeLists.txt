# femservo::plots: the paper-style figures of a servo session (error, twist,
# 3D trajectories) as SVG (written here) and PNG (rasterised with OpenCV,
# which the perception core already needs). Pure: Eigen and OpenCV, no LCM.
# Used by `femservo plot` (a recorded log) and femservo_sim (its trace).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  message(STATUS "femservo: OpenCV not found, no femservo::plots (femservo plot, femservo_sim plots)")
  return()
endif()
add_library(femservo_plots figure.cc axis_ticks.cc svg_canvas.cc png_canvas.cc equal_axes_view.cc
  figure_renderer.cc panel3d.cc session_figures.cc session_csv.cc session_plots.cc)
add_library(femservo::plots ALIAS femservo_plots)
target_link_libraries(femservo_plots PUBLIC femservo::common PRIVATE ${OpenCV_LIBS})
target_include_directories(femservo_plots SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(test)
endif()
