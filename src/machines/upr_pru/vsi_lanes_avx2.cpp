// The 2-UPR-PRU map kernel over 4 gamma columns at once (AVX2 + FMA, structure of arrays: one
// __m256d holds one quantity at 4 poses). Compiled with -mavx2 -mfma (CMakeLists.txt) and called
// only when the CPU has both (vsi_map.cpp); see vsi_lanes.hpp for why nothing here is shared
// with other translation units. The same model as VsiKernel (vsi_kernel.cpp), written out for
// this machine's structure, with LDL^T factorisations instead of Cholesky (no square roots; the
// pivots D_i are the squared Cholesky pivots the singularity test looks at).
// tests/machines/upr_pru/test_vsi_lanes.cpp holds it equal to VsiKernel.
#include "vsi_lanes.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

namespace pkm::machines::upr_pru::lanes {

namespace {

using V = __m256d;

inline V bc(double x) { return _mm256_set1_pd(x); }
inline V add(V a, V b) { return _mm256_add_pd(a, b); }
inline V sub(V a, V b) { return _mm256_sub_pd(a, b); }
inline V mul(V a, V b) { return _mm256_mul_pd(a, b); }
inline V dvd(V a, V b) { return _mm256_div_pd(a, b); }
inline V fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }   // a b + c
inline V fnma(V a, V b, V c) { return _mm256_fnmadd_pd(a, b, c); } // c - a b
inline V gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }  // false for NaN
inline V land(V a, V b) { return _mm256_and_pd(a, b); }
inline V vmax(V a, V b) { return _mm256_max_pd(a, b); }
inline V reverse(V a) { return _mm256_permute4x64_pd(a, 0x1B); }
inline V vsqrt(V a) { return _mm256_sqrt_pd(a); }

// Two blocks of 4 poses evaluated together: independent dependency chains interleaved, so the
// divisions and the serial steps of the factorisations of one hide behind the other's.
struct V2 {
  V a, b;
};
inline V2 add(V2 x, V2 y) { return {add(x.a, y.a), add(x.b, y.b)}; }
inline V2 sub(V2 x, V2 y) { return {sub(x.a, y.a), sub(x.b, y.b)}; }
inline V2 mul(V2 x, V2 y) { return {mul(x.a, y.a), mul(x.b, y.b)}; }
inline V2 dvd(V2 x, V2 y) { return {dvd(x.a, y.a), dvd(x.b, y.b)}; }
inline V2 fma(V2 x, V2 y, V2 z) { return {fma(x.a, y.a, z.a), fma(x.b, y.b, z.b)}; }
inline V2 fnma(V2 x, V2 y, V2 z) { return {fnma(x.a, y.a, z.a), fnma(x.b, y.b, z.b)}; }
inline V2 gt(V2 x, V2 y) { return {gt(x.a, y.a), gt(x.b, y.b)}; }
inline V2 land(V2 x, V2 y) { return {land(x.a, y.a), land(x.b, y.b)}; }
inline V2 vmax(V2 x, V2 y) { return {vmax(x.a, y.a), vmax(x.b, y.b)}; }
inline V2 vsqrt(V2 x) { return {vsqrt(x.a), vsqrt(x.b)}; }
// and three
struct V3 {
  V a, b, c;
};
inline V3 add(V3 x, V3 y) { return {add(x.a, y.a), add(x.b, y.b), add(x.c, y.c)}; }
inline V3 sub(V3 x, V3 y) { return {sub(x.a, y.a), sub(x.b, y.b), sub(x.c, y.c)}; }
inline V3 mul(V3 x, V3 y) { return {mul(x.a, y.a), mul(x.b, y.b), mul(x.c, y.c)}; }
inline V3 dvd(V3 x, V3 y) { return {dvd(x.a, y.a), dvd(x.b, y.b), dvd(x.c, y.c)}; }
inline V3 fma(V3 x, V3 y, V3 z) { return {fma(x.a, y.a, z.a), fma(x.b, y.b, z.b), fma(x.c, y.c, z.c)}; }
inline V3 fnma(V3 x, V3 y, V3 z) { return {fnma(x.a, y.a, z.a), fnma(x.b, y.b, z.b), fnma(x.c, y.c, z.c)}; }
inline V3 gt(V3 x, V3 y) { return {gt(x.a, y.a), gt(x.b, y.b), gt(x.c, y.c)}; }
inline V3 land(V3 x, V3 y) { return {land(x.a, y.a), land(x.b, y.b), land(x.c, y.c)}; }
inline V3 vmax(V3 x, V3 y) { return {vmax(x.a, y.a), vmax(x.b, y.b), vmax(x.c, y.c)}; }

