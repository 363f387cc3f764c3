// The algorithms of front_kernels.h, included by front_kernels_avx512.cc (built
// with -mavx512f -mavx2 -mfma, FEMSERVO_FRONT_AVX512 and FEMSERVO_FRONT_AVX2: only
// the Schur update UpdateNT has 512-bit tiles), front_kernels_avx2.cc (built
// with -mavx2 -mfma and FEMSERVO_FRONT_AVX2) and front_kernels_generic.cc, each
// inside a namespace of its own. Everything here has internal linkage and uses no
// std templates, so no inline function compiled for AVX2 can be picked by the
// linker for the generic build.
namespace {

// C[0:m, 0:W] -= A[0:m, 0:k] B[0:W, 0:k]^T, or with kAssign C = -A B^T (C
// not read), A(i, p) = a[i + p lda], C(i, q) = c[i + q ldc], and
// B(q, p) = b[q + p ldb] (kRowsB: B's rows are W consecutive entries of each
// column, as in L21 L21^T) or b[p + q ldb].
template <int W, bool kRowsB, bool kAssign>
inline void UpdateNT(int m, int k, const double* a, int lda, const double* b, int ldb, double* c, int ldc) {
  const long step_p = kRowsB ? ldb : 1, step_q = kRowsB ? 1 : ldb;
  int i = 0;
#if defined(FEMSERVO_FRONT_AVX512)
  // Tiles of 16 rows x W columns in zmm registers; the last 1-15 rows masked.
  for (; i < m; i += 16) {
    const int r = m - i < 16 ? m - i : 16;
    const __mmask8 mask0 = static_cast<__mmask8>(r >= 8 ? 0xFFu : (1u << r) - 1u);
    const __mmask8 mask1 = static_cast<__mmask8>(r >= 16 ? 0xFFu : r > 8 ? (1u << (r - 8)) - 1u : 0u);
    __m512d acc0[W], acc1[W];
    for (int q = 0; q < W; ++q) acc0[q] = acc1[q] = _mm512_setzero_pd();
    const double* ap = a + i;
    const double* bp = b;
    for (int p = 0; p < k; ++p, ap += lda, bp += step_p) {
      const __m512d a0 = _mm512_maskz_loadu_pd(mask0, ap), a1 = _mm512_maskz_loadu_pd(mask1, ap + 8);
      for (int q = 0; q < W; ++q) {
        const __m512d bq = _mm512_set1_pd(bp[q * step_q]);
        acc0[q] = _mm512_fmadd_pd(a0, bq, acc0[q]);
        acc1[q] = _mm512_fmadd_pd(a1, bq, acc1[q]);
      }
    }
    for (int q = 0; q < W; ++q) {
      double* cq = c + i + static_cast<long>(q) * ldc;
      const __m512d c0 = kAssign ? _mm512_setzero_pd() : _mm512_maskz_loadu_pd(mask0, cq);
      const __m512d c1 = kAssign ? _mm512_setzero_pd() : _mm512_maskz_loadu_pd(mask1, cq + 8);
      _mm512_mask_storeu_pd(cq, mask0, _mm512_sub_pd(c0, acc0[q]));
      _mm512_mask_storeu_pd(cq + 8, mask1, _mm512_sub_pd(c1, acc1[q]));
    }
  }
#elif defined(FEMSERVO_FRONT_AVX2)
  for (; i + 8 <= m; i += 8) {
    __m256d acc0[W], acc1[W];
    for (int q = 0; q < W; ++q) acc0[q] = acc1[q] = _mm256_setzero_pd();
    const double* ap = a + i;
    const double* bp = b;
    for (int p = 0; p < k; ++p, ap += lda, bp += step_p) {
      const __m256d a0 = _mm256_loadu_pd(ap), a1 = _mm256_loadu_pd(ap + 4);
      for (int q = 0; q < W; ++q) {
        const __m256d bq = _mm256_broadcast_sd(bp + q * step_q);
        acc0[q] = _mm256_fmadd_pd(a0, bq, acc0[q]);
        acc1[q] = _mm256_fmadd_pd(a1, bq, acc1[q]);
      }
    }
    for (int q = 0; q < W; ++q) {
      double* cq = c + i + static_cast<long>(q) * ldc;
      const __m256d c0 = kAssign ? _mm256_setzero_pd() : _mm256_loadu_pd(cq);
      const __m256d c1 = kAssign ? _mm256_setzero_pd() : _mm256_loadu_pd(cq + 4);
      _mm256_storeu_pd(cq, _mm256_sub_pd(c0, acc0[q]));
      _mm256_storeu_pd(cq + 4, _mm256_sub_pd(c1, acc1[q]));
    }
  }
  if (i < m) {
    // The last 1-7 rows, through masked loads and stores.
    const int r0 = m - i < 4 ? m - i : 4, r1 = m - i - r0;
    const __m256i lane = _mm256_set_epi64x(3, 2, 1, 0);
    const __m256i mask0 = _mm256_cmpgt_epi64(_mm256_set1_epi64x(r0), lane);
    const __m256i mask1 = _mm256_cmpgt_epi64(_mm256_set1_epi64x(r1), lane);
    __m256d acc0[W], acc1[W];
    for (int q = 0; q < W; ++q) acc0[q] = acc1[q] = _mm256_setzero_pd();
    const double* ap = a + i;
    const double* bp = b;
    for (int p = 0; p < k; ++p, ap += lda, bp += step_p) {
      const __m256d a0 = _mm256_maskload_pd(ap, mask0), a1 = _mm256_maskload_pd(ap + 4, mask1);
      for (int q = 0; q < W; ++q) {
        const __m256d bq = _mm256_broadcast_sd(bp + q * step_q);
        acc0[q] = _mm256_fmadd_pd(a0, bq, acc0[q]);
        acc1[q] = _mm256_fmadd_pd(a1, bq, acc1[q]);
      }
    }
    for (int q = 0; q < W; ++q) {
      double* cq = c + i + static_cast<long>(q) * ldc;
      const __m256d c0 = kAssign ? _mm256_setzero_pd() : _mm256_maskload_pd(cq, mask0);
      const __m256d c1 = kAssign ? _mm256_setzero_pd() : _mm256_maskload_pd(cq + 4, mask1);
      _mm256_maskstore_pd(cq, mask0, _mm256_sub_pd(c0, acc0[q]));
      _mm256_maskstore_pd(cq + 4, mask1, _mm256_sub_pd(c1, acc1[q]));
    }
  }
#else
  for (; i < m; i += 8) {
    const int r = m - i < 8 ? m - i : 8;
    double acc[W][8] = {};
    const double* ap = a + i;
    const double* bp = b;
    for (int p = 0; p < k; ++p, ap += lda, bp += step_p) {
      for (int q = 0; q < W; ++q) {
        const double bq = bp[q * step_q];
        for (int t = 0; t < r; ++t) acc[q][t] += ap[t] * bq;
      }
    }
    for (int q = 0; q < W; ++q) {
      double* cq = c + i + static_cast<long>(q) * ldc;
      for (int t = 0; t < r; ++t) cq[t] = (kAssign ? 0.0 : cq[t]) - acc[q][t];
    }
  }
#endif
}

template <bool kRowsB, bool kAssign>
inline void UpdateNTCols(int w, int m, int k, const double* a, int lda, const double* b, int ldb, double* c,
                         int ldc) {
  switch (w) {
    case 4: UpdateNT<4, kRowsB, kAssign>(m, k, a, lda, b, ldb, c, ldc); break;
    case 3: UpdateNT<3, kRowsB, kAssign>(m, k, a, lda, b, ldb, c, ldc); break;
    case 2: UpdateNT<2, kRowsB, kAssign>(m, k, a, lda, b, ldb, c, ldc); break;
    default: UpdateNT<1, kRowsB, kAssign>(m, k, a, lda, b, ldb, c, ldc); break;
  }
}

// C[0:P, 0:R] -= A[0:m, 0:P]^T B[0:m, 0:R] (all column-major): P x R dot
// products sharing their loads.
template <int P, int R>
inline void UpdateTN(int m, const double* a, int lda, const double* b, int ldb, double* c, int ldc) {
  int i = 0;
  double sum[P][R];
#ifdef FEMSERVO_FRONT_AVX2
  __m256d acc[P][R];
  for (int p = 0; p < P; ++p) {
    for (int r = 0; r < R; ++r) acc[p][r] = _mm256_setzero_pd();
  }
  for (; i + 4 <= m; i += 4) {
    __m256d av[P];
    for (int p = 0; p < P; ++p) av[p] = _mm256_loadu_pd(a + i + static_cast<long>(p) * lda);
    for (int r = 0; r < R; ++r) {
      const __m256d bv = _mm256_loadu_pd(b + i + static_cast<long>(r) * ldb);
      for (int p = 0; p < P; ++p) acc[p][r] = _mm256_fmadd_pd(av[p], bv, acc[p][r]);
    }
  }
  for (int p = 0; p < P; ++p) {
    for (int r = 0; r < R; ++r) {
      alignas(32) double t[4];
      _mm256_store_pd(t, acc[p][r]);
      sum[p][r] = (t[0] + t[1]) + (t[2] + t[3]);
    }
  }
#else
  for (int p = 0; p < P; ++p) {
    for (int r = 0; r < R; ++r) sum[p][r] = 0.0;
  }
#endif
  for (; i < m; ++i) {
    for (int p = 0; p < P; ++p) {
      for (int r = 0; r < R; ++r) sum[p][r] += a[i + static_cast<long>(p) * lda] * b[i + static_cast<long>(r) * ldb];
    }
  }
  for (int p = 0; p < P; ++p) {
    for (int r = 0; r < R; ++r) c[p + static_cast<long>(r) * ldc] -= sum[p][r];
  }
}

template <int P>
inline void UpdateTNRhs(int r, int m, const double* a, int lda, const double* b, int ldb, double* c, int ldc) {
  switch (r) {
    case 4: UpdateTN<P, 4>(m, a, lda, b, ldb, c, ldc); break;
    case 3: UpdateTN<P, 3>(m, a, lda, b, ldb, c, ldc); break;
    case 2: UpdateTN<P, 2>(m, a, lda, b, ldb, c, ldc); break;
    default: UpdateTN<P, 1>(m, a, lda, b, ldb, c, ldc); break;
  }
}

// C[0:n, 0:k] -= A[0:m, 0:n]^T B[0:m, 0:k] in tiles of 3 x 4.
inline void UpdateTNAll(int n, int k, int m, const double* a, int lda, const double* b, int ldb, double* c,
                        int ldc) {
  for (int r0 = 0; r0 < k; r0 += 4) {
    const int rw = k - r0 < 4 ? k - r0 : 4;
    const double* br = b + static_cast<long>(r0) * ldb;
    double* cr = c + static_cast<long>(r0) * ldc;
    int p0 = 0;
    for (; p0 + 3 <= n; p0 += 3) UpdateTNRhs<3>(rw, m, a + static_cast<long>(p0) * lda, lda, br, ldb, cr + p0, ldc);
    if (n - p0 == 2) UpdateTNRhs<2>(rw, m, a + static_cast<long>(p0) * lda, lda, br, ldb, cr + p0, ldc);
    if (n - p0 == 1) UpdateTNRhs<1>(rw, m, a + static_cast<long>(p0) * lda, lda, br, ldb, cr + p0, ldc);
  }
}

inline double Dot(int n, const double* x, const double* y) {
  int i = 0;
  double s = 0.0;
#ifdef FEMSERVO_FRONT_AVX2
  __m256d s0 = _mm256_setzero_pd(), s1 = _mm256_setzero_pd();
  for (; i + 8 <= n; i += 8) {
    s0 = _mm256_fmadd_pd(_mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i), s0);
    s1 = _mm256_fmadd_pd(_mm256_loadu_pd(x + i + 4), _mm256_loadu_pd(y + i + 4), s1);
  }
  alignas(32) double t[4];
  _mm256_store_pd(t, _mm256_add_pd(s0, s1));
  s = (t[0] + t[1]) + (t[2] + t[3]);
#else
  double t[4] = {0.0, 0.0, 0.0, 0.0};
  for (; i + 4 <= n; i += 4) {
    for (int q = 0; q < 4; ++q) t[q] += x[i + q] * y[i + q];
  }
  s = (t[0] + t[1]) + (t[2] + t[3]);
#endif
  for (; i < n; ++i) s += x[i] * y[i];
  return s;
}

