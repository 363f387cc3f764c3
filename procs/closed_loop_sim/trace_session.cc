#include "procs/closed_loop_sim/trace_session.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace femservo {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

plots::Session ReadTraceSession(std::istream& csv, const std::vector<int>& feature_ids, const std::string& title) {
  std::string line;
  if (!std::getline(csv, line)) throw std::runtime_error("trace CSV: no header");
  std::map<std::string, size_t> column;
  const std::vector<std::string> header = Split(line);
  for (size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto col = [&](const std::string& name) {
    auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error("trace CSV: no column " + name);
    return it->second;
  };
  auto cols3 = [&](const std::string& a, const std::string& b, const std::string& c) {
    return std::array<size_t, 3>{col(a), col(b), col(c)};
  };
  struct FeatureColumns {
    std::array<size_t, 3> e, p, target;
  };
  std::vector<FeatureColumns> fc;
  for (int id : feature_ids) {
    const std::string i = std::to_string(id);
    fc.push_back({cols3("e" + i + "_x_mm", "e" + i + "_y_mm", "e" + i + "_z_mm"),
                  cols3("x" + i + "_C", "y" + i + "_C", "z" + i + "_C"),
                  cols3("target_x" + i + "_C", "target_y" + i + "_C", "target_z" + i + "_C")});
  }
  const size_t t_col = col("t");
  const size_t v_col = col("v_x");
  plots::Session s;
  s.title = title;
  s.positions_from = "true markers (simulated)";
  s.feature_ids = feature_ids;
  for (int id : feature_ids) s.trajectories.push_back({id, {}, {}});
  for (int row = 2; std::getline(csv, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = Split(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error("trace CSV row " + std::to_string(row) + ": " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(header.size()));
    }
    auto num = [&](size_t c) { return std::stod(cells[c]); };
    auto vec = [&](const std::array<size_t, 3>& c, double scale) {
      return Eigen::Vector3d(scale * num(c[0]), scale * num(c[1]), scale * num(c[2]));
    };
    const double t = num(t_col);
    for (size_t f = 0; f < fc.size(); ++f) {
      plots::ErrorSample e;
      e.t = t;
      e.feature_id = feature_ids[f];
      e.e_C = vec(fc[f].e, 1e-3);
      s.errors.push_back(e);
      plots::Trajectory& tr = s.trajectories[f];
      tr.p_C.push_back(vec(fc[f].p, 1.0));
      const Eigen::Vector3d target = vec(fc[f].target, 1.0);
      if (target.allFinite() && std::find(tr.targets_C.begin(), tr.targets_C.end(), target) == tr.targets_C.end())
        tr.targets_C.push_back(target);
    }
    plots::TwistSample tw;
    tw.t = t;
    for (int k = 0; k < 6; ++k) tw.V_G_C(k) = num(v_col + static_cast<size_t>(k));
    s.twists.push_back(tw);
  }
  return s;
}

}  // namespace femservo
