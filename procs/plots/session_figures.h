#pragma once
/// @file
/// The paper-style figures of a Session (like Figs. 5-6 of Fonkoua et al.
/// 2024): the error of each feature per axis and its norm against time (one
/// panel per feature, mm), the gripper twist against time (linear m/s,
/// angular rad/s), and the features' 3D trajectories in C with start,
/// target(s) and end marked, on equal axes (mm).

#include "procs/plots/figure.h"
#include "procs/plots/session.h"

namespace femservo::plots {

Figure ErrorFigure(const Session& session);
Figure TwistFigure(const Session& session);
Figure TrajectoryFigure(const Session& session);

/// Display axes of a camera-frame plot: x_C right, z_C (depth) into the
/// view, -y_C up (C's y points down in the image).
Eigen::Matrix3d CameraFrameView();

}  // namespace femservo::plots