inline void Axpy(int n, double alpha, const double* x, double* y) {
  for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
}

// The triangle L11 of a supernode's multi-RHS solves row by row with the k
// right-hand sides side by side (a row of kRowWidth, the spare ones zero):
// each step of the substitution is one vector operation over all of them,
// where column by column it was k short dot products or axpys (most
// supernodes have 3-30 columns). For fronts up to kMaxRowsTransposed
// columns (a 12 KB stack buffer); larger ones go column by column.
// A row as two GCC vectors of 4 (ymm registers in the AVX2 build, SSE2
// pairs in the generic one). A plain double[8] loop over rows of one array
// was not vectorised (GCC 12 could not tell the rows apart; the 7-RHS solve
// got 1.4x slower), and one vector of 8 was split with its halves
// bounced through the stack (2.3x slower).
constexpr int kRowWidth = 8;
constexpr int kMaxRowsTransposed = 192;
// may_alias: GatherRows and ScatterRows reach the entries through double*.
typedef double Half __attribute__((vector_size(32), may_alias));
struct Row {
  Half lo, hi;
};

inline void GatherRows(int nc, const double* xs, int ldx, int k, Row* t) {
  double* d = &t[0].lo[0];
  for (int j = 0; j < nc; ++j) t[j] = Row{};
  for (int r = 0; r < k; ++r) {
    const double* x = xs + static_cast<long>(r) * ldx;
    for (int j = 0; j < nc; ++j) d[kRowWidth * j + r] = x[j];
  }
}

