// The algorithms of tet_kernels.h, included by tet_kernels_avx2.cc (built
// with -mavx2 -mfma) and tet_kernels_generic.cc inside a namespace of their
// own. Internal linkage and no std or Eigen templates, so no inline function
// built for AVX2 can be picked by the linker for the generic build.
namespace {

inline double Max(double a, double b) { return a > b ? a : b; }
inline double Abs(double a) { return a < 0.0 ? -a : a; }

__attribute__((always_inline)) inline bool Newton(const double* f, double* r) {
  // R <- (g R + R^-T / g) / 2 (Higham 1986), R^-T from the cofactors
  // [b x c, c x a, a x b] / det. Quadratic convergence: once a step moves R
  // by less than 1e-6 the error left after it is ~1e-13, below the
  // round-off of the strains that use R. Scaling g = sqrt(|R^-1|_F / |R|_F)
  // only while far from orthogonal.
  double co[9];
  for (int i = 0; i < 9; ++i) r[i] = f[i];
  for (int it = 0; it < 40; ++it) {
    const double* a = r;
    const double* b = r + 3;
    const double* c = r + 6;
    co[0] = b[1] * c[2] - b[2] * c[1];
    co[1] = b[2] * c[0] - b[0] * c[2];
    co[2] = b[0] * c[1] - b[1] * c[0];
    co[3] = c[1] * a[2] - c[2] * a[1];
    co[4] = c[2] * a[0] - c[0] * a[2];
    co[5] = c[0] * a[1] - c[1] * a[0];
    co[6] = a[1] * b[2] - a[2] * b[1];
    co[7] = a[2] * b[0] - a[0] * b[2];
    co[8] = a[0] * b[1] - a[1] * b[0];
    const double det = a[0] * co[0] + a[1] * co[1] + a[2] * co[2];
    if (!(det > 0.0)) return false;
    const double inv_det = 1.0 / det;
    double change = 0.0, norm_r = 0.0, norm_inv = 0.0;
    for (int i = 0; i < 9; ++i) {
      co[i] *= inv_det;
      change = Max(change, Abs(r[i] - co[i]));
      norm_r += r[i] * r[i];
      norm_inv += co[i] * co[i];
    }
    if (change > 1e-2) {
      const double g = __builtin_sqrt(__builtin_sqrt(norm_inv / norm_r));
      const double half_g = 0.5 * g, half_inv_g = 0.5 / g;
      for (int i = 0; i < 9; ++i) r[i] = half_g * r[i] + half_inv_g * co[i];
    } else {
      for (int i = 0; i < 9; ++i) r[i] = 0.5 * (r[i] + co[i]);
      if (change < 1e-6) return true;
    }
  }
  return false;
}

// Four tets at once, one per lane (ymm registers in the AVX2 build, SSE2
// pairs in the generic one): the formulas of EvaluateTet and
// TetStiffnessBlock, then a scalar scatter lane by lane, so tets of one
// group may share nodes. A last group of fewer than four repeats its last
// tet in the spare lanes and scatters only its own. Vectors are passed by
// pointer only (a 32-byte vector by value changes the ABI without AVX).
typedef double V4 __attribute__((vector_size(32)));
typedef decltype(V4{} < V4{}) M4;
constexpr int kLanes = 4;

inline bool Any(const M4& m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }

// c = a * b, 3x3 column-major, per lane.
__attribute__((always_inline)) inline void Mul33(const V4* a, const V4* b, V4* c) {
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) c[i + 3 * j] = a[i] * b[3 * j] + a[i + 3] * b[3 * j + 1] + a[i + 6] * b[3 * j + 2];
  }
}

