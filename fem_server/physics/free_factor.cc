#include "fem_server/physics/free_factor.h"

#include <cstdio>
#include <cstdlib>

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

// bench/fem/cholmod_factor_bench --crossover, release build, 2026-12-21, AMD
// EPYC 2 vCPU without AVX-512 (AVX2 front kernels at -O3, OpenBLAS Zen
// kernels, one thread each, CHOLMOD picking METIS from 5,000 nodes): project
// factor / CHOLMOD factor on the step's A_D of foam boxes = 0.37 at 450
// nodes, 0.53 at 2,000, 0.80 at 5,000, 0.88 at 10,000 (27,600 free DOFs),
// 0.96 at 20,000, 0.99 at 30,000, 0.93 at 40,000 (38,000 free nodes, 6.9 s
// against 7.5 s). CHOLMOD was not faster at any measured size: both spend
// the large fronts in the same BLAS, and the ratio levels off at parity. The
// threshold sits just above the largest measured object, where the trend
// reaches parity and CHOLMOD's METIS ordering already has 3 % less fill; no
// object of this project is near it (the shipped ones have 450-2,000 nodes).
const int kCholmodMinFreeNodes = 50000;

namespace {
int g_cholmod_min_free_nodes = kCholmodMinFreeNodes;  // NOLINT: tunable through SetCholmodMinFreeNodes
}  // namespace

void FreeFactor::SetCholmodMinFreeNodes(int nodes) { g_cholmod_min_free_nodes = nodes; }
int FreeFactor::CholmodMinFreeNodes() { return g_cholmod_min_free_nodes; }

FreeFactor::FreeFactor(const FemModel& model, int max_rhs) {
  if (model.num_free_nodes() >= g_cholmod_min_free_nodes) {
    cholmod_ = std::make_unique<CholmodFactor>(model, max_rhs);
  } else {
    supernodal_.emplace(model.symbolic(), max_rhs);
  }
}

FreeFactor::FreeFactor(const FreeFactor& other)
    : supernodal_(other.supernodal_),
      cholmod_(other.cholmod_ != nullptr ? std::make_unique<CholmodFactor>(*other.cholmod_) : nullptr) {}

FreeFactor& FreeFactor::operator=(const FreeFactor& other) {
  if (this == &other) return *this;
  FreeFactor copy(other);
  supernodal_ = std::move(copy.supernodal_);
  cholmod_ = std::move(copy.cholmod_);
  return *this;
}

bool FreeFactor::Factorize(const FemModel& model, const FemData& data, double c_m, double c_k, double c_e,
                           WorkerThread* worker) {
  if (cholmod_ != nullptr) return cholmod_->Factorize(model, data, c_m, c_k, c_e);
  return supernodal_->Factorize(
      [&](int s, double* front, int ld) {
        for (const FemModel::FrontEntry* e = model.front_begin(s); e != model.front_end(s); ++e) {
          Eigen::Matrix3d a = c_k * Eigen::Map<const Eigen::Matrix3d>(data.k_values.data() + 9 * e->slot);
          a.diagonal().array() += c_m * model.mass_coefficient(e->slot);
          if (e->node >= 0) a += c_e * data.k_ext.middleCols<3>(3 * e->node);
          double* dst = front + e->offset;
          for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) dst[r + c * ld] += a(r, c);
          }
        }
      },
      worker);
}

void FreeFactor::Solve(double* x, int ldx, int k, WorkerThread* worker, const SolvePruning& pruning) {
  if (cholmod_ != nullptr) return cholmod_->Solve(x, ldx, k);
  supernodal_->Solve(x, ldx, k, worker, pruning);
}

bool FreeFactor::valid() const { return cholmod_ != nullptr ? cholmod_->valid() : supernodal_->valid(); }

SupernodalFactor& FreeFactor::supernodal() {
  if (!supernodal_) {
    std::fprintf(stderr, "FreeFactor::supernodal: this factor uses CHOLMOD\n");
    std::abort();
  }
  return *supernodal_;
}

}  // namespace femservo::fem
