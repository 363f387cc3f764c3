// Time of one FEM step with J_D and gamma (rotations, assembly into the fixed
// pattern, numeric factorisation, 7 solves, the step's own solve) on box
// meshes like those of ../shared/PERF_NOTES.md: 1 cm cells, foam material,
// z_min fixed, z_max on the gripper, 10 feature nodes, h = 1/60 s.
//
// Prints per-phase medians, p99, the dense Schur formula timed in the same
// run, a scaling table, and the BENCH lines of bench/run_all.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "fem_server/mesh/gmsh_loader.h"
#include "fem_server/mesh/group_names.h"
#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/dense_kernels.h"
#include "fem_server/physics/dense_reference.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/fem_step.h"

namespace femservo::fem {
namespace {

// Thread CPU time: the machine is shared (2 vCPU, other builds running), so
// wall time includes preemption; CPU time of this thread does not. Both are
// printed; the BENCH lines use CPU time (see the header comment).
struct Clock {
  using time_point = double;
  static double Now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
};
struct WallClock {
  static double Now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};

FemModel MakeModel(const std::array<int, 3>& cells, Ordering ordering) {
  FemParams p;  // defaults: E 50 kPa, nu 0.35, rho 40, Rayleigh 0.1 / 0.01, h 1/60
  TetMesh mesh = MakeBoxMesh(cells, 0.01 * Eigen::Vector3d(cells[0], cells[1], cells[2]));
  NodePartition part;
  part.fixed = mesh.node_groups["z_min"];
  part.manipulated = mesh.node_groups["z_max"];
  const std::vector<int>& side = mesh.node_groups["x_max"];
  for (int k = 0; k < 10; ++k) {
    const int n = side[(k * side.size()) / 10 + side.size() / 20];
    if (mesh.nodes(2, n) > 0.0 && mesh.nodes(2, n) < 0.01 * cells[2]) part.feature.push_back(n);
  }
  std::sort(part.feature.begin(), part.feature.end());
  part.feature.erase(std::unique(part.feature.begin(), part.feature.end()), part.feature.end());
  return FemModel(std::move(mesh), p, std::move(part), ordering);
}

Vector6d Twist(int k) {
  Vector6d v;
  // Zero-mean oscillation, period 2.1 s: about +-1.7 cm and +-0.1 rad.
  const double s = std::sin(0.05 * k), c = std::cos(0.05 * k);
  v << 0.05 * s, 0.02 * c, 0.03 * s, 0.3 * s, 0.2 * c, -0.1 * s;
  return v;
}

struct Stats {
  double median_ms, p99_ms;
};

Stats Summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {1e3 * t[t.size() / 2], 1e3 * t[std::min(t.size() - 1, (t.size() * 99) / 100)]};
}

// Times `reps` full steps (Linearize + Advance) after 5 warm-up steps.
struct StepTiming {
  Stats step, element, linearize, wall;
};

StepTiming TimeSteps(const FemModel& model, FemData* data, int reps) {
  const double h = model.params().time_step;
  SetRestState(model, Eigen::Isometry3d::Identity(), data);
  AttachGripper(model, Eigen::Isometry3d::Identity(), data);
  std::vector<double> step, element, linearize, wall;
  for (int k = 0; k < reps + 5; ++k) {
    const GripperMotion motion = IntegrateTwist(data->X_WG, Twist(k), h);
    const double w0 = WallClock::Now();
    const double t0 = Clock::Now();
    Linearize(model, data);
    const double t1 = Clock::Now();
    Advance(model, motion, data);
    const double t2 = Clock::Now();
    const double w2 = WallClock::Now();
    if (k >= 5) {
      wall.push_back(w2 - w0);
      step.push_back(t2 - t0);
      linearize.push_back(t1 - t0);
    }
  }
  for (int k = 0; k < std::max(10, reps / 10); ++k) {
    const double t0 = Clock::Now();
    EvaluateElasticForces(model, data);
    element.push_back(Clock::Now() - t0);
  }
  if (data->num_inverted > 0) std::printf("warning: %d inverted elements\n", data->num_inverted);
  return {Summarise(step), Summarise(element), Summarise(linearize), Summarise(wall)};
}

void PrintModel(const char* label, const FemModel& model, const StepTiming& t) {
  const SupernodalSymbolic& s = model.symbolic();
  std::printf("%-10s nodes %6d  free DOFs %6d  tets %6d  supernodes %5d  nnz(L) %9ld  factor %.2e flop | "
              "step median %8.3f ms  p99 %8.3f ms | elements %7.3f  linearize %8.3f | wall median %8.3f p99 %8.3f ms\n",
              label, model.num_nodes(), model.num_free_dofs(), model.num_tets(), s.num_supernodes(), s.nnz_l(),
              s.factor_flops(), t.step.median_ms, t.step.p99_ms, t.element.median_ms, t.linearize.median_ms,
              t.wall.median_ms, t.wall.p99_ms);
}

double DenseStepMs(const FemModel& model, FemData* data, int reps) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    const double t0 = Clock::Now();
    EvaluateElasticForces(model, data);
    const DenseJacobians ref = DenseSchurReference(model, *data);
    benchmark::DoNotOptimize(ref.J_D.data());
    t.push_back(Clock::Now() - t0);
  }
  return Summarise(t).median_ms;
}

void BM_Step450(benchmark::State& state) {
  static const FemModel model = MakeModel({4, 5, 14}, Ordering::kAmd);
  FemData data(model);
  int k = 0;
  for (auto _ : state) {
    Step(model, IntegrateTwist(data.X_WG, Twist(k++), model.params().time_step), &data);
  }
}
BENCHMARK(BM_Step450)->Unit(benchmark::kMicrosecond)->MinTime(0.5);