// Newton's scaled polar iteration of every lane of f at once (see Newton):
// a lane stops updating once it converged; failed marks the lanes that have
// det <= 0 or do not converge, and must come in set for lanes not to try.
__attribute__((always_inline)) inline void NewtonFour(const V4* f, V4* r, M4* failed) {
  const M4 zero = {0, 0, 0, 0};
  const V4 vzero = {0, 0, 0, 0};
  M4 active = *failed == zero;
  V4 co[9];
  for (int i = 0; i < 9; ++i) r[i] = f[i];
  for (int it = 0; it < 40 && Any(active); ++it) {
    const V4* a = r;
    const V4* b = r + 3;
    const V4* c = r + 6;
    co[0] = b[1] * c[2] - b[2] * c[1];
    co[1] = b[2] * c[0] - b[0] * c[2];
    co[2] = b[0] * c[1] - b[1] * c[0];
    co[3] = c[1] * a[2] - c[2] * a[1];
    co[4] = c[2] * a[0] - c[0] * a[2];
    co[5] = c[0] * a[1] - c[1] * a[0];
    co[6] = a[1] * b[2] - a[2] * b[1];
    co[7] = a[2] * b[0] - a[0] * b[2];
    co[8] = a[0] * b[1] - a[1] * b[0];
    const V4 det = a[0] * co[0] + a[1] * co[1] + a[2] * co[2];
    const M4 bad = active & ~(det > vzero);
    *failed |= bad;
    active &= ~bad;
    const V4 one = {1, 1, 1, 1};
    const V4 inv_det = one / (active ? det : one);
    V4 change = vzero, norm_r = vzero, norm_inv = vzero;
    for (int i = 0; i < 9; ++i) {
      co[i] *= inv_det;
      const V4 diff = r[i] - co[i];
      const V4 abs_diff = diff < vzero ? -diff : diff;
      change = abs_diff > change ? abs_diff : change;
      norm_r += r[i] * r[i];
      norm_inv += co[i] * co[i];
    }
    const V4 far_away = {1e-2, 1e-2, 1e-2, 1e-2};
    const M4 far = change > far_away;
    const V4 half = {0.5, 0.5, 0.5, 0.5};
    V4 half_g = half, half_inv_g = half;
    if (Any(far & active)) {
      V4 g;
      for (int l = 0; l < kLanes; ++l) {
        g[l] = (far[l] && active[l]) ? __builtin_sqrt(__builtin_sqrt(norm_inv[l] / norm_r[l])) : 1.0;
      }
      half_g = half * g;
      half_inv_g = half / g;
    }
    for (int i = 0; i < 9; ++i) {
      const V4 next = half_g * r[i] + half_inv_g * co[i];
      r[i] = active ? next : r[i];
    }
    const V4 converged_below = {1e-6, 1e-6, 1e-6, 1e-6};
    active &= ~(~far & (change < converged_below));
  }
  *failed |= active;  // still moving after 40 iterations
}