template <class T>
T splat(double x);
template <>
inline V splat<V>(double x) {
  return _mm256_set1_pd(x);
}
template <>
inline V2 splat<V2>(double x) {
  const V v = _mm256_set1_pd(x);
  return {v, v};
}
template <>
inline V3 splat<V3>(double x) {
  const V v = _mm256_set1_pd(x);
  return {v, v, v};
}
template <class T>
inline T all_true() {
  return gt(splat<T>(1.0), splat<T>(0.0));  // all bits set
}

/// Index of (i, j), i >= j, in a 6 x 6 lower triangle stored column by column.
constexpr int tri(int i, int j) { return 6 * j - j * (j - 1) / 2 + (i - j); }

// A UPR limb's wrenches have no moment about y (its base point B and the couple axis lie in
// y = 0 or on the y axis: B x e and n have y = 0 exactly), so its K_O has zeros in row and
// column 4: 15 entries, the pairs of the components below.
constexpr int kComp[5] = {0, 1, 2, 3, 5};
constexpr int kPairs = 15;
struct Pair {
  int a, b, t;  // components a >= b, their tri() index
};
constexpr Pair pair_at(int p) {
  int n = 0;
  for (int b = 0; b < 5; ++b)
    for (int a = b; a < 5; ++a)
      if (n++ == p) return {a, b, tri(kComp[a], kComp[b])};
  return {0, 0, 0};
}
// entry (i, j) of the mirror image through y = 0 is s_i s_j times the original, s = (1,-1,1,-1,1,-1)
constexpr double kSign5[5] = {1, -1, 1, -1, -1};
constexpr int limb_pair(int t) {  // the pair of tri() index t, -1 if none
  for (int p = 0; p < kPairs; ++p)
    if (pair_at(p).t == t) return p;
  return -1;
}
constexpr double kHalfPi = 0.5 * 3.14159265358979323846;

struct LanePair {
  V j, m;  // an entry at columns j0 .. j0 + 3 and at their mirror columns nc - 1 - j
};

