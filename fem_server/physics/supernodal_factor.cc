#include "fem_server/physics/supernodal_factor.h"

#include <algorithm>
#include <cstring>

#include "fem_server/physics/cpu_features.h"
#include "fem_server/physics/dense_kernels.h"
#include "fem_server/physics/front_kernels.h"

namespace femservo::fem {
namespace {
// Where OpenBLAS runs AVX-512 dgemm kernels it beats the AVX2 front kernels
// from about 48 rows up: 450-node step 1.62 ms against 2.43 ms with 512
// (bench/fem, FEMSERVO_BLAS_MIN_ROWS A/B, an earlier 2-vCPU VM). Where it
// runs its Haswell kernels (OpenBLAS 0.3.21 on AMD EPYC family 26, which has
// AVX-512), the front kernels win up to 512 rows: 1.11 ms against 1.35 ms
// with 48, factor 0.48 against 0.62 ms, 7-RHS solve 0.18 against 0.28 ms.
// Chosen by the BLAS's core type, not by timing, so a run is reproducible.
int DefaultBlasMinRows() { return BlasHasAvx512Kernels() ? 48 : 512; }
int g_blas_min_rows = DefaultBlasMinRows();  // NOLINT: tunable through SetBlasMinRows
}  // namespace

void SupernodalFactor::SetBlasMinRows(int rows) { g_blas_min_rows = rows; }
int SupernodalFactor::BlasMinRows() { return g_blas_min_rows; }

SupernodalFactor::SupernodalFactor(const SupernodalSymbolic& symbolic, int max_rhs)
    : symbolic_(&symbolic),
      max_rhs_(max_rhs),
      l_(symbolic.l_size()),
      front_stride_(std::max(1L, static_cast<long>(symbolic.max_below()) * symbolic.max_below())),
      updates_(std::max(1L, symbolic.update_size())),
      gather_stride_(static_cast<long>(std::max(1, symbolic.max_below())) * max_rhs),
      top_rhs_(std::max(1L, static_cast<long>(symbolic.num_top_dofs()) * max_rhs)) {
  front_.resize(4 * front_stride_);
  gather_.resize(2 * gather_stride_);
  const int ns = symbolic.num_supernodes();
  update_in_place_.assign(ns, 0);
  for (int lane : {0, 1, SupernodalSymbolic::kTopLane}) {
    const std::vector<int>& sns = symbolic.lane_supernodes(lane);
    for (size_t i = 0; i + 1 < sns.size(); ++i) update_in_place_[sns[i]] = symbolic.parent(sns[i]) == sns[i + 1];
  }
  panel_rows_.assign(ns, 0);
  for (int c = 0; c < ns; ++c) {
    const int p = symbolic.parent(c), nbc = symbolic.num_rows(c) - symbolic.num_cols(c);
    if (p < 0) continue;
    const int* rel = symbolic.relative_rows(c);
    panel_rows_[c] = static_cast<int>(std::lower_bound(rel, rel + nbc, symbolic.num_cols(p)) - rel);
  }
}

void SupernodalFactor::ExtendAdd(int c, const double* u, int b_begin, int b_end, int s, double* lp,
                                 double* f22) const {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
  const int nbc = sym.num_rows(c) - sym.num_cols(c);
  const int* rel = sym.relative_rows(c);
  for (int b = b_begin; b < b_end; ++b) {
    const double* ucol = u + static_cast<long>(b) * nbc;
    double* col = rel[b] < nc ? lp + static_cast<long>(rel[b]) * nr
                              : f22 + static_cast<long>(rel[b] - nc) * nb - nc;
    // Rows come in node triples (3 DOFs, consecutive in the parent too):
    // finish b's triple, then whole triples.
    int a = b;
    for (; a % 3 != 0; ++a) col[rel[a]] += ucol[a];
    for (; a < nbc; a += 3) {
      double* d = col + rel[a];
      d[0] += ucol[a];
      d[1] += ucol[a + 1];
      d[2] += ucol[a + 2];
    }
  }
}

const double* SupernodalFactor::UpdateOf(int c, const double* previous) const {
  return update_in_place_[c] ? previous : updates_.data() + symbolic_->update_offset(c);
}

// The front of s is split: its first num_cols columns (the panel of L,
// num_rows x num_cols, ld num_rows) are assembled and factorised in place in
// l_; the trailing num_below x num_below block (the update matrix) in a lane
// workspace, where FactorFront sets it and the children's updates are added
// after. Only lower triangles are read (the assembly may also write the
// upper part of 3x3 diagonal blocks). previous: the update workspace of the
// lane's previous supernode.
double* SupernodalFactor::BeginFront(int s, const double* previous) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nr = sym.num_rows(s), nc = sym.num_cols(s);
  double* lp = l_.data() + sym.l_offset(s);
  // All of it, in one fill: the upper triangle's zeros cost less than a
  // fill per column.
  std::fill(lp, lp + static_cast<long>(nr) * nc, 0.0);
  // The children's update columns that fall in the panel.
  for (const int* c = sym.children_begin(s); c != sym.children_end(s); ++c) {
    ExtendAdd(*c, UpdateOf(*c, previous), 0, panel_rows_[*c], s, lp, nullptr);
  }
  return lp;
}

