#include "procs/closed_loop_sim/plots.h"

#include <fstream>
#include <stdexcept>

#include "procs/closed_loop_sim/trace_session.h"
#include "procs/plots/session_plots.h"

namespace femservo {

std::string WritePlots(const std::string& dir, const std::string& stem, const std::vector<int>& feature_ids,
                       const std::vector<std::string>& notes) {
  const std::string csv_path = dir + "/" + stem + ".csv";
  std::ifstream csv(csv_path);
  if (!csv) return "cannot read " + csv_path;
  try {
    const plots::Session session = ReadTraceSession(csv, feature_ids, stem);
    plots::WriteSessionPlots(session, dir, stem + "_", notes);
  } catch (const std::exception& e) {
    return csv_path + ": " + e.what();
  }
  return "";
}

}  // namespace femservo
