// Issue 7 figures: the controller's compute per cycle (ServoController::Cycle,
// two features, dynamic law), median thread CPU time; and the closed-loop
// simulator's speed (simulated seconds per wall second) on each scenario.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_stats.h"
#include "controller/servo_controller.h"
#include "procs/closed_loop_sim/closed_loop.h"

namespace femservo {
namespace {

void CycleFigure() {
  control::ServoParams params;
  control::ServoController servo(params);
  control::FeatureMeasurement f;
  f.received = 0;
  f.seq = 0;
  f.ids = {1, 2};
  f.p_C = (Eigen::VectorXd(6) << 0.0, 0.0, 0.5, 0.03, 0.0, 0.5).finished();
  f.valid = {1, 1};
  control::ModelSnapshot m;
  m.received = 0;
  m.valid = m.tracked = true;
  m.ids = {1, 2};
  m.J_D = Eigen::MatrixXd::Random(6, 6) + 2 * Eigen::MatrixXd::Identity(6, 6);
  m.J_S = m.J_D;
  m.has_J_S = true;
  m.gamma = Eigen::VectorXd::Constant(6, 1e-3);
  m.x_f = f.p_C;
  control::TaskSpec spec;
  spec.feature_ids = {1, 2};
  spec.targets = {f.p_C + Eigen::VectorXd::Constant(6, 0.01)};
  servo.StartTask(spec, f, m, 0.0);
  std::vector<double> us;
  double t = 0;
  for (int k = 0; k < 20000; ++k) {
    t += 1.0 / 60;
    f.received = m.received = t;
    f.seq = k;
    const double c0 = bench::ThreadCpuUs();
    servo.Cycle(t, 1.0 / 60, f, m);
    us.push_back(bench::ThreadCpuUs() - c0);
  }
  const double median = bench::Median(us);
  std::printf("controller cycle (2 features, dynamic law, damped SVD pseudo-inverse): median %.2f us, p99 %.2f us\n",
              median, bench::Quantile(us, 0.99));
  std::printf("BENCH controller_cycle_us %.2f us\n", median);
}

void SimSpeed(const std::string& name) {
  ClosedLoop loop(LoadScenario(std::string(FEMSERVO_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml"));
  loop.LogEvents(false);
  const SimSummary s = loop.Run(nullptr);
  std::printf("%s\n", s.Line().c_str());
  std::printf("BENCH sim_speed_x_realtime_%s %.2f x\n", name.c_str(), s.sim_time / s.wall_time);
}

}  // namespace
}  // namespace femservo

int main() {
  femservo::CycleFigure();
  for (const char* s : {"exp1", "exp2", "exp3", "push"}) femservo::SimSpeed(s);
  return 0;
}