/// K_O contribution of UPR limb `s` (+1: limb 1, base point (0, l2, 0); -1: limb 2 at (0, -l2, 0))
/// at 4 values of gamma given by cos, sin. K: the 15 entries (pair_at order). Returns the mask
/// of lanes whose limb compliance is positive definite (VsiKernel::add_upr_limb_lower).
template <class T>
inline T upr_limb(const Params& p, const Row& r, T cg, T sg, double s, T K[kPairs]) {
  const double sl1 = s * p.l1, By = s * p.l2;
  // A = o + s l1 v, v = (sb sg, cg, cb sg); d = A - B
  const T dx = fma(splat<T>(sl1 * r.sb), sg, splat<T>(r.ox));
  const T dy = fma(splat<T>(sl1), cg, splat<T>(-By));
  const T dz = fma(splat<T>(sl1 * r.cb), sg, splat<T>(r.oz));
  const T q = vsqrt(fma(dx, dx, fma(dy, dy, mul(dz, dz))));
  const T iq = dvd(splat<T>(1.0), q);
  const T ex = mul(dx, iq), ey = mul(dy, iq), ez = mul(dz, iq);
  // local frame [a, u, e], a = u x e (u = (ux, 0, uz))
  const T ux = splat<T>(r.ux), uz = splat<T>(r.uz);
  const T ax = mul(splat<T>(-r.uz), ey), ay = fnma(ux, ez, mul(uz, ex)), az = mul(ux, ey);
  const T unx = splat<T>(r.unx), unz = splat<T>(r.unz), nnx = splat<T>(r.nnx), nnz = splat<T>(r.nnz);
  // the three wrenches in local axes: forces f0 = F^T e (actuation), f1 = F^T un (constraint
  // force); moment m2 = F^T n (constraint couple). Their moments about B (f0, f1) vanish.
  const T f0x = fma(ax, ex, fma(ay, ey, mul(az, ez))), f0y = fma(ux, ex, mul(uz, ez)),
          f0z = fma(ex, ex, fma(ey, ey, mul(ez, ez)));
  const T f1x = fma(ax, unx, mul(az, unz)), f1y = splat<T>(r.ux * r.unx + r.uz * r.unz), f1z = fma(ex, unx, mul(ez, unz));
  const T m2x = fma(ax, nnx, mul(az, nnz)), m2y = splat<T>(r.ux * r.nnx + r.uz * r.nnz), m2z = fma(ex, nnx, mul(ez, nnz));
  // cantilever compliance of the rod of length q (beam::cantilever_compliance)
  const T q2 = mul(q, q), L3 = mul(mul(q2, q), splat<T>(1.0 / 3.0)), L2 = mul(q2, splat<T>(0.5));
  const T g0 = fma(q, splat<T>(p.H[0]), mul(L3, splat<T>(p.H[4]))), g1 = fma(q, splat<T>(p.H[1]), mul(L3, splat<T>(p.H[3]))),
          g2 = mul(q, splat<T>(p.H[2])), g3 = mul(q, splat<T>(p.H[3])), g4 = mul(q, splat<T>(p.H[4])), g5 = mul(q, splat<T>(p.H[5]));
  const T c13 = mul(L2, splat<T>(p.H[3])), c04 = mul(L2, splat<T>(-p.H[4]));
  // limb compliance C = Wl^T G Wl (3 x 3, symmetric)
  const T C00 = fma(g0, mul(f0x, f0x), fma(g1, mul(f0y, f0y), mul(g2, mul(f0z, f0z))));
  const T C10 = fma(g0, mul(f1x, f0x), fma(g1, mul(f1y, f0y), mul(g2, mul(f1z, f0z))));
  const T C11 = fma(g0, mul(f1x, f1x), fma(g1, mul(f1y, f1y), mul(g2, mul(f1z, f1z))));
  const T C20 = fma(c13, mul(f0y, m2x), mul(c04, mul(f0x, m2y)));
  const T C21 = fma(c13, mul(f1y, m2x), mul(c04, mul(f1x, m2y)));
  const T C22 = fma(g3, mul(m2x, m2x), fma(g4, mul(m2y, m2y), mul(g5, mul(m2z, m2z))));
  // C = L D L^T
  const T D0 = C00, iD0 = dvd(splat<T>(1.0), D0);
  const T L10 = mul(C10, iD0), L20 = mul(C20, iD0);
  const T D1 = fnma(L10, C10, C11), iD1 = dvd(splat<T>(1.0), D1);
  const T U21 = fnma(L20, C10, C21);
  const T L21 = mul(U21, iD1);
  const T D2 = fnma(L21, U21, fnma(L20, C20, C22)), iD2 = dvd(splat<T>(1.0), D2);
  const T zero = splat<T>(0.0);
  const T ok = land(gt(D0, zero), land(gt(D1, zero), gt(D2, zero)));
  // J C^-1 J^T = sum_k Y_k Y_k^T / D_k with the rows Y = L^-1 J^T; J's columns about O
  // (components 0, 1, 2, 3, 5): w0 = [e; B x e], w1 = [un; B x un], w2 = [0; n], B = (0, By, 0)
  const T by = splat<T>(By);
  const T w0[5] = {ex, ey, ez, mul(by, ez), mul(splat<T>(-By), ex)};
  const T w1[5] = {unx, zero, unz, splat<T>(By * r.unz), splat<T>(-By * r.unx)};
  const T w2[5] = {zero, zero, zero, nnx, nnz};
  T Y1[5], Y2[5], Z0[5], Z1[5], Z2[5];
#pragma GCC unroll 5
  for (int c = 0; c < 5; ++c) {
    Y1[c] = fnma(L10, w0[c], w1[c]);
    Y2[c] = fnma(L21, Y1[c], fnma(L20, w0[c], w2[c]));
    Z0[c] = mul(w0[c], iD0);
    Z1[c] = mul(Y1[c], iD1);
    Z2[c] = mul(Y2[c], iD2);
  }
#pragma GCC unroll 15
  for (int k = 0; k < kPairs; ++k) {
    const Pair pr = pair_at(k);
    K[k] = fma(Z0[pr.a], w0[pr.b], fma(Z1[pr.a], Y1[pr.b], mul(Z2[pr.a], Y2[pr.b])));
  }
  return ok;
}