int EvaluateFour(const TetBatch& batch, const int* group, int count) {
  int list[kLanes];
  for (int l = 0; l < kLanes; ++l) list[l] = group[l < count ? l : count - 1];
  const V4 lambda = {batch.lambda, batch.lambda, batch.lambda, batch.lambda};
  const V4 mu = {batch.mu, batch.mu, batch.mu, batch.mu};
  const int* n[kLanes];
  const double* rest[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    n[l] = batch.tets + 4 * list[l];
    rest[l] = batch.rest + static_cast<long>(kPackedRest) * list[l];
  }
  V4 ds[9], dm_inv[9], grad[12];
  for (int k = 0; k < 3; ++k) {
    for (int r = 0; r < 3; ++r) {
      V4 d;
      for (int l = 0; l < kLanes; ++l) d[l] = batch.x[3 * n[l][k + 1] + r] - batch.x[3 * n[l][0] + r];
      ds[r + 3 * k] = d;
    }
  }
  for (int k = 0; k < 9; ++k) dm_inv[k] = V4{rest[0][k], rest[1][k], rest[2][k], rest[3][k]};
  for (int k = 0; k < 12; ++k) grad[k] = V4{rest[0][9 + k], rest[1][9 + k], rest[2][9 + k], rest[3][9 + k]};
  const V4 volume = {rest[0][30], rest[1][30], rest[2][30], rest[3][30]};
  V4 f[9], rot[9];
  Mul33(ds, dm_inv, f);
  const V4 det = f[0] * (f[4] * f[8] - f[5] * f[7]) + f[1] * (f[5] * f[6] - f[3] * f[8]) +
                 f[2] * (f[3] * f[7] - f[4] * f[6]);
  const V4 vzero = {0, 0, 0, 0};
  const M4 is_inverted = ~(det > vzero);
  M4 failed = {0, 0, 0, 0};
  if (batch.gram_schmidt) {
    failed = ~failed;
  } else {
    NewtonFour(f, rot, &failed);
  }
  if (Any(failed)) {
    for (int l = 0; l < kLanes; ++l) {
      if (!failed[l]) continue;
      double fl[9], dsl[9], rl[9];
      for (int k = 0; k < 9; ++k) {
        fl[k] = f[k][l];
        dsl[k] = ds[k][l];
      }
      FallbackRotation(batch.gram_schmidt, fl, dsl, rest[l] + 21, rl);
      for (int k = 0; k < 9; ++k) rot[k][l] = rl[k];
    }
  }
  // eps = sym(R^T F) - I, sigma = lambda tr(eps) I + 2 mu eps, P = V R sigma.
  V4 e[9];
  for (int b = 0; b < 3; ++b) {
    for (int a = 0; a < 3; ++a) {
      e[a + 3 * b] = rot[3 * a] * f[3 * b] + rot[3 * a + 1] * f[3 * b + 1] + rot[3 * a + 2] * f[3 * b + 2];
    }
  }
  const V4 three = {3, 3, 3, 3}, two = {2, 2, 2, 2};
  const V4 tr = e[0] + e[4] + e[8] - three;
  V4 sigma[9];
  for (int b = 0; b < 3; ++b) {
    for (int a = 0; a < 3; ++a) sigma[a + 3 * b] = mu * (e[a + 3 * b] + e[b + 3 * a]);
  }
  for (int a = 0; a < 3; ++a) sigma[4 * a] += lambda * tr - two * mu;
  V4 p[9];
  Mul33(rot, sigma, p);
  for (int k = 0; k < 9; ++k) p[k] *= volume;
  // f_a = P b_a, c_a = R b_a.
  V4 fa[12], c[12];
  for (int a = 0; a < 4; ++a) {
    const V4* ba = grad + 3 * a;
    for (int r = 0; r < 3; ++r) {
      fa[r + 3 * a] = p[r] * ba[0] + p[r + 3] * ba[1] + p[r + 6] * ba[2];
      c[r + 3 * a] = rot[r] * ba[0] + rot[r + 3] * ba[1] + rot[r + 6] * ba[2];
    }
  }
  // K_ab = V (lambda c_a c_b^T + mu c_b c_a^T + mu (c_a . c_b) I), a <= b.
  V4 lc[12], mc[12];
  for (int k = 0; k < 12; ++k) {
    lc[k] = volume * lambda * c[k];
    mc[k] = volume * mu * c[k];
  }
  V4 kb[10][9];
  int block = 0;
  for (int a = 0; a < 4; ++a) {
    const V4* lca = lc + 3 * a;
    const V4* mca = mc + 3 * a;
    for (int b = a; b < 4; ++b, ++block) {
      const V4* cb = c + 3 * b;
      const V4 d = mca[0] * cb[0] + mca[1] * cb[1] + mca[2] * cb[2];
      for (int q = 0; q < 3; ++q) {
        for (int r = 0; r < 3; ++r) kb[block][r + 3 * q] = lca[r] * cb[q] + cb[r] * mca[q];
        kb[block][4 * q] += d;
      }
    }
  }
  int inverted = 0;
  for (int l = 0; l < count; ++l) {
    const int t = list[l];
    for (int a = 0; a < 4; ++a) {
      double* out = batch.f_el + 3 * n[l][a];
      for (int r = 0; r < 3; ++r) out[r] += fa[r + 3 * a][l];
    }
    for (int k = 0; k < 9; ++k) batch.rotations[9L * t + k] = rot[k][l];
    batch.inverted[t] = is_inverted[l] != 0;
    inverted += is_inverted[l] != 0;
    const int* slots = batch.slots + 16 * t;
    block = 0;
    for (int a = 0; a < 4; ++a) {
      for (int b = a; b < 4; ++b, ++block) {
        double* kab = batch.k_values + 9L * slots[4 * a + b];
        if (a == b) {
          for (int k = 0; k < 9; ++k) kab[k] += kb[block][k][l];
          continue;
        }
        double* kba = batch.k_values + 9L * slots[4 * b + a];
        for (int q = 0; q < 3; ++q) {
          for (int r = 0; r < 3; ++r) {
            const double v = kb[block][r + 3 * q][l];
            kab[r + 3 * q] += v;
            kba[q + 3 * r] += v;
          }
        }
      }
    }
  }
  return inverted;
}

}  // namespace

bool PolarNewton(const double* f, double* r) { return Newton(f, r); }

int EvaluateTets(const TetBatch& batch) {
  int inverted = 0;
  for (int i = 0; i < batch.count; i += kLanes) {
    inverted += EvaluateFour(batch, batch.list + i, batch.count - i < kLanes ? batch.count - i : kLanes);
  }
  return inverted;
}