bool SupernodalFactor::EndFront(int s, const double* previous, double* f22) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
  double* lp = l_.data() + sym.l_offset(s);
  if (nr < g_blas_min_rows) {
    if (!front::FactorFront(nr, nc, lp, f22)) return false;
  } else {
    if (!dense::Potrf(nc, lp, nr)) return false;
    if (nb > 0) {
      dense::TrsmRightLowerTrans(nb, nc, lp, nr, lp + nc, nr);
      dense::SyrkLowerNegated(nb, nc, lp + nc, nr, f22, nb);
    }
  }
  if (nb == 0) return true;
  // f22 = -L21 L21^T: add the rest of the children's updates.
  for (const int* c = sym.children_begin(s); c != sym.children_end(s); ++c) {
    const int nbc = sym.num_rows(*c) - sym.num_cols(*c);
    ExtendAdd(*c, UpdateOf(*c, previous), panel_rows_[*c], nbc, s, lp, f22);
  }
  if (update_in_place_[s]) return true;  // the parent reads it in f22
  // To the lane's update stack, where it may overlap the children's
  // updates, which are consumed.
  double* u = updates_.data() + sym.update_offset(s);
  for (int b = 0; b < nb; ++b) {
    const long o = static_cast<long>(b) * nb + b;
    std::memcpy(u + o, f22 + o, sizeof(double) * (nb - b));
  }
  return true;
}

void SupernodalFactor::ForwardLane(int lane, double* x_all, int ldx, int k_all, double* g, double* top_all,
                                   const SolvePruning& pruning) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nt = sym.num_top_dofs();
  for (int s : sym.lane_supernodes(lane)) {
    // Outside the forward_only set the sparse columns stay zero: this
    // supernode solves the others only.
    const int c0 = pruning.forward_only != nullptr && pruning.forward_only[s] == 0 ? pruning.sparse_cols : 0;
    if (c0 >= k_all) continue;
    double* x = x_all + static_cast<long>(c0) * ldx;
    double* top = top_all == nullptr ? nullptr : top_all + static_cast<long>(c0) * nt;
    const int k = k_all - c0;
    const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
    const double* l = l_.data() + sym.l_offset(s);
    double* xs = x + sym.first_dof(s);
    if (nr < g_blas_min_rows) {
      front::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
    } else {
      dense::TrsmLeftLower(nc, k, l, nr, xs, ldx);
      if (nb > 0) dense::Gemm(false, nb, k, nc, -1.0, l + nc, nr, xs, ldx, 0.0, g, nb);
    }
    if (nb == 0) continue;
    const int* rows = sym.rows(s) + nc;
    for (int j = 0; j < k; ++j) {
      double* xj = x + static_cast<long>(j) * ldx;
      const double* gj = g + static_cast<long>(j) * nb;
      if (top == nullptr) {
        for (int a = 0; a < nb; ++a) xj[rows[a]] += gj[a];
        continue;
      }
      double* tj = top + static_cast<long>(j) * nt;
      for (int a = 0; a < nb; ++a) {
        const int t = sym.top_index(rows[a]);
        if (t >= 0) {
          tj[t] += gj[a];
        } else {
          xj[rows[a]] += gj[a];
        }
      }
    }
  }
}