/// kappa = 1 / (W_O^T K^-1 W_O) at 4 poses from the lower triangle A of K_O (21 entries, tri()
/// order) by L D L^T, with the singularity test of stiffness::vsi_from_lower (every pivot
/// positive and above singular_tolerance times the largest diagonal entry of its 3 x 3 block).
/// Returns the mask of the lanes that pass.
template <class T>
inline T pose_vsi(const Row& r, const T A[21], T& kappa) {
  constexpr double tol = 1e-12;  // stiffness::singular_tolerance (asserted in vsi_map.cpp)
  T L[6][6], U[6][6], iD[6];
  const T zero = splat<T>(0.0);
  T ok = all_true<T>();
  const T scale_t = mul(splat<T>(tol), vmax(A[tri(0, 0)], vmax(A[tri(1, 1)], A[tri(2, 2)])));
  const T scale_r = mul(splat<T>(tol), vmax(A[tri(3, 3)], vmax(A[tri(4, 4)], A[tri(5, 5)])));
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
    T d = A[tri(j, j)];
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) d = fnma(L[j][k], U[j][k], d);
    iD[j] = dvd(splat<T>(1.0), d);
    ok = land(ok, land(gt(d, zero), gt(d, j < 3 ? scale_t : scale_r)));
#pragma GCC unroll 6
    for (int i = j + 1; i < 6; ++i) {
      T t = A[tri(i, j)];
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) t = fnma(L[i][k], U[j][k], t);
      U[i][j] = t;  // L_ij D_j
      L[i][j] = mul(t, iD[j]);
    }
  }
  T y[6];
  T sum = zero;
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
    T t = splat<T>(r.W_O[i]);
#pragma GCC unroll 6
    for (int k = 0; k < i; ++k) t = fnma(L[i][k], y[k], t);
    y[i] = t;
    sum = fma(mul(t, t), iD[i], sum);
  }
  kappa = dvd(splat<T>(1.0), sum);
  return ok;
}

/// Both UPR limbs at 4 (or 8) gamma columns and the pose's kappa (grids not symmetric about 0).
template <class T>
inline T direct_poses(const Params& p, const Row& r, T cg, T sg, T& kappa) {
  T K0[kPairs], K1[kPairs], A[21];
  const T ok0 = upr_limb(p, r, cg, sg, 1.0, K0);
  const T ok1 = upr_limb(p, r, cg, sg, -1.0, K1);
#pragma GCC unroll 21
  for (int t = 0; t < 21; ++t) {
    const int k = limb_pair(t);
    A[t] = k < 0 ? splat<T>(r.K_pru[t]) : add(add(splat<T>(r.K_pru[t]), K0[k]), K1[k]);
  }
  return land(land(ok0, ok1), pose_vsi(r, A, kappa));
}

inline void store_lanes(const V kappa, V ok, PoseStatus fail, std::size_t n, double* value, PoseStatus* status) {
  const V v = _mm256_blendv_pd(bc(__builtin_nan("")), kappa, ok);
  const int bits = _mm256_movemask_pd(ok);
  if (n == 4) {
    _mm256_storeu_pd(value, v);
  } else {
    alignas(32) double tmp[4];
    _mm256_store_pd(tmp, v);
    for (std::size_t l = 0; l < n; ++l) value[l] = tmp[l];
  }
  for (std::size_t l = 0; l < n; ++l) status[l] = (bits >> l) & 1 ? PoseStatus::ok : fail;
}

// Loads x[j0 .. j0 + 3], the indices clamped to n - 1 (the last block of a row).
inline V load_clamped(const double* x, std::size_t j0, std::size_t n) {
  if (j0 + 4 <= n) return _mm256_loadu_pd(x + j0);
  auto at = [&](std::size_t l) { return x[j0 + l < n ? j0 + l : n - 1]; };
  return _mm256_setr_pd(at(0), at(1), at(2), at(3));
}

}  // namespace

bool avx2_compiled() { return true; }

