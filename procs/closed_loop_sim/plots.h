#pragma once
/// @file
/// Plots of a closed-loop run (like the paper's Figs. 5-6), read from the
/// run's trace CSV and drawn by the same code as `femservo plot`
/// (procs/plots): error per feature per axis and norm vs time, the gripper
/// twist vs time, and the true markers' 3D trajectories with start, targets
/// and end marked on equal axes.

#include <string>
#include <vector>

namespace femservo {

/// Reads `<dir>/<stem>.csv` and writes `<stem>_error`, `<stem>_twist`,
/// `<stem>_trajectory` (.svg, .png, .csv) and `<stem>_plots.html` there
/// (`notes`: lines shown on the page). Returns "" on success, else why not.
std::string WritePlots(const std::string& dir, const std::string& stem, const std::vector<int>& feature_ids,
                       const std::vector<std::string>& notes = {});

}  // namespace femservo
