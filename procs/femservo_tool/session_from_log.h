#pragma once
/// @file
/// A recorded session (an LCM log of `femservo record`, live or replayed) as
/// the plots see it (procs/plots/session.h): the error and twist of every
/// CONTROL_STATUS of a running task (n3 > 0), the task's feature ids and
/// targets from TASK, and the measured positions of those features from
/// FEATURE_POINTS while a task ran. Time is the messages' header utime (the
/// system's clock, simulated or wall) from the first plotted status.

#include <stdexcept>
#include <string>
#include <vector>

#include "procs/plots/session.h"

namespace femservo::tool {

/// Bad input for a plot: the log is missing, unreadable, empty, or has no
/// CONTROL_STATUS of a running task. The message says which and why.
class PlotInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `path`; `notes` gets what a reader of the plots should know (counts,
/// rejected messages, features numbered by position when TASK is missing).
/// Throws PlotInputError.
plots::Session ReadSessionFromLog(const std::string& path, std::vector<std::string>* notes);

}  // namespace femservo::tool
