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
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "fem_server/mesh/gmsh_loader.h"
#include "fem_server/mesh/group_names.h"
#include "fem_server/physics/cpu_features.h"
#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/dense_kernels.h"
#include "fem_server/physics/dense_reference.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/free_system.h"
#include "fem_server/physics/front_kernels.h"
#include "fem_server/physics/tet_kernels.h"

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

int g_only_nodes = 0;  // FEMSERVO_BENCH_NODES

struct Stats {
  double median_ms, p99_ms;
};

Stats Summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {1e3 * t[t.size() / 2], 1e3 * t[std::min(t.size() - 1, (t.size() * 99) / 100)]};
}

// The kernels a figure ran with, for its BENCH line: a figure of one CPU
// says nothing of another without it (issue 26).
std::string Isa() {
  return std::string(front::KernelName()) + " front kernels, " + tet_kernels::KernelName() + " element kernel";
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

// Factor flops of one lane of the two-core schedule.
double LaneFlops(const SupernodalSymbolic& sym, int lane) {
  double f = 0.0;
  for (int s : sym.lane_supernodes(lane)) {
    const double nc = sym.num_cols(s), nb = sym.num_rows(s) - sym.num_cols(s);
    f += nc * nc * nc / 3.0 + nb * nc * nc + nb * nb * nc;
  }
  return f;
}

void PrintModel(const char* label, const FemModel& model, const StepTiming& t) {
  const SupernodalSymbolic& s = model.symbolic();
  std::printf("%-10s nodes %6d  free DOFs %6d  tets %6d  supernodes %5d  nnz(L) %9ld  factor %.2e flop | "
              "step median %8.3f ms  p99 %8.3f ms | elements %7.3f  linearize %8.3f | wall median %8.3f p99 %8.3f ms\n",
              label, model.num_nodes(), model.num_free_dofs(), model.num_tets(), s.num_supernodes(), s.nnz_l(),
              s.factor_flops(), t.step.median_ms, t.step.p99_ms, t.element.median_ms, t.linearize.median_ms,
              t.wall.median_ms, t.wall.p99_ms);
}

// Medians of the phases of Linearize at the current state: element pass,
// numeric factorisation of A_D's free block, one 7-RHS solve.
void PrintPhases(const char* label, const FemModel& model, FemData* data, int reps) {
  const double h = model.params().time_step;
  const double c_m = 1.0 + h * model.params().rayleigh_mass;
  const double c_k = h * model.params().rayleigh_stiffness + h * h;
  std::vector<double> element, factor, solve;
  for (int k = 0; k < reps; ++k) {
    const double t0 = Clock::Now();
    EvaluateElasticForces(model, data);
    const double t1 = Clock::Now();
    FactorFreeBlock(model, *data, c_m, c_k, h * h, &data->factor_d);
    const double t2 = Clock::Now();
    data->factor_d.Solve(data->rhs.data(), static_cast<int>(data->rhs.rows()), 7);
    const double t3 = Clock::Now();
    element.push_back(t1 - t0);
    factor.push_back(t2 - t1);
    solve.push_back(t3 - t2);
  }
  std::printf("%-10s phases (median ms): elements %.3f  factor %.3f  7-RHS solve %.3f  [%s element kernel; %s front "
              "kernels below %d rows, OpenBLAS core %s]\n",
              label, Summarise(element).median_ms, Summarise(factor).median_ms, Summarise(solve).median_ms,
              tet_kernels::KernelName(), front::KernelName(), SupernodalFactor::BlasMinRows(),
              BlasCoreName()[0] != '\0' ? BlasCoreName() : "none");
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

// The 450-node step with the AVX2 front kernels forced (UseKernels, the
// switch of the A/B above), as fem_step_450_ms is measured: the figure of an
// AVX2-only CPU on any CPU that has AVX2 (issue 26). 0 when this CPU has no
// AVX2 build to run.
double Step450Avx2() {
  if (!front::UseKernels("avx2")) return 0.0;
  const FemModel model = MakeModel({4, 5, 14}, Ordering::kAmd);
  FemData data(model);
  const StepTiming t = TimeSteps(model, &data, 2000);
  const double ms = t.step.median_ms;
  front::UseKernels("best");
  return ms;
}

void PrintStep450Avx2(double ms) {
  if (ms == 0.0) {
    std::printf("fem_step_450_avx2_ms: this CPU runs no AVX2 front kernels (%s)\n", front::KernelName());
    return;
  }
  std::printf("BENCH fem_step_450_avx2_ms %.4f ms (avx2 front kernels forced, %s element kernel)\n", ms,
              tet_kernels::KernelName());
}

// The scaling table: each box size with both orderings; the best median per
// size goes to *table, the 2,000-node figure (best of 1 and 2 threads) to *step_2000.
int Scaling(double* step_2000_out, std::vector<std::pair<int, double>>* table_out) {
  std::printf("\n== scaling (single thread unless stated)\n");
  struct Size {
    std::array<int, 3> cells;
    int reps;
  };
  const Size sizes[] = {{{4, 5, 14}, 1000}, {{9, 9, 9}, 300}, {{9, 9, 19}, 100}, {{9, 19, 24}, 20}, {{19, 19, 24}, 8}};
  double step_2000 = 0.0, step_2000_2t = 0.0, main_cpu_2000_2t = 0.0;
  std::vector<std::pair<int, double>> table;
  for (const Size& size : sizes) {
    const int nodes = (size.cells[0] + 1) * (size.cells[1] + 1) * (size.cells[2] + 1);
    if (g_only_nodes > 0 && nodes != g_only_nodes) continue;
    double best = 1e30;
    for (Ordering o : {Ordering::kAmd, Ordering::kNestedDissection}) {
      const FemModel model = MakeModel(size.cells, o);
      FemData data(model);
      const StepTiming t = TimeSteps(model, &data, size.reps);
      PrintModel(o == Ordering::kAmd ? "AMD" : "ND", model, t);
      PrintPhases(o == Ordering::kAmd ? "AMD" : "ND", model, &data, std::max(3, size.reps / 4));
      best = std::min(best, t.step.median_ms);
      if (model.num_nodes() == 2000) {
        // Two threads (FemData's helper thread: the two lanes of the
        // factorisation and of the solves): wall time is what counts.
        FemData data2(model, 2);
        const StepTiming t2 = TimeSteps(model, &data2, size.reps);
        PrintModel(o == Ordering::kAmd ? "AMD 2thr" : "ND 2thr", model, t2);
        const SupernodalSymbolic& sym = model.symbolic();
        std::printf("           lanes: factor flops %.2e | %.2e | top %.2e; helper thread CPU %.3f ms per step\n",
                    LaneFlops(sym, 0), LaneFlops(sym, 1), LaneFlops(sym, SupernodalSymbolic::kTopLane),
                    1e3 * data2.worker.get()->busy_cpu_seconds() / (size.reps + 5));
        if (step_2000_2t == 0.0 || t2.wall.median_ms < step_2000_2t) {
          step_2000_2t = t2.wall.median_ms;
          main_cpu_2000_2t = t2.step.median_ms;
        }
      }
    }
    if (nodes == 2000) step_2000 = best;
    table.emplace_back(nodes, best);
  }
  std::printf("\n2000 nodes: %.2f ms single thread (CPU time), %.2f ms wall with 2 threads (%.0f Hz)\n",
              step_2000, step_2000_2t, 1e3 / step_2000_2t);
  if (step_2000_out != nullptr) *step_2000_out = step_2000_2t;
  // The two-thread step's critical path if both cores were free: the main
  // thread's CPU time (it runs lane 0 and every sequential part; the helper
  // finishes its lane first, see "helper thread CPU" above).
  if (step_2000_2t > 0.0) {
    std::printf("BENCH fem_step_2000_main_thread_cpu_ms %.3f ms (%s)\n", main_cpu_2000_2t, Isa().c_str());
  }
  if (step_2000 > 0.0) std::printf("BENCH fem_step_2000_1thread_ms %.3f ms (%s)\n", step_2000, Isa().c_str());
  if (table_out != nullptr) *table_out = table;
  return 0;
}

int Main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  dense::SetBlasThreads(1);
  benchmark::Initialize(&argc, argv);
  // FEMSERVO_BLAS_MIN_ROWS: A/B of the front-size threshold of SupernodalFactor.
  if (const char* rows = std::getenv("FEMSERVO_BLAS_MIN_ROWS")) SupernodalFactor::SetBlasMinRows(std::atoi(rows));
  // FEMSERVO_BENCH_NODES: run the scaling table at that size only.
  if (const char* nodes = std::getenv("FEMSERVO_BENCH_NODES")) g_only_nodes = std::atoi(nodes);
  const std::string mode = argc > 1 ? argv[1] : "";
  const bool quick = mode == "--quick";      // 450 nodes only
  const bool scaling = mode == "--scaling";  // the scaling table only
  if (!scaling) benchmark::RunSpecifiedBenchmarks();

  if (scaling) return Scaling(nullptr, nullptr);
  std::printf("\n== 450-node object, single thread, 2000 steps\n");
  double step_450 = 0.0, step_arch = 0.0;
  for (Ordering o : {Ordering::kAmd, Ordering::kNestedDissection}) {
    const FemModel model = MakeModel({4, 5, 14}, o);
    FemData data(model);
    const StepTiming t = TimeSteps(model, &data, 2000);
    PrintModel(o == Ordering::kAmd ? "AMD" : "ND", model, t);
    PrintPhases(o == Ordering::kAmd ? "AMD" : "ND", model, &data, 500);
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
    const StepTiming t = TimeSteps(model, &data, 1000);
    PrintModel("foam_arch", model, t);
    step_arch = t.step.median_ms;
  }
  {
    // A/B of the front kernels against the system BLAS, interleaved so that
    // both see the same machine load.
    const FemModel model = MakeModel({4, 5, 14}, Ordering::kAmd);
    FemData data(model);
    const int saved = SupernodalFactor::BlasMinRows();
    for (int round = 0; round < 2; ++round) {
      for (int rows : {0, 1 << 30}) {
        SupernodalFactor::SetBlasMinRows(rows);
        const StepTiming t = TimeSteps(model, &data, 300);
        std::printf("fronts through %s: step median %.3f ms (CPU)\n", rows == 0 ? "BLAS" : front::KernelName(),
                    t.step.median_ms);
      }
    }
    // And our AVX2 build against the AVX-512 one, all fronts ours.
    SupernodalFactor::SetBlasMinRows(1 << 30);
    for (int round = 0; round < 2; ++round) {
      for (const char* kernels : {"avx2", "avx512"}) {
        if (!front::UseKernels(kernels)) continue;
        const StepTiming t = TimeSteps(model, &data, 300);
        std::printf("fronts through %s: step median %.3f ms (CPU)\n", kernels, t.step.median_ms);
      }
    }
    front::UseKernels("best");
    SupernodalFactor::SetBlasMinRows(saved);
  }
  const double step_450_avx2 = Step450Avx2();
  if (quick) {
    std::printf("\nBENCH fem_step_450_ms %.4f ms (%s)\n", step_450, Isa().c_str());
    PrintStep450Avx2(step_450_avx2);
    return 0;
  }
  const FemModel model_450 = MakeModel({4, 5, 14}, Ordering::kAmd);
  FemData data_450(model_450);
  TimeSteps(model_450, &data_450, 10);
  const double dense_ms = DenseStepMs(model_450, &data_450, 5);
  std::printf("dense Schur formula (eq. 11, 21-22, dense LLT/LU), element pass included: %.1f ms\n", dense_ms);
  // The dense reference also computes J_S; the sparse Linearize with J_S:
  std::vector<double> sparse_qs;
  for (int k = 0; k < 200; ++k) {
    data_450.elements_current = false;  // the same state each time: the element pass is counted, as in the dense one
    const double t0 = Clock::Now();
    Linearize(model_450, &data_450, true);
    sparse_qs.push_back(Clock::Now() - t0);
  }
  const double sparse_qs_ms = Summarise(sparse_qs).median_ms;
  std::printf("sparse Linearize with J_D, gamma and J_S: %.3f ms; dense / sparse = %.0f x\n", sparse_qs_ms,
              dense_ms / sparse_qs_ms);

  double step_2000 = 0.0;
  std::vector<std::pair<int, double>> table;
  Scaling(&step_2000, &table);
  const std::string isa = Isa();
  std::printf("\nBENCH fem_step_450_ms %.4f ms (%s)\n", step_450, isa.c_str());
  PrintStep450Avx2(step_450_avx2);
  // The shipped reference object of the paper's 450-node size
  // (fem_server/objects/foam_arch.msh, 444 nodes, its own groups).
  std::printf("BENCH fem_step_arch_444_ms %.4f ms (%s)\n", step_arch, isa.c_str());
  std::printf("BENCH fem_dense_over_sparse_450 %.1f x (%s)\n", dense_ms / sparse_qs_ms, isa.c_str());
  std::printf("BENCH fem_step_2000_ms %.3f ms (%s)\n", step_2000, isa.c_str());
  // One line per size of the table; 450 and 2000 are the lines above (the
  // 2,000-step figure and the best of one or two threads).
  for (const auto& [nodes, ms] : table) {
    if (nodes != 450 && nodes != 2000) std::printf("BENCH fem_step_%d_ms %.3f ms (%s)\n", nodes, ms, isa.c_str());
  }
  return 0;
}

}  // namespace
}  // namespace femservo::fem

int main(int argc, char** argv) { return femservo::fem::Main(argc, argv); }