int Main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  dense::SetBlasThreads(1);
  benchmark::Initialize(&argc, argv);
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";  // 450 nodes only
  benchmark::RunSpecifiedBenchmarks();

  std::printf("\n== 450-node object, single thread, 2000 steps\n");
  double step_450 = 0.0;
  for (Ordering o : {Ordering::kAmd, Ordering::kNestedDissection}) {
    const FemModel model = MakeModel({4, 5, 14}, o);
    FemData data(model);
    const StepTiming t = TimeSteps(model, &data, 2000);
    PrintModel(o == Ordering::kAmd ? "AMD" : "ND", model, t);
    if (o == Ordering::kAmd) step_450 = t.step.median_ms;
  }
  {
    // The reference object of fem_server/objects closest to the paper's
    // 450-node foam (444 nodes), with its own static/manipulated/feature groups.
    TetMesh mesh = LoadGmsh(std::string(FEMSERVO_SOURCE_DIR) + "/fem_server/objects/foam_arch.msh");
    NodePartition part;
    part.fixed = mesh.node_groups.at(kStaticGroup);
    part.manipulated = mesh.node_groups.at(kManipulatedGroup);
    part.feature = mesh.node_groups.at(kFeatureGroup);
    const FemModel model(std::move(mesh), FemParams(), std::move(part));
    FemData data(model);
    PrintModel("foam_arch", model, TimeSteps(model, &data, 1000));
  }
  {
    // A/B of the plain-loop kernels for small supernodes, interleaved so that
    // both see the same machine load.
    const FemModel model = MakeModel({4, 5, 14}, Ordering::kAmd);
    FemData data(model);
    for (int round = 0; round < 1; ++round) {
      for (int n : {0, 16, 24}) {
        dense::SetSmallKernelSize(n);
        const StepTiming t = TimeSteps(model, &data, 300);
        std::printf("small-kernel size %2d: step median %.3f ms (CPU)\n", n, t.step.median_ms);
      }
    }
    dense::SetSmallKernelSize(0);
  }
  if (quick) return 0;
  const FemModel model_450 = MakeModel({4, 5, 14}, Ordering::kAmd);
  FemData data_450(model_450);
  TimeSteps(model_450, &data_450, 10);
  const double dense_ms = DenseStepMs(model_450, &data_450, 5);
  std::printf("dense Schur formula (eq. 11, 21-22, dense LLT/LU), element pass included: %.1f ms\n", dense_ms);
  // The dense reference also computes J_S; the sparse Linearize with J_S:
  std::vector<double> sparse_qs;
  for (int k = 0; k < 200; ++k) {
    const double t0 = Clock::Now();
    Linearize(model_450, &data_450, true);
    sparse_qs.push_back(Clock::Now() - t0);
  }
  const double sparse_qs_ms = Summarise(sparse_qs).median_ms;
  std::printf("sparse Linearize with J_D, gamma and J_S: %.3f ms; dense / sparse = %.0f x\n", sparse_qs_ms,
              dense_ms / sparse_qs_ms);

  std::printf("\n== scaling (single thread unless stated)\n");
  struct Size {
    std::array<int, 3> cells;
    int reps;
  };
  const Size sizes[] = {{{4, 5, 14}, 1000}, {{9, 9, 9}, 300}, {{9, 9, 19}, 100}, {{9, 19, 24}, 20}, {{19, 19, 24}, 8}};
  double step_2000 = 0.0, step_2000_2t = 0.0;
  std::vector<std::pair<int, double>> table;
  for (const Size& size : sizes) {
    double best = 1e30;
    for (Ordering o : {Ordering::kAmd, Ordering::kNestedDissection}) {
      const FemModel model = MakeModel(size.cells, o);
      FemData data(model);
      const StepTiming t = TimeSteps(model, &data, size.reps);
      PrintModel(o == Ordering::kAmd ? "AMD" : "ND", model, t);
      best = std::min(best, t.step.median_ms);
      if (model.num_nodes() == 2000) {
        dense::SetBlasThreads(2);
        FemData data2(model);
        const StepTiming t2 = TimeSteps(model, &data2, size.reps);
        PrintModel(o == Ordering::kAmd ? "AMD 2thr" : "ND 2thr", model, t2);
        dense::SetBlasThreads(1);
        step_2000_2t = step_2000_2t == 0.0 ? t2.step.median_ms : std::min(step_2000_2t, t2.step.median_ms);
      }
    }
    const int nodes = (size.cells[0] + 1) * (size.cells[1] + 1) * (size.cells[2] + 1);
    if (nodes == 2000) step_2000 = best;
    table.emplace_back(nodes, best);
  }
  std::printf("\n2000 nodes: %.2f ms single thread, %.2f ms with 2 BLAS threads (%.0f Hz)\n", step_2000,
              step_2000_2t, 1e3 / std::min(step_2000, step_2000_2t));
  std::printf("\nBENCH fem_step_450_ms %.4f ms\n", step_450);
  std::printf("BENCH fem_dense_over_sparse_450 %.1f x\n", dense_ms / sparse_qs_ms);
  std::printf("BENCH fem_step_2000_ms %.3f ms\n", std::min(step_2000, step_2000_2t));
  // One line per size of the table; 450 and 2000 are the lines above (the
  // 2,000-step figure and the best of one or two threads).
  for (const auto& [nodes, ms] : table) {
    if (nodes != 450 && nodes != 2000) std::printf("BENCH fem_step_%d_ms %.3f ms\n", nodes, ms);
  }
  return 0;
}

}  // namespace
}  // namespace femservo::fem

int main(int argc, char** argv) { return femservo::fem::Main(argc, argv); }
