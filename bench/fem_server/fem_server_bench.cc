// Issue 6 figures: one fem_server step with tracking (the foam_arch model,
// 444 nodes, and a 5,000-point cloud of its visible surface), median thread
// CPU time on one core; and cloud-to-model latency through the real process:
// OBJECT_CLOUD published -> the DEFORMATION_MODEL that used it received.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench/bench_stats.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/front_kernels.h"
#include "fem_server/physics/tet_kernels.h"
#include "fem_server/tracking/test/synthetic_scene.h"
#include "femservo/deformation_model_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/fem_server/tracked_model.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/lcm_url.h"

namespace femservo {
namespace {

RobotSample Robot(double now) {
  RobotSample r;
  r.X_CG.translation() = Eigen::Vector3d(0.05 + 0.02 * std::sin(now), 0.0, 0.5);
  r.X_BG = r.X_CG;
  r.received = now;
  r.utime = static_cast<int64_t>(now * 1e6);
  return r;
}

struct StepTimes {
  std::vector<double> cpu;
  std::vector<double> wall;  // ms, steady clock: what a step takes with a helper thread
  double js_iterations = 0;  // mean CG iterations of J_S per timed step
  long js_direct = 0;        // timed steps whose J_S took the factor of K
};

// Times model.Step over `steps` steps (the first 100 left out), the cloud
// for step k given by cloud_at(k, t). Thread CPU, ms.
template <typename CloudAt>
StepTimes TimeSteps(TrackedModel* model, int steps, const CloudAt& cloud_at) {
  StepTimes times;
  long iterations = 0;
  double t = 0.0;
  for (int k = 0; k < steps; ++k, t += model->h()) {
    const CloudSample& cloud = cloud_at(k, t);
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = bench::ThreadCpuMs();
    model->Step(t, Robot(t), &cloud);
    if (k < 100) continue;
    times.cpu.push_back(bench::ThreadCpuMs() - c0);
    times.wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    const int it = model->data()->quasi_static_iterations;
    if (it < 0) ++times.js_direct;
    iterations += std::max(it, 0);
  }
  times.js_iterations = times.cpu.empty() ? 0.0 : static_cast<double>(iterations) / times.cpu.size();
  return times;
}

FemServerConfig StepConfig(bool compute_J_S = false, int threads = 1) {
  FemServerConfig c;
  c.threads = threads;
  c.object.mesh = "fem_server/objects/foam_arch.msh";
  c.alignment.enabled = false;
  c.compute_J_S = compute_J_S;
  return c;
}

struct MovingRun {
  StepTimes times;
  double residual = 0.0;
  int nodes = 0, num_far = 0, used = 0;
};

// Steady tracking, as in the running system: each step's cloud is the
// visible surface of a true object (same mesh, 30 % stiffer) that the
// gripper moves with the same motion, 1 mm noise.
MovingRun MovingTruthSteps(bool compute_J_S, int threads = 1) {
  MovingRun run;
  TrackedModel model(StepConfig(compute_J_S, threads));
  model.Step(0.0, Robot(0.0), nullptr);
  const fem::FemModel& m = *model.model();
  fem::FemParams params = m.params();
  params.young_modulus *= 1.3;
  const fem::FemModel truth(fem::TetMesh(m.mesh()), params, fem::NodePartition(m.partition()));
  fem::FemData td(truth);
  td.x = model.data()->x;
  fem::AttachGripper(truth, model.data()->X_WG, &td);
  CloudSample cloud;
  run.times = TimeSteps(&model, 1500, [&](int k, double t) -> const CloudSample& {
    fem::GripperMotion motion;
    motion.X_WG_next = Robot(t).X_CG;
    motion.V_WG = fem::TwistBetween(td.X_WG, motion.X_WG_next, truth.params().time_step);
    fem::Simulate(truth, motion, &td);
    cloud.p_CY = fem::test::SampleVisibleCloud(td.x, model.surface(), 5000, 0.001, 5 + k);
    cloud.received = t;
    return cloud;
  });
  run.residual = model.tracking_stats().rms_residual;
  run.num_far = model.tracking_stats().cloud_to_mesh_far_searches;
  run.used = model.tracking_stats().cloud_points_used;
  run.nodes = m.num_nodes();
  return run;
}

// The kernels a figure ran with, for its BENCH line (issue 26).
std::string Isa() {
  return std::string(fem::front::KernelName()) + " front kernels, " + fem::tet_kernels::KernelName() +
         " element kernel";
}

// The step figure with the AVX2 front kernels forced (the kernel switch of
// bench/fem): an AVX2-only CPU's figure on any CPU with AVX2.
void StepFigureAvx2() {
  if (!fem::front::UseKernels("avx2")) {
    std::printf("fem_server_step_avx2_ms: this CPU runs no AVX2 front kernels (%s)\n", fem::front::KernelName());
    return;
  }
  const MovingRun run = MovingTruthSteps(true);
  std::printf("BENCH fem_server_step_avx2_ms %.3f ms (avx2 front kernels forced, %s element kernel)\n",
              bench::Median(run.times.cpu), fem::tet_kernels::KernelName());
  fem::front::UseKernels("best");
}

void StepFigure(bool step_only) {
  // As shipped (config/fem_server.yaml): J_S too, which the controller needs
  // for its feasibility check at each task start (and the quasi-static law
  // every cycle): CG on K from the last J_S with the step's factor of A_D.
  const MovingRun run = MovingTruthSteps(true);
  const std::vector<double>& cpu = run.times.cpu;
  std::printf("fem_server step, %d nodes, 5,000-point cloud of a moving true object, tracking + J_D + gamma + J_S "
              "(as shipped): median %.3f ms, mean %.3f ms, p99 %.3f ms (%zu steps; J_S: %.2f CG iterations per "
              "step, %ld steps by the factor of K; last step: residual %.2f mm, %d of %d points beyond the near "
              "grid's margin)\n",
              run.nodes, bench::Median(cpu), bench::Mean(cpu), bench::Quantile(cpu, 0.99), cpu.size(),
              run.times.js_iterations, run.times.js_direct, 1e3 * run.residual, run.num_far, run.used);
  std::printf("BENCH fem_server_step_ms %.3f ms (%s)\n", bench::Median(cpu), Isa().c_str());
  StepFigureAvx2();
  if (step_only) return;
  // threads: 2 (a helper thread): wall time is what counts; on a host whose
  // other core runs something else it only adds waits.
  const MovingRun two = MovingTruthSteps(true, 2);
  std::printf("  same, threads: 2: wall median %.3f ms (one thread: %.3f ms wall), main thread CPU %.3f ms\n",
              bench::Median(two.times.wall), bench::Median(run.times.wall), bench::Median(two.times.cpu));
  std::printf("BENCH fem_server_step_2threads_wall_ms %.3f ms (%s)\n", bench::Median(two.times.wall), Isa().c_str());
  const MovingRun without_J_S = MovingTruthSteps(false);
  std::printf("  same, without J_S (compute_J_S: false): median %.3f ms, p99 %.3f ms\n",
              bench::Median(without_J_S.times.cpu), bench::Quantile(without_J_S.times.cpu, 0.99));
  // The harder case: one cloud held still while the gripper moves +-2 cm,
  // so most points are far from the model (the tracker's far searches).
  TrackedModel model(StepConfig(true));
  model.Step(0.0, Robot(0.0), nullptr);
  CloudSample still;
  still.p_CY = fem::test::SampleVisibleCloud(model.data()->x, model.surface(), 5000, 0.001, 5);
  const StepTimes far = TimeSteps(&model, 1500, [&](int, double t) -> const CloudSample& {
    still.received = t;
    return still;
  });
  std::printf("  same, the cloud held still while the gripper moves +-2 cm: median %.3f ms, p99 %.3f ms\n",
              bench::Median(far.cpu), bench::Quantile(far.cpu, 0.99));
}

void LatencyFigure(const char* binary) {
  const int port = 50001 + 2 * (getpid() % 4000);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
  const pid_t child = fork();
  if (child == 0) {
    execl(binary, binary, "--lcm-url", url.c_str(), "--log-level", "warn", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::mutex mutex;  // what the handler uses, declared before the node (destroyed after it)
  std::map<int64_t, double> sent;  // cloud seq -> send time
  std::vector<double> latency;
  ProcessHealth health;
  LcmNode node(ProcessLcmUrl(url), health);
  node.Subscribe<deformation_model_t>("DEFORMATION_MODEL", [&](const deformation_model_t& m, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = sent.find(m.cloud_seq);
    if (it != sent.end()) {
      latency.push_back(1e3 * (MonotonicSeconds() - it->second));
      sent.erase(it);
    }
  });
  node.Start();
  const fem::test::BlockScene scene = fem::test::LoadBlockScene(0.5);
  const Eigen::Matrix3Xf cloud = fem::test::SampleVisibleCloud(scene.p_CN, scene.surface, 5000, 0.001, 3);
  point_cloud_t msg{};
  msg.header.frame = "C";
  msg.n = static_cast<int32_t>(cloud.cols());
  msg.n3 = 3 * msg.n;
  msg.xyz.assign(cloud.data(), cloud.data() + msg.n3);
  robot_state_t rs{};
  rs.header.frame = "B";
  const double X[16] = {1, 0, 0, 0.05, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1};
  std::copy(X, X + 16, rs.X_CG);
  std::copy(X, X + 16, rs.X_BG);
  const double start = MonotonicSeconds();
  int64_t seq = 0;
  while (MonotonicSeconds() - start < 25.0) {
    rs.header.utime = WallUtime();
    rs.header.seq++;
    node.Publish("ROBOT_STATE", rs);
    if (MonotonicSeconds() - start > 3.0 && rs.header.seq % 4 == 0) {  // clouds at ~25 Hz once it runs
      msg.header.utime = WallUtime();
      msg.header.seq = ++seq;
      {
        std::lock_guard<std::mutex> lock(mutex);
        sent[seq] = MonotonicSeconds();
      }
      node.Publish("OBJECT_CLOUD", msg);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  node.Stop();
  std::lock_guard<std::mutex> lock(mutex);
  if (latency.empty()) {
    std::printf("cloud-to-model latency: no DEFORMATION_MODEL used a cloud (is %s running?)\n", binary);
    return;
  }
  std::printf("cloud-to-model latency (OBJECT_CLOUD published -> DEFORMATION_MODEL that used it received; includes "
              "waiting for the next 30 Hz step): median %.1f ms, p99 %.1f ms over %zu clouds\n",
              bench::Median(latency), bench::Quantile(latency, 0.99), latency.size());
  std::printf("BENCH cloud_to_model_ms %.1f ms\n", bench::Median(latency));
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  // --step-only: the BENCH fem_server_step_ms line alone (about 10 s), for A/B runs.
  const bool step_only = argc > 1 && std::string(argv[1]) == "--step-only";
  femservo::StepFigure(step_only);
  if (!step_only) femservo::LatencyFigure(FEMSERVO_BINARY_DIR "/procs/fem_server/femservo_fem_server");
  return 0;
}
