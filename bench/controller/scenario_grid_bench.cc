// A grid of tasks on the closed-loop simulator, through the full perception
// path, dynamic (eq. 26) and quasi-static (eq. 11) side by side: directions
// and sizes of the column move, the column at +/-50 % stiffness, another
// feature point, a push. Every task must end: converged, or failed with a
// reason. Prints one row per task and
//   BENCH scenario_grid_converged_share      (dynamic law)
//   BENCH scenario_grid_band_time_median_s   (dynamic law, converged tasks)
//   BENCH scenario_grid_ended_share          (converged or failed with a reason, both laws)
// and the quasi-static law's share and median alike.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "procs/closed_loop_sim/closed_loop.h"

namespace femservo {
namespace {

struct GridTask {
  std::string name;
  Scenario scenario;
};

Scenario Load(const std::string& name) {
  return LoadScenario(std::string(FEMSERVO_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
}

std::vector<GridTask> Grid() {
  std::vector<GridTask> grid;
  const std::vector<std::pair<const char*, Eigen::Vector3d>> directions = {
      {"+x", {1, 0, 0}},           {"-x", {-1, 0, 0}},           {"-y", {0, -1, 0}}, {"+x-y", {0.707, -0.707, 0}},
      {"+x+z", {0.707, 0, 0.707}}, {"-y-z", {0, -0.707, -0.707}}};
  for (const auto& [label, d] : directions) {
    for (const double size : {0.075, 0.15}) {
      Scenario s = Load("exp2_column");
      s.duration = 15.0;
      s.offsets = {size * d};
      grid.push_back({std::string("column ") + label + " " + std::to_string(static_cast<int>(1e3 * size)) + " mm", s});
    }
  }
  for (const double scale : {0.5, 1.5}) {
    Scenario s = Load("exp2_column");
    s.duration = 15.0;
    s.model_young_modulus = 50e3 * scale;
    s.world_young_modulus = 65e3 * scale;
    grid.push_back({"column +x 150 mm, E x" + std::to_string(scale).substr(0, 3), s});
  }
  Scenario other = Load("exp3");
  other.feature_ids = {2};
  other.offsets = {Eigen::Vector3d(0.0, -0.01, 0.004)};
  grid.push_back({"arch, feature 2 alone", other});
  Scenario pushed = Load("push");  // held 5 s, pushed 4 s in: the hold ends after the push
  pushed.duration = 15.0;
  grid.push_back({"block, pushed", pushed});
  return grid;
}

double Median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace
}  // namespace femservo

int main() {
  using namespace femservo;
  const std::vector<GridTask> grid = Grid();
  const std::vector<std::string> laws = {"dynamic", "quasi_static"};
  std::vector<SimSummary> results(grid.size() * laws.size());
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    for (size_t i; (i = next.fetch_add(1)) < results.size();) {
      Scenario s = grid[i / laws.size()].scenario;
      s.law = laws[i % laws.size()];
      ClosedLoop loop(s);
      loop.LogEvents(false);
      results[i] = loop.Run(nullptr);
    }
  };
  std::thread a(worker), b(worker);  // the machine's two cores
  a.join();
  b.join();

  std::printf("%-32s | %-34s | %-34s\n", "task", "dynamic (eq. 26)", "quasi-static (eq. 11)");
  std::vector<double> band[2];
  int converged[2] = {0, 0}, ended = 0;
  for (size_t t = 0; t < grid.size(); ++t) {
    std::string cells[2];
    for (size_t l = 0; l < laws.size(); ++l) {
      const SimSummary& r = results[t * laws.size() + l];
      char buf[160];
      if (r.converged) {
        std::snprintf(buf, sizeof buf, "in the band after %.2f s", r.time_to_band);
        band[l].push_back(r.time_to_band);
        ++converged[l];
        ++ended;
      } else {
        std::snprintf(buf, sizeof buf, "%s", r.stop_reason.substr(0, 34).c_str());
        ended += r.failure != control::TaskFailure::kNone || r.stop_reason.rfind("refused", 0) == 0;
      }
      cells[l] = buf;
      if (r.left_workspace) cells[l] += " LEFT THE WORKSPACE";
    }
    std::printf("%-32s | %-34s | %-34s\n", grid[t].name.c_str(), cells[0].c_str(), cells[1].c_str());
  }
  const double n = static_cast<double>(grid.size());
  std::printf("BENCH scenario_grid_converged_share %.3f share\n", converged[0] / n);
  std::printf("BENCH scenario_grid_band_time_median_s %.2f s\n", Median(band[0]));
  std::printf("BENCH scenario_grid_converged_share_quasi_static %.3f share\n", converged[1] / n);
  std::printf("BENCH scenario_grid_band_time_median_quasi_static_s %.2f s\n", Median(band[1]));
  std::printf("BENCH scenario_grid_ended_share %.3f share\n", ended / (2.0 * n));
  return 0;
}
