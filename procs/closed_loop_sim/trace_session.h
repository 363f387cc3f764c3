#pragma once
/// @file
/// The simulator's trace CSV (trace_csv.h) read back as a plots::Session:
/// the measured errors, the twist, the true markers' trajectories and the
/// targets of every step.

#include <istream>
#include <string>
#include <vector>

#include "procs/plots/session.h"

namespace femservo {

/// Reads a trace written by TraceCsv for `feature_ids`; throws
/// std::runtime_error naming the missing column or the bad row.
plots::Session ReadTraceSession(std::istream& csv, const std::vector<int>& feature_ids, const std::string& title);

}  // namespace femservo