// long-function: the AVX2 map kernel of one row: the lane blocks (8, then 4 columns), the mirrored
// and direct passes share the per-row constants and the stored limb-1 arrays; split, the hot loop
// would pass them through calls (tests/machines/upr_pru/test_vsi_lanes.cpp holds it equal to the
// scalar kernel).
void vsi_row_avx2(const Params& p, const Row& r, const double* gamma, const double* cg, const double* sg,
                  std::size_t nc, bool mirrored, double* scratch, double* value, PoseStatus* status) {
  V A[21];
  V kappa;
  if (!mirrored) {
    const V half_pi = bc(kHalfPi);
    const V abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    // stores 4 poses; unreachable lanes (|gamma| >= 90 deg, whose limbs VsiKernel does not
    // evaluate) take precedence over singular ones
    auto store = [&](V kap, V ok, std::size_t j, std::size_t n) {
      const V reach = _mm256_cmp_pd(_mm256_and_pd(load_clamped(gamma, j, nc), abs_mask), half_pi, _CMP_LT_OQ);
      store_lanes(kap, land(ok, reach), PoseStatus::singular, n, value + j, status + j);
      const int unreach = ~_mm256_movemask_pd(reach);
      for (std::size_t l = 0; l < n; ++l)
        if ((unreach >> l) & 1) status[j + l] = PoseStatus::unreachable;
    };
    std::size_t j0 = 0;
    for (; j0 + 8 <= nc; j0 += 8) {
      V2 kap;
      const V2 ok = direct_poses(p, r, V2{_mm256_loadu_pd(cg + j0), _mm256_loadu_pd(cg + j0 + 4)},
                                 V2{_mm256_loadu_pd(sg + j0), _mm256_loadu_pd(sg + j0 + 4)}, kap);
      store(kap.a, ok.a, j0, 4);
      store(kap.b, ok.b, j0 + 4, 4);
    }
    for (; j0 < nc; j0 += 4) {
      const V ok = direct_poses(p, r, load_clamped(cg, j0, nc), load_clamped(sg, j0, nc), kappa);
      store(kappa, ok, j0, nc - j0 < 4 ? nc - j0 : 4);
    }
    return;
  }
  // limb 1 at every column, stored as 16 arrays (15 entries and the mask) of `stride` doubles
  const std::size_t stride = (nc + 3) & ~std::size_t(3);
  std::size_t j0 = 0;
  for (; j0 + 8 <= nc; j0 += 8) {  // 8 columns at a time, then blocks of 4 (the last one clamped)
    V2 K[kPairs];
    const V2 ok = upr_limb(p, r, V2{_mm256_loadu_pd(cg + j0), _mm256_loadu_pd(cg + j0 + 4)},
                           V2{_mm256_loadu_pd(sg + j0), _mm256_loadu_pd(sg + j0 + 4)}, 1.0, K);
#pragma GCC unroll 15
    for (int k = 0; k < kPairs; ++k) {
      _mm256_storeu_pd(scratch + k * stride + j0, K[k].a);
      _mm256_storeu_pd(scratch + k * stride + j0 + 4, K[k].b);
    }
    _mm256_storeu_pd(scratch + kPairs * stride + j0, ok.a);
    _mm256_storeu_pd(scratch + kPairs * stride + j0 + 4, ok.b);
  }
  for (; j0 < nc; j0 += 4) {
    V K[kPairs];
    const V ok = upr_limb(p, r, load_clamped(cg, j0, nc), load_clamped(sg, j0, nc), 1.0, K);
#pragma GCC unroll 15
    for (int k = 0; k < kPairs; ++k) _mm256_storeu_pd(scratch + k * stride + j0, K[k]);
    _mm256_storeu_pd(scratch + kPairs * stride + j0, ok);
  }
  // pose j: K_pru + limb 1 at j + limb 1 at nc - 1 - j mirrored
  for (j0 = 0; j0 + 12 <= nc; j0 += 12) {
    V3 A3[21], kappa3;
#pragma GCC unroll 21
    for (int t = 0; t < 21; ++t) {
      const int k = limb_pair(t);
      if (k < 0) {
        A3[t] = splat<V3>(r.K_pru[t]);
        continue;
      }
      const double* x = scratch + k * stride;
      const V3 kj{_mm256_loadu_pd(x + j0), _mm256_loadu_pd(x + j0 + 4), _mm256_loadu_pd(x + j0 + 8)};
      const V3 km{reverse(_mm256_loadu_pd(x + (nc - 4 - j0))), reverse(_mm256_loadu_pd(x + (nc - 8 - j0))),
                  reverse(_mm256_loadu_pd(x + (nc - 12 - j0)))};
      const Pair pr = pair_at(k);
      const V3 s = add(splat<V3>(r.K_pru[t]), kj);
      A3[t] = kSign5[pr.a] * kSign5[pr.b] > 0 ? add(s, km) : sub(s, km);
    }
    const double* x = scratch + kPairs * stride;
    const V3 okj{_mm256_loadu_pd(x + j0), _mm256_loadu_pd(x + j0 + 4), _mm256_loadu_pd(x + j0 + 8)};
    const V3 okm{reverse(_mm256_loadu_pd(x + (nc - 4 - j0))), reverse(_mm256_loadu_pd(x + (nc - 8 - j0))),
                 reverse(_mm256_loadu_pd(x + (nc - 12 - j0)))};
    const V3 ok = land(land(okj, okm), pose_vsi(r, A3, kappa3));
    store_lanes(kappa3.a, ok.a, PoseStatus::singular, 4, value + j0, status + j0);
    store_lanes(kappa3.b, ok.b, PoseStatus::singular, 4, value + j0 + 4, status + j0 + 4);
    store_lanes(kappa3.c, ok.c, PoseStatus::singular, 4, value + j0 + 8, status + j0 + 8);
  }
  for (; j0 + 8 <= nc; j0 += 8) {
    V2 A2[21], kappa2;
#pragma GCC unroll 21
    for (int t = 0; t < 21; ++t) {
      const int k = limb_pair(t);
      if (k < 0) {
        A2[t] = splat<V2>(r.K_pru[t]);
        continue;
      }
      const double* x = scratch + k * stride;
      const V2 kj{_mm256_loadu_pd(x + j0), _mm256_loadu_pd(x + j0 + 4)};
      const V2 km{reverse(_mm256_loadu_pd(x + (nc - 4 - j0))), reverse(_mm256_loadu_pd(x + (nc - 8 - j0)))};
      const Pair pr = pair_at(k);
      const V2 s = add(splat<V2>(r.K_pru[t]), kj);
      A2[t] = kSign5[pr.a] * kSign5[pr.b] > 0 ? add(s, km) : sub(s, km);
    }
    const double* x = scratch + kPairs * stride;
    const V2 okj{_mm256_loadu_pd(x + j0), _mm256_loadu_pd(x + j0 + 4)};
    const V2 okm{reverse(_mm256_loadu_pd(x + (nc - 4 - j0))), reverse(_mm256_loadu_pd(x + (nc - 8 - j0)))};
    const V2 ok = land(land(okj, okm), pose_vsi(r, A2, kappa2));
    store_lanes(kappa2.a, ok.a, PoseStatus::singular, 4, value + j0, status + j0);
    store_lanes(kappa2.b, ok.b, PoseStatus::singular, 4, value + j0 + 4, status + j0 + 4);
  }
  for (; j0 < nc; j0 += 4) {
    const std::size_t n = nc - j0 < 4 ? nc - j0 : 4;
    auto at = [&](const double* x) {
      if (n == 4) return LanePair{_mm256_loadu_pd(x + j0), reverse(_mm256_loadu_pd(x + (nc - 4 - j0)))};
      double a[4], b[4];
      for (std::size_t l = 0; l < 4; ++l) {
        const std::size_t j = j0 + l < nc ? j0 + l : nc - 1;
        a[l] = x[j];
        b[l] = x[nc - 1 - j];
      }
      return LanePair{_mm256_loadu_pd(a), _mm256_loadu_pd(b)};
    };
#pragma GCC unroll 21
    for (int t = 0; t < 21; ++t) {
      const int k = limb_pair(t);
      if (k < 0) {
        A[t] = bc(r.K_pru[t]);
        continue;
      }
      const LanePair km_ = at(scratch + k * stride);
      const V kj = km_.j, km = km_.m;
      const Pair pr = pair_at(k);
      const V s = add(bc(r.K_pru[t]), kj);
      A[t] = kSign5[pr.a] * kSign5[pr.b] > 0 ? add(s, km) : sub(s, km);
    }
    const LanePair okp = at(scratch + kPairs * stride);
    const V ok = land(land(okp.j, okp.m), pose_vsi(r, A, kappa));
    store_lanes(kappa, ok, PoseStatus::singular, n, value + j0, status + j0);
  }
}

}  // namespace pkm::machines::upr_pru::lanes

#else  // no AVX2 kernel in this build (not x86-64, or a compiler without -mavx2 -mfma)

namespace pkm::machines::upr_pru::lanes {
bool avx2_compiled() { return false; }
void vsi_row_avx2(const Params&, const Row&, const double*, const double*, const double*, std::size_t, bool,
                  double*, double*, PoseStatus*) {}
}  // namespace pkm::machines::upr_pru::lanes

#endif
