#pragma once
/// @file
/// The Cholesky factor of a free block (A_D, K) that FemData holds: the
/// project's SupernodalFactor for meshes below kCholmodMinFreeNodes free
/// nodes, CHOLMOD (cholmod_factor.h, one thread) from there, where the
/// measured margin of the project's factor has gone (bench/fem/
/// cholmod_factor_bench.cc). The choice is made once, when FemData is built,
/// from the model's number of free nodes.

#include <memory>
#include <optional>
#include <utility>

#include "fem_server/physics/cholmod_factor.h"
#include "fem_server/physics/supernodal_factor.h"

namespace femservo::fem {

/// From this many free nodes the FEM step factors with CHOLMOD: 50,000, just
/// above the largest size measured (40,000 nodes, where the project's factor
/// was still 7 % faster; the figures are in free_factor.cc).
extern const int kCholmodMinFreeNodes;

/// Either factor behind one interface. Copyable (deep), like FemData.
class FreeFactor {
 public:
  /// The backend by model.num_free_nodes() against CholmodMinFreeNodes().
  FreeFactor(const FemModel& model, int max_rhs);
  FreeFactor(const FreeFactor& other);
  FreeFactor& operator=(const FreeFactor& other);

  /// Factor of the free block of c_m M + c_k K_el + c_e K_ext (see
  /// FactorFreeBlock). Returns false if it is not positive definite.
  bool Factorize(const FemModel& model, const FemData& data, double c_m, double c_k, double c_e, WorkerThread* worker);

  /// SupernodalFactor::Factorize with a front assembler, for tests of the
  /// supernodal backend. Precondition: !uses_cholmod() (aborts otherwise).
  template <typename AssembleFn>
  bool Factorize(AssembleFn&& assemble, WorkerThread* worker = nullptr) {
    return supernodal().Factorize(std::forward<AssembleFn>(assemble), worker);
  }

  /// Solves A X = B in place (SupernodalFactor::Solve; the worker is
  /// unused by CHOLMOD, which solves it all: pruning only allows skipping).
  /// Precondition: valid().
  void Solve(double* x, int ldx, int k, WorkerThread* worker = nullptr, const SolvePruning& pruning = {});

  bool valid() const;
  bool uses_cholmod() const { return cholmod_ != nullptr; }
  /// The supernodal backend. Aborts if uses_cholmod().
  SupernodalFactor& supernodal();

  /// The threshold the constructor compares with (kCholmodMinFreeNodes
  /// unless set). For tests and benchmarks; global, not thread-safe, read
  /// only when a FreeFactor is built.
  static void SetCholmodMinFreeNodes(int nodes);
  static int CholmodMinFreeNodes();

 private:
  std::optional<SupernodalFactor> supernodal_;
  std::unique_ptr<CholmodFactor> cholmod_;
};

}  // namespace femservo::fem