void SupernodalFactor::BackwardLane(int lane, double* x, int ldx, int k, double* g, const char* only) {
  const SupernodalSymbolic& sym = *symbolic_;
  const std::vector<int>& sns = sym.lane_supernodes(lane);
  for (auto it = sns.rbegin(); it != sns.rend(); ++it) {
    const int s = *it;
    // x of s needs only x of its ancestors (the rows below it), which a set
    // closed under parent holds.
    if (only != nullptr && only[s] == 0) continue;
    const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
    const double* l = l_.data() + sym.l_offset(s);
    double* xs = x + sym.first_dof(s);
    if (nb > 0) {
      const int* rows = sym.rows(s) + nc;
      for (int j = 0; j < k; ++j) {
        const double* xj = x + static_cast<long>(j) * ldx;
        double* gj = g + static_cast<long>(j) * nb;
        for (int a = 0; a < nb; ++a) gj[a] = xj[rows[a]];
      }
    }
    if (nr < g_blas_min_rows) {
      front::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
      continue;
    }
    if (nb > 0) dense::Gemm(true, nc, k, nb, -1.0, l + nc, nr, g, nb, 1.0, xs, ldx);
    dense::TrsmLeftLowerTrans(nc, k, l, nr, xs, ldx);
  }
}

void SupernodalFactor::Solve(double* x, int ldx, int k, WorkerThread* worker, const SolvePruning& pruning) {
  const SupernodalSymbolic& sym = *symbolic_;
  constexpr int kTop = SupernodalSymbolic::kTopLane;
  struct Task {
    SupernodalFactor* self;
    double* x;
    int ldx, k;
    bool forward;
    const SolvePruning* pruning;
  };
  if (worker == nullptr || !sym.parallel()) {
    for (int lane : {0, 1, kTop}) ForwardLane(lane, x, ldx, k, gather_.data(), nullptr, pruning);
    for (int lane : {kTop, 1, 0}) BackwardLane(lane, x, ldx, k, gather_.data(), pruning.backward_only);
    return;
  }
  // L y = b: lanes 0 and 1 at once (lane 1 adds into top-lane rows through
  // top_rhs_), then the top lane; L^T x = y: the top lane, then both lanes.
  const int nt = sym.num_top_dofs();
  std::fill(top_rhs_.begin(), top_rhs_.begin() + static_cast<long>(nt) * k, 0.0);
  Task task{this, x, ldx, k, true, &pruning};
  auto lane1 = [](void* p) {
    Task* t = static_cast<Task*>(p);
    double* g = t->self->gather_.data() + t->self->gather_stride_;
    if (t->forward) {
      t->self->ForwardLane(1, t->x, t->ldx, t->k, g, t->self->top_rhs_.data(), *t->pruning);
    } else {
      t->self->BackwardLane(1, t->x, t->ldx, t->k, g, t->pruning->backward_only);
    }
  };
  worker->Start(lane1, &task);
  ForwardLane(0, x, ldx, k, gather_.data(), nullptr, pruning);
  worker->Wait();
  for (int s : sym.lane_supernodes(kTop)) {
    for (int j = 0; j < k; ++j) {
      double* xj = x + static_cast<long>(j) * ldx;
      const double* tj = top_rhs_.data() + static_cast<long>(j) * nt;
      for (int d = sym.first_dof(s); d < sym.first_dof(s) + sym.num_cols(s); ++d) xj[d] += tj[sym.top_index(d)];
    }
  }
  ForwardLane(kTop, x, ldx, k, gather_.data(), nullptr, pruning);
  BackwardLane(kTop, x, ldx, k, gather_.data(), pruning.backward_only);
  task.forward = false;
  worker->Start(lane1, &task);
  BackwardLane(0, x, ldx, k, gather_.data(), pruning.backward_only);
  worker->Wait();
}

}  // namespace femservo::fem
