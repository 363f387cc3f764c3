#include "fem_server/physics/supernodal_factor.h"

#include <algorithm>
#include <cstring>

#include "fem_server/physics/dense_kernels.h"

namespace femservo::fem {

SupernodalFactor::SupernodalFactor(const SupernodalSymbolic& symbolic, int max_rhs)
    : symbolic_(&symbolic),
      max_rhs_(max_rhs),
      l_(symbolic.l_size()),
      front_(std::max<size_t>(1, static_cast<size_t>(symbolic.max_below()) * symbolic.max_below())),
      stack_(std::max(1L, symbolic.max_stack())),
      gather_(static_cast<size_t>(std::max(1, symbolic.max_below())) * max_rhs) {}

// The front of s is split: its first num_cols columns (the panel of L,
// num_rows x num_cols, ld num_rows) are assembled and factorised in place in
// l_; the trailing num_below x num_below block (the update matrix) in front_.
// Only lower triangles are zeroed and used (plus the upper part of 3x3
// diagonal blocks that the assembly writes, hence the -2).
double* SupernodalFactor::BeginFront(int s) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
  double* lp = l_.data() + sym.l_offset(s);
  double* f22 = front_.data();
  for (int j = 0; j < nc; ++j) {
    const int first = std::max(0, j - 2);
    std::fill(lp + static_cast<long>(j) * nr + first, lp + static_cast<long>(j + 1) * nr, 0.0);
  }
  for (int j = 0; j < nb; ++j) {
    std::fill(f22 + static_cast<long>(j) * nb + j, f22 + static_cast<long>(j + 1) * nb, 0.0);
  }
  // Extend-add the update matrices of the children, on top of the stack in
  // increasing order (postorder), so they are popped from the last child.
  for (const int* c = sym.children_end(s); c != sym.children_begin(s);) {
    --c;
    const int nbc = sym.num_rows(*c) - sym.num_cols(*c);
    stack_top_ -= static_cast<long>(nbc) * nbc;
    const double* u = stack_.data() + stack_top_;
    const int* rel = sym.relative_rows(*c);
    for (int b = 0; b < nbc; ++b) {
      const double* ucol = u + static_cast<long>(b) * nbc;
      if (rel[b] < nc) {
        double* col = lp + static_cast<long>(rel[b]) * nr;
        for (int a = b; a < nbc; ++a) col[rel[a]] += ucol[a];
      } else {
        double* col = f22 + static_cast<long>(rel[b] - nc) * nb - nc;
        for (int a = b; a < nbc; ++a) col[rel[a]] += ucol[a];
      }
    }
  }
  return lp;
}

bool SupernodalFactor::EndFront(int s) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
  double* lp = l_.data() + sym.l_offset(s);
  double* f22 = front_.data();
  if (!dense::Potrf(nc, lp, nr)) return false;
  if (nb > 0) {
    dense::TrsmRightLowerTrans(nb, nc, lp, nr, lp + nc, nr);
    dense::SyrkLowerMinus(nb, nc, lp + nc, nr, f22, nb);
    double* u = stack_.data() + stack_top_;
    for (int b = 0; b < nb; ++b) {
      const long o = static_cast<long>(b) * nb + b;
      std::memcpy(u + o, f22 + o, sizeof(double) * (nb - b));
    }
    stack_top_ += static_cast<long>(nb) * nb;
  }
  return true;
}

void SupernodalFactor::Solve(double* x, int ldx, int k) {
  const SupernodalSymbolic& sym = *symbolic_;
  const int ns = sym.num_supernodes();
  double* g = gather_.data();
  for (int s = 0; s < ns; ++s) {  // L y = b
    const int nr = sym.num_rows(s), nc = sym.num_cols(s), nb = nr - nc;
    const double* l = l_.data() + sym.l_offset(s);
    double* xs = x + sym.first_dof(s);
    dense::TrsmLeftLower(nc, k, l, nr, xs, ldx);
    if (nb == 0) continue;
    dense::Gemm(false, nb, k, nc, 1.0, l + nc, nr, xs, ldx, 0.0, g, nb);
    const int* rows = sym.rows(s) + nc;
    for (int j = 0; j < k; ++j) {
      double* xj = x + static_cast<long>(j) * ldx;
      const double* gj = g + static_cast<long>(j) * nb;
      for (int a = 0; a < nb; ++a) xj[rows[a]] -= gj[a];
    }
  }
  for (int s = ns - 1; s >= 0; --s) {  // L^T x = y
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
      dense::Gemm(true, nc, k, nb, -1.0, l + nc, nr, g, nb, 1.0, xs, ldx);
    }
    dense::TrsmLeftLowerTrans(nc, k, l, nr, xs, ldx);
  }
}

}  // namespace femservo::fem