inline void ScatterRows(int nc, const Row* t, int k, double* xs, int ldx) {
  const double* d = &t[0].lo[0];
  for (int r = 0; r < k; ++r) {
    double* x = xs + static_cast<long>(r) * ldx;
    for (int j = 0; j < nc; ++j) x[j] = d[kRowWidth * j + r];
  }
}

}  // namespace

bool FactorFront(int nr, int nc, double* l, double* f22) {
  // Left-looking over column blocks of 4: update the block by all columns to
  // its left (register tiles), then factor it with the in-block columns.
  for (int j0 = 0; j0 < nc; j0 += 4) {
    const int w = nc - j0 < 4 ? nc - j0 : 4;
    double* blk = l + j0 + static_cast<long>(j0) * nr;
    if (j0 > 0) UpdateNTCols<true, false>(w, nr - j0, j0, l + j0, nr, l + j0, nr, blk, nr);
    for (int q = 0; q < w; ++q) {
      const int j = j0 + q;
      double* cj = l + static_cast<long>(j) * nr;
      for (int p = j0; p < j; ++p) {
        const double* cp = l + static_cast<long>(p) * nr;
        Axpy(nr - j, -cp[j], cp + j, cj + j);
      }
      if (!(cj[j] > 0.0)) return false;
      const double d = __builtin_sqrt(cj[j]);
      cj[j] = d;
      const double inv = 1.0 / d;
      for (int i = j + 1; i < nr; ++i) cj[i] *= inv;
    }
  }
  const int nb = nr - nc;
  const double* l21 = l + nc;
  for (int j0 = 0; j0 < nb; j0 += 4) {
    const int w = nb - j0 < 4 ? nb - j0 : 4;
    UpdateNTCols<true, true>(w, nb - j0, nc, l21 + j0, nr, l21 + j0, nr, f22 + j0 + static_cast<long>(j0) * nb, nb);
  }
  return true;
}

