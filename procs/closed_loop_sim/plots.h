#pragma once
/// @file
/// Plots of a closed-loop run (like the paper's Figs. 5-6), drawn by gnuplot
/// over the run's CSV: error per axis and norm vs time, the gripper twist vs
/// time, and the features' 3D trajectories.

#include <string>
#include <vector>

namespace femservo {

/// Writes `<stem>.gp` next to the CSV and runs gnuplot on it (PNG files
/// `<stem>_error.png`, `<stem>_twist.png`, `<stem>_trajectory.png`). Returns
/// "" on success, else why not (gnuplot missing or failed): the CSV and the
/// script are there either way.
std::string WritePlots(const std::string& dir, const std::string& stem, const std::vector<int>& feature_ids);

}  // namespace femservo