void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g) {
  if (k >= 2 && k <= kRowWidth && nc <= kMaxRowsTransposed) {
    Row t[kMaxRowsTransposed];
    GatherRows(nc, xs, ldx, k, t);
    for (int j = 0; j < nc; ++j) {
      const double* lj = l + static_cast<long>(j) * nr;
      const Half lo = t[j].lo / lj[j], hi = t[j].hi / lj[j];
      t[j].lo = lo;
      t[j].hi = hi;
      for (int i = j + 1; i < nc; ++i) {
        t[i].lo -= lj[i] * lo;
        t[i].hi -= lj[i] * hi;
      }
    }
    ScatterRows(nc, t, k, xs, ldx);
  } else {
    for (int j = 0; j < nc; ++j) {
      const double* lj = l + static_cast<long>(j) * nr;
      for (int r = 0; r < k; ++r) {
        double* x = xs + static_cast<long>(r) * ldx;
        const double v = x[j] / lj[j];
        x[j] = v;
        Axpy(nc - j - 1, -v, lj + j + 1, x + j + 1);
      }
    }
  }
  const int nb = nr - nc;
  if (nb == 0) return;
  for (int r0 = 0; r0 < k; r0 += 4) {
    const int w = k - r0 < 4 ? k - r0 : 4;
    UpdateNTCols<false, true>(w, nb, nc, l + nc, nr, xs + static_cast<long>(r0) * ldx, ldx,
                              g + static_cast<long>(r0) * nb, nb);
  }
}

void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g) {
  const int nb = nr - nc;
  if (nb > 0) UpdateTNAll(nc, k, nb, l + nc, nr, g, nb, xs, ldx);
  if (k >= 2 && k <= kRowWidth && nc <= kMaxRowsTransposed) {
    Row t[kMaxRowsTransposed];
    GatherRows(nc, xs, ldx, k, t);
    for (int j = nc - 1; j >= 0; --j) {
      const double* lj = l + static_cast<long>(j) * nr;
      // Two chains of sums each (even and odd i): one chain waited on the
      // latency of each FMA (measured: 38 % of the function's time there).
      Half lo = t[j].lo, hi = t[j].hi, lo1 = {}, hi1 = {};
      int i = j + 1;
      for (; i + 1 < nc; i += 2) {
        lo -= lj[i] * t[i].lo;
        hi -= lj[i] * t[i].hi;
        lo1 -= lj[i + 1] * t[i + 1].lo;
        hi1 -= lj[i + 1] * t[i + 1].hi;
      }
      if (i < nc) {
        lo -= lj[i] * t[i].lo;
        hi -= lj[i] * t[i].hi;
      }
      t[j].lo = (lo + lo1) / lj[j];
      t[j].hi = (hi + hi1) / lj[j];
    }
    ScatterRows(nc, t, k, xs, ldx);
    return;
  }
  for (int j = nc - 1; j >= 0; --j) {
    const double* lj = l + static_cast<long>(j) * nr;
    for (int r = 0; r < k; ++r) {
      double* x = xs + static_cast<long>(r) * ldx;
      x[j] = (x[j] - Dot(nc - j - 1, lj + j + 1, x + j + 1)) / lj[j];
    }
  }
}
