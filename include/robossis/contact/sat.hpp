/// @file
/// Box-box contact by the separating-axis theorem (paper section V.B, eq. 3-5 and Algorithm 2).
///
/// The 15 candidate axes are numbered as in FCL's boxBox2, so results can be compared axis by axis:
///   0-2  face normals of a (a's local x, y, z)
///   3-5  face normals of b
///   6-14 edge axes a_i x b_j, index 6 + 3 i + j
/// On every axis the overlap of the two projected intervals is eq. 5 with the extents of eq. 3-4:
///   overlap = E_a + E_b - |L . (c_b - c_a)|,   E = sum_k w_k |L . A_k|.
/// The boxes are separated iff some axis has overlap < 0; touching (overlap 0) counts as colliding, as
/// in FCL. When colliding, depth = the minimum overlap and normal = its axis oriented from a's centre
/// toward b's centre, so the force on b is +k * depth * normal (eq. 6).
///
/// Departures from the paper's Algorithm 2, on purpose:
/// - Edge axes are normalised. The paper uses the raw cross products, whose overlaps are then scaled by
///   |a_i x b_j| and are not lengths; its "smallest overlap" compares incomparable numbers.
/// - Near-parallel edge pairs, |a_i x b_j| < kParallelEdgeEpsilon (the sine of the angle between the
///   edges), are skipped: their axis is undefined at zero, and for exactly parallel edges the other axes
///   decide (across the edges the problem is two-dimensional, where face normals suffice). Turning b by
///   the angle theta < asin(epsilon) that makes the edges parallel moves every overlap by at most theta
///   times (sum of half extents + centre distance), so a skipped axis can make the depth too large, or
///   let a pair that it alone separates count as colliding with a gap, by at most 3 * epsilon * L, where
///   L is the sum of the six half extents: 0.7 um for the default femur's largest pair (L = 0.23 m). The FCL
///   cross-check (tests/contact/test_fcl_crosscheck.cpp) asserts this bound and measures about
///   0.1 * epsilon * L at most, on corner-against-corner pairs built so that the skipped axis matters.
/// - The paper's `return` at the first separating axis leaves the whole double loop over box pairs, so
///   later pairs are never tested; here each call tests one pair and early exits only for that pair.
/// - The overlaps of edge axes are computed from the actual cross product (not from cofactors of the
///   relative rotation), so they stay accurate when |a_i x b_j| is small and when the rotations are only
///   orthonormal to the 1e-9 validation tolerance.
///
/// Four implementations of the same arithmetic: portable C++ (the reference), SSE2 (x86-64 baseline) and
/// one SIMD core (detail/sat_core_avx2.hpp) built twice, for AVX2 and (GCC) for AVX-512 F/VL/DQ, with
/// function-level target attributes; the widest one the CPU has is chosen once at run time, so no -m flags
/// are needed and FCL-facing code keeps the default flags. They
/// perform the same IEEE operations in the same order, without fused multiply-add, and give the same bits
/// (tests/contact/test_sat_paths.cpp), so a result does not depend on the machine. That holds at the
/// default floating-point flags: -ffast-math, or -mfma with contraction of the portable code, can change
/// the last bits of the portable path. sat_simd_path() names the path in use.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "robossis/contact/obb.hpp"
#include "robossis/core/types.hpp"

// Forces inlining of the small SAT helpers, so their arrays become registers (GCC's heuristics otherwise
// keep the edge block out of line and in memory).
#if defined(__GNUC__) || defined(__clang__)
#define ROBOSSIS_SAT_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define ROBOSSIS_SAT_INLINE __forceinline
#else
#define ROBOSSIS_SAT_INLINE inline
#endif
// SSE2 (baseline on x86-64, no -m flags needed) for the pair computations; portable scalar code otherwise
// (define ROBOSSIS_SAT_SSE2 to 0 to force it). Both give the same bits: same operations, same order.
#ifndef ROBOSSIS_SAT_SSE2
#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define ROBOSSIS_SAT_SSE2 1
#else
#define ROBOSSIS_SAT_SSE2 0
#endif
#endif
#if ROBOSSIS_SAT_SSE2
#include <emmintrin.h>
#endif
// AVX2 core, chosen at run time (GCC/Clang on x86; define ROBOSSIS_SAT_AVX2 to 0 to leave it out).
#ifndef ROBOSSIS_SAT_AVX2
#if ROBOSSIS_SAT_SSE2 && (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define ROBOSSIS_SAT_AVX2 1
#else
#define ROBOSSIS_SAT_AVX2 0
#endif
#endif

namespace robossis {

/// Edge pairs whose |a_i x b_j| (sine of the angle between the edges) is below this are not tested; the
/// error that can cause is at most 3 * kParallelEdgeEpsilon * (sum of the six half extents), see @file.
inline constexpr double kParallelEdgeEpsilon = 1e-6;

/// Relative margin by which an edge axis's overlap must undercut every face overlap before sat_contact's
/// contact point is the edges' crossing alone; closer to the best face it blends toward that face's point
/// (see sat_contact_from_core). The same 5 % as the handicap FCL's boxBox2 gives edge axes.
inline constexpr double kEdgePointBlend = 0.05;

/// The documented input range of the SAT solver [m]: every face-axis overlap and every component of the
/// centre difference in a's axes, t = R_a^T (c_b - c_a), within +-kSatMaxMagnitude. Boxes with half extents
/// up to kSatMaxMagnitude / 4 and centres up to kSatMaxMagnitude / 4 apart are always inside. Inside it
/// nothing in the contact computation (squared overlaps, the contact point) can overflow for rotation
/// matrices, so every entry point (sat_contact with either output, sat_overlap, the batch functions, every
/// path) gives the same answer; a finite pair outside it is refused by all of them alike: not colliding,
/// kDegenerateInput, sat_overlap false. The cores test it together with NaN / Inf, on values they compute
/// anyway (a few instructions). 1e100 m is far beyond any scene.
inline constexpr double kSatMaxMagnitude = 1e100;

/// Which kind of feature the winning (or separating) axis belongs to.
enum class SatAxisKind : std::uint8_t {
  kNone,   ///< no axis (non-finite input)
  kFaceA,  ///< face normal of box a (axis 0-2)
  kFaceB,  ///< face normal of box b (axis 3-5)
  kEdge,   ///< edge-edge cross product a_i x b_j (axis 6-14)
};

[[nodiscard]] constexpr SatAxisKind sat_axis_kind(int axis) noexcept {
  return axis < 0 ? SatAxisKind::kNone
                  : axis < 3 ? SatAxisKind::kFaceA : axis < 6 ? SatAxisKind::kFaceB : SatAxisKind::kEdge;
}

enum class ContactStatus : std::uint8_t {
  kOk,               ///< result valid
  kNonFiniteInput,   ///< a centre, rotation or extent was NaN/Inf: not colliding, zero normal
  kDegenerateInput,  ///< finite input outside the documented range (kSatMaxMagnitude), or whose result
                     ///< overflowed (a matrix that is not a rotation): not colliding, zero outputs. Never a NaN.
};

/// Result of sat_contact. All vectors are in the frame the two boxes are expressed in.
template <class S>
struct ContactT {
  bool colliding = false;
  S depth = S(0);                            ///< [m] minimum overlap over the unit axes; 0 when not colliding
  Vector3<S> normal = Vector3<S>::Zero();    ///< unit, from a's centre toward b's; zero when not colliding
  Vector3<S> point = Vector3<S>::Zero();     ///< contact point estimate (for torques); zero when not colliding
  S separation = S(0);                       ///< [m] when not colliding: the gap along the separating axis
                                             ///< found (a lower bound on the distance); 0 otherwise
  int axis = -1;                             ///< winning axis (colliding) or separating axis (not), see @file
  ContactStatus status = ContactStatus::kOk;

  [[nodiscard]] SatAxisKind axis_kind() const noexcept { return sat_axis_kind(axis); }
};

using Contact = ContactT<double>;

namespace detail {

inline constexpr double kParallelEdgeEpsilon2 = kParallelEdgeEpsilon * kParallelEdgeEpsilon;

/// Edge k = 3 i + j (axis 6 + k) is stored at slot kEdgeSlot[k]; slot order (0, 3, 1, 4, 2, 5, 6, 7, 8)
/// is the order in which the SSE2 code produces the edges (pairs (i = 0, 1) per column j, then i = 2).
inline constexpr signed char kEdgeSlot[9] = {0, 2, 4, 1, 3, 5, 6, 7, 8};

/// +1 for x >= 0 (a zero projection orients the axis as +L, as FCL does), -1 for x < 0; branch-free
/// (x + 0 turns -0 into +0). Finite x only.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sign_of(S x) noexcept {
  return std::copysign(S(1), x + S(0));
}

/// std::sqrt without the errno branch for negative input (callers pass x >= 0).
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_sqrt(S x) noexcept {
  return std::sqrt(x);
}
#if ROBOSSIS_SAT_SSE2
[[nodiscard]] ROBOSSIS_SAT_INLINE double sat_sqrt(double x) noexcept {
  const __m128d v = _mm_set_sd(x);
  return _mm_cvtsd_f64(_mm_sqrt_sd(v, v));
}
#endif

/// Component tables of the (unnormalised) axes in a's axes: component c of axis k is
/// kAxisSign[k][c] * R[kAxisIndex[k][c]] with R column-major (0-8), 0 (index 9), 1 (index 10). Faces of a:
/// unit vectors; faces of b: columns of R; edge a_i x b_j: L_i = 0, L_i1 = -R(i2, j), L_i2 = R(i1, j).
inline constexpr signed char kAxisIndex[15][3] = {
    {10, 9, 9}, {9, 10, 9}, {9, 9, 10},  // a_0, a_1, a_2
    {0, 1, 2},  {3, 4, 5},  {6, 7, 8},   // b_0, b_1, b_2
    {9, 2, 1},  {9, 5, 4},  {9, 8, 7},   // a_0 x b_j: (0, -R(2, j), R(1, j))
    {2, 9, 0},  {5, 9, 3},  {8, 9, 6},   // a_1 x b_j: (R(2, j), 0, -R(0, j))
    {1, 0, 9},  {4, 3, 9},  {7, 6, 9},   // a_2 x b_j: (-R(1, j), R(0, j), 0)
};
inline constexpr double kAxisSign[15][3] = {
    {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, 1, 1},  {1, -1, 1}, {1, -1, 1},
    {1, -1, 1}, {1, 1, -1}, {1, 1, -1}, {1, 1, -1}, {-1, 1, 1}, {-1, 1, 1}, {-1, 1, 1},
};

/// Everything the SAT needs about a pair, computed by sat_core:
///   R = R_a^T R_b (R(i, j) = a_i . b_j), t = R_a^T (c_b - c_a), tb = R_b^T (c_b - c_a)
///   face a_i: overlap = ea_i + sum_j |R(i, j)| eb_j - |t_i|
///   face b_j: overlap = eb_j + sum_i ea_i |R(i, j)| - |tb_j|
///   edge L_ij = a_i x b_j, with (i, i1, i2) and (j, j1, j2) cyclic:
///     |L_ij|^2 = R(i1, j)^2 + R(i2, j)^2,   L_ij . (c_b - c_a) = t_i2 R(i1, j) - t_i1 R(i2, j)
///     E_a = ea_i1 |R(i2, j)| + ea_i2 |R(i1, j)|,   E_b = eb_j1 |R(i, j2)| + eb_j2 |R(i, j1)|
///   (E_b uses the cofactor identity of a rotation, so the inputs must be rotations; see kRotationTolerance.)
///   Edge overlaps and projections are scaled by |L_ij|; divide by sqrt(len2) for lengths.
/// Every quantity is evaluated in the same order by the generic, SSE2 and SIMD cores (SatCoreAvx2 is the
/// SIMD core's layout of the same quantities), so all give the same bits.
template <class S>
struct SatCore {
  /// kNonFinite: NaN / Inf in the input, or a pair outside the documented range (sat_out_of_range).
  enum State : int { kColliding, kNonFinite, kFaceSeparated, kEdgeSeparated };
  S R[9];  ///< column-major: R[3 j + i] = R(i, j)
  S t[6];  ///< t (0-2), then tb (3-5): the projections of the face axes
  S face[6];                      ///< overlaps of axes 0-5 (lengths)
  S eo[9], ep[9], el[9];          ///< edge overlap, projection and |L|^2 by slot (see kEdgeSlot)
  // kContact, colliding: the winner (sat_finish), the sign s that oriented its axis from a toward b and
  // |L|^2 (1 for faces).
  int axis = -1;
  S s, len2;
  S depth_, normal_[3];  ///< depth; unit normal, in the boxes' frame
  int state = kColliding;

  /// Where edge k = 3 i + j (axis 6 + k) is stored in eo, ep, el.
  [[nodiscard]] static constexpr int edge_index(int k) noexcept { return kEdgeSlot[k]; }
  [[nodiscard]] const S* edge_o() const noexcept { return eo; }  ///< edge overlaps by edge_index
  [[nodiscard]] const S* edge_l() const noexcept { return el; }  ///< |L|^2 by edge_index
  [[nodiscard]] S face_overlap(int k) const noexcept { return face[k]; }  ///< overlap of axis k < 6
  /// kContact, colliding: depth + ((n_0 + n_1) + n_2) is finite (false only for junk input, whose
  /// results overflow; one test so that no NaN or Inf reaches a force).
  [[nodiscard]] bool result_finite() const noexcept {
    return std::isfinite(depth_ + ((normal_[0] + normal_[1]) + normal_[2]));
  }
  [[nodiscard]] const S* t_a() const noexcept { return t; }      ///< t (3 values)
  [[nodiscard]] const S* t_b() const noexcept { return t + 3; }  ///< tb (3 values)
  [[nodiscard]] S depth() const noexcept { return depth_; }
  [[nodiscard]] const S* normal() const noexcept { return normal_; }
};

/// How far sat_core goes.
enum class SatCoreMode {
  kOverlap,  ///< stop at the first separation (flags only)
  kContact,  ///< also the argmin when colliding
  kAll,      ///< all 15 axes, no early exit, no argmin
};

/// kSatMaxMagnitude for double; 1e15 for float (whose squares overflow beyond 1.8e19).
template <class S>
[[nodiscard]] constexpr S sat_max_magnitude() noexcept {
  return std::is_same_v<S, double> ? S(kSatMaxMagnitude) : S(1e15);
}

/// True when one of the six face overlaps or the three components of t is NaN, Inf or beyond
/// +-sat_max_magnitude() (the documented range, see kSatMaxMagnitude). Every entry of R, t, tb and both
/// extents enters the overlaps, so this catches NaN/Inf anywhere in the inputs; edge overlaps derive from
/// the same values. |t| = |c_b - c_a| and overlap + |t| >= each extent bound the rest.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE bool sat_out_of_range(const S* face, const S* t) noexcept {
  bool out = false;
  for (int k = 0; k < 6; ++k) out |= !(std::abs(face[k]) <= sat_max_magnitude<S>());
  for (int k = 0; k < 3; ++k) out |= !(std::abs(t[k]) <= sat_max_magnitude<S>());
  return out;
}

/// Keys of the minimum search (colliding pairs: every tested overlap >= 0). A face's key is its overlap
/// squared, an edge's the squared overlap per unit length (o * o) * (1 / |L|^2); +inf for an untested edge
/// (and for a NaN, which only overflow can make). The winner is the lowest axis with the smallest key
/// (compared as coded keys, sat_coded_key): faces before edges on a tie, as FCL. The reciprocal (not
/// o^2 / |L|^2) because the SIMD cores compute it from |L|^2 alone, before the overlaps are known: the
/// division leaves the critical path.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_face_key(S o) noexcept {
  return o * o;
}
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_edge_key(S o, S len2) noexcept {
  const S q = o * o * (S(1) / len2);
  return (len2 >= S(kParallelEdgeEpsilon2)) && (q == q) ? q : std::numeric_limits<S>::infinity();
}

/// Low mantissa bits of a key that carry the axis in the minimum search.
inline constexpr unsigned kKeyCodeBits = 5;

/// The minimum search compares coded keys: the key clamped to the largest finite value (+inf and NaN
/// become it), with its lowest kKeyCodeBits mantissa bits replaced by a code that increases with the axis
/// number. Keys are >= 0, so coded keys order as their bit patterns do: the smallest coded key is the
/// smallest key, compared to 2^-47 relative (2^-18 for float; the bits dropped), held by the lowest axis.
/// A SIMD core then
/// reads the winner from the low bits of one minimum instead of searching for the lanes that equal it. Every
/// path uses its own increasing code (the axis number, or the SIMD register layout), so all pick the same
/// axis.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S sat_coded_key(S key, unsigned code) noexcept {
  using U = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(U) == sizeof(S), "float or double");
  const S clamped = key < std::numeric_limits<S>::max() ? key : std::numeric_limits<S>::max();
  U u;
  std::memcpy(&u, &clamped, sizeof u);
  u = (u & ~U((1u << kKeyCodeBits) - 1u)) | U(code);
  S out;
  std::memcpy(&out, &u, sizeof out);
  return out;
}
/// The code of a coded key.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE int sat_key_code(S coded) noexcept {
  using U = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  U u;
  std::memcpy(&u, &coded, sizeof u);
  return static_cast<int>(u & U((1u << kKeyCodeBits) - 1u));
}

/// Depth and normal of the winning axis w, from its overlap o, projection p (its sign orients the axis
/// from a toward b) and |L|^2 (1 for faces): with r = sqrt(1 / |L|^2), depth = o r and normal =
/// L sign(p) r, L taken from the inputs (a column of R_a or R_b, or the cross product a_i x b_j), so a
/// face normal is exactly a column of the input rotation (r = 1). r from 1 / |L|^2 (the edge key's
/// reciprocal) lets the SIMD cores take it for every edge off the critical path: after the minimum search
/// only multiplications are left. Each product adds at most one rounding (depth within 2 ulp of o / |L|).
/// A, B: the rotations, column-major. The SIMD core does the same operations in vector registers.
template <class S, class Core>
ROBOSSIS_SAT_INLINE void sat_finish(const S* A, const S* B, int w, S o, S p, S len2, Core& c) noexcept {
  const S r = sat_sqrt(S(1) / len2);
  const S sgn = sign_of(p);
  const S f = sgn * r;
  const S* col = (w < 3 ? A : B) + 3 * (w % 3);  // the face axis (valid memory for any w)
  const int i = w < 6 ? 0 : (w - 6) / 3, j = w < 6 ? 0 : (w - 6) % 3;
  const S* ai = A + 3 * i;
  const S* bj = B + 3 * j;
  const S cross[3] = {ai[1] * bj[2] - ai[2] * bj[1], ai[2] * bj[0] - ai[0] * bj[2], ai[0] * bj[1] - ai[1] * bj[0]};
  for (int m = 0; m < 3; ++m) c.normal_[m] = (w < 6 ? col[m] : cross[m]) * f;
  c.axis = w;
  c.depth_ = o * r;
  c.s = sgn;
  c.len2 = len2;
}

/// Generic (reference) version. The minimum-overlap search, for colliding pairs (all overlaps >= 0): the
/// lowest axis in 0-14 with the smallest key (sat_face_key, sat_edge_key) on the squared overlap per unit
/// length, compared as coded keys (sat_coded_key). Comparing the rounded, coded keys instead of the
/// overlaps can differ from comparing exact lengths only where two axes agree to about 1e-14 relative
/// (then the lower axis wins, and the depths differ by about that much). The SIMD versions take the
/// minimum of the coded keys without branches and read the winner from its low bits.
template <SatCoreMode kMode, class S>
ROBOSSIS_SAT_INLINE void sat_core(const ObbT<S>& a, const ObbT<S>& b, SatCore<S>& c) noexcept {
  const Matrix3<S>& Ra = a.rotation;
  const Matrix3<S>& Rb = b.rotation;
  const S* ea = a.half_extents.data();
  const S* eb = b.half_extents.data();
  const S d[3] = {b.center[0] - a.center[0], b.center[1] - a.center[1], b.center[2] - a.center[2]};
  S absR[9];
  for (int i = 0; i < 3; ++i) {
    c.t[i] = Ra(0, i) * d[0] + Ra(1, i) * d[1] + Ra(2, i) * d[2];
    c.t[3 + i] = Rb(0, i) * d[0] + Rb(1, i) * d[1] + Rb(2, i) * d[2];
    for (int j = 0; j < 3; ++j) {
      c.R[3 * j + i] = Ra(0, i) * Rb(0, j) + Ra(1, i) * Rb(1, j) + Ra(2, i) * Rb(2, j);
      absR[3 * j + i] = std::abs(c.R[3 * j + i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    c.face[i] = ea[i] + absR[i] * eb[0] + absR[3 + i] * eb[1] + absR[6 + i] * eb[2] - std::abs(c.t[i]);
    c.face[3 + i] = eb[i] + absR[3 * i] * ea[0] + absR[3 * i + 1] * ea[1] + absR[3 * i + 2] * ea[2] - std::abs(c.t[3 + i]);
  }
  if (kMode != SatCoreMode::kAll) {
    if (sat_out_of_range(c.face, c.t)) {
      c.state = SatCore<S>::kNonFinite;
      return;
    }
    bool sep = false;
    for (int k = 0; k < 6; ++k) sep |= c.face[k] < S(0);
    if (sep) {
      c.state = SatCore<S>::kFaceSeparated;
      return;
    }
  }
  bool sep = false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, slot = kEdgeSlot[3 * i + j];
      const S r1 = c.R[3 * j + i1], r2 = c.R[3 * j + i2];
      const S proj = c.t[i2] * r1 - c.t[i1] * r2;
      const S ra = ea[i1] * absR[3 * j + i2] + ea[i2] * absR[3 * j + i1];
      const S rb = eb[j1] * absR[3 * j2 + i] + eb[j2] * absR[3 * j1 + i];
      c.eo[slot] = ra + rb - std::abs(proj);
      c.ep[slot] = proj;
      c.el[slot] = r1 * r1 + r2 * r2;
      sep |= (c.el[slot] >= S(kParallelEdgeEpsilon2)) & std::signbit(c.eo[slot]);
    }
  }
  if (kMode == SatCoreMode::kAll) return;
  if (sep) {
    c.state = SatCore<S>::kEdgeSeparated;
    return;
  }
  if (kMode != SatCoreMode::kContact) return;
  // The winner: the smallest coded key (code = axis number; see sat_coded_key).
  S best = sat_coded_key(sat_face_key(c.face[0]), 0u);
  for (int k = 1; k < 6; ++k) best = std::min(best, sat_coded_key(sat_face_key(c.face[k]), unsigned(k)));
  for (int k = 0; k < 9; ++k) {
    const int slot = kEdgeSlot[k];
    best = std::min(best, sat_coded_key(sat_edge_key(c.eo[slot], c.el[slot]), unsigned(6 + k)));
  }
  const int w = sat_key_code(best);
  const int slot = kEdgeSlot[w < 6 ? 0 : w - 6];
  const bool face = w < 6;
  sat_finish(a.rotation.data(), b.rotation.data(), w, face ? c.face[w] : c.eo[slot], face ? c.t[w] : c.ep[slot],
             face ? S(1) : c.el[slot], c);
}

#if ROBOSSIS_SAT_SSE2
/// sat_edge_key on two lanes (untested: the mask of lanes with |L|^2 < epsilon^2).
[[nodiscard]] ROBOSSIS_SAT_INLINE __m128d sse2_edge_key(__m128d o, __m128d len2, __m128d untested, __m128d inf) noexcept {
  const __m128d q = _mm_mul_pd(_mm_mul_pd(o, o), _mm_div_pd(_mm_set1_pd(1.0), len2));
  const __m128d valid = _mm_andnot_pd(untested, _mm_cmpord_pd(q, q));
  return _mm_or_pd(_mm_and_pd(valid, q), _mm_andnot_pd(valid, inf));
}

/// SSE2 version for double: two lanes per register, the same operations in the same order per lane.
template <SatCoreMode kMode>
ROBOSSIS_SAT_INLINE void sat_core(const ObbT<double>& a, const ObbT<double>& b, SatCore<double>& c) noexcept {
  const double* A = a.rotation.data();  // column-major: A[3 i + m] = Ra(m, i)
  const double* B = b.rotation.data();
  const double* ea = a.half_extents.data();
  const double* eb = b.half_extents.data();
  const __m128d sign_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
  const auto abs = [&](__m128d x) { return _mm_and_pd(x, sign_mask); };
  const auto add = [](__m128d x, __m128d y) { return _mm_add_pd(x, y); };
  const auto sub = [](__m128d x, __m128d y) { return _mm_sub_pd(x, y); };
  const auto mul = [](__m128d x, __m128d y) { return _mm_mul_pd(x, y); };
  const auto lo = [](__m128d x) { return _mm_cvtsd_f64(x); };
  // Lane broadcasts with pshufd: one non-destructive instruction (unpck*pd needs a copy first).
  const auto dup_lo = [](__m128d x) { return _mm_castsi128_pd(_mm_shuffle_epi32(_mm_castpd_si128(x), 0x44)); };
  const auto dup_hi = [](__m128d x) { return _mm_castsi128_pd(_mm_shuffle_epi32(_mm_castpd_si128(x), 0xEE)); };
  const auto hi = [](__m128d x) { return _mm_cvtsd_f64(_mm_unpackhi_pd(x, x)); };

  const __m128d d01 = _mm_sub_pd(_mm_loadu_pd(b.center.data()), _mm_loadu_pd(a.center.data()));
  const double d2 = b.center[2] - a.center[2];
  const __m128d D0 = dup_lo(d01), D1 = dup_hi(d01), D2 = _mm_set1_pd(d2);
  // Rows m of the first two columns: Am = (Ra(m, 0), Ra(m, 1)), Bm = (Rb(m, 0), Rb(m, 1)).
  const __m128d A0 = _mm_set_pd(A[3], A[0]), A1 = _mm_set_pd(A[4], A[1]), A2 = _mm_set_pd(A[5], A[2]);
  const __m128d B0 = _mm_set_pd(B[3], B[0]), B1 = _mm_set_pd(B[4], B[1]), B2 = _mm_set_pd(B[5], B[2]);
  // Cj = (R(0, j), R(1, j)); R2 = (R(2, 0), R(2, 1)); r22 = R(2, 2).
  const auto col = [&](int j) {
    const __m128d b01 = _mm_loadu_pd(B + 3 * j);
    return add(add(mul(A0, dup_lo(b01)), mul(A1, dup_hi(b01))), mul(A2, _mm_set1_pd(B[3 * j + 2])));
  };
  const __m128d C0 = col(0), C1 = col(1), C2 = col(2);
  const __m128d a67 = _mm_loadu_pd(A + 6);
  const __m128d R2 = add(add(mul(dup_lo(a67), B0), mul(dup_hi(a67), B1)), mul(_mm_set1_pd(A[8]), B2));
  const double r22 = A[6] * B[6] + A[7] * B[7] + A[8] * B[8];
  const __m128d T01 = add(add(mul(A0, D0), mul(A1, D1)), mul(A2, D2));
  const double t2 = A[6] * lo(D0) + A[7] * lo(D1) + A[8] * d2;
  const __m128d TB01 = add(add(mul(B0, D0), mul(B1, D1)), mul(B2, D2));
  const double tb2 = B[6] * lo(D0) + B[7] * lo(D1) + B[8] * d2;
  // Rows 0 and 1 of the first two columns.
  const __m128d Row0 = _mm_unpacklo_pd(C0, C1), Row1 = _mm_unpackhi_pd(C0, C1);
  const __m128d aC0 = abs(C0), aC1 = abs(C1), aC2 = abs(C2), aR2 = abs(R2), aRow0 = abs(Row0), aRow1 = abs(Row1);
  const double ar20 = lo(aR2), ar21 = hi(aR2), ar22 = std::abs(r22), ar02 = lo(aC2), ar12 = hi(aC2);

  const __m128d EA01 = _mm_loadu_pd(ea), EB01 = _mm_loadu_pd(eb);
  const __m128d EA0 = dup_lo(EA01), EA1 = dup_hi(EA01), EA2 = _mm_set1_pd(ea[2]);
  const __m128d EB0 = dup_lo(EB01), EB1 = dup_hi(EB01), EB2 = _mm_set1_pd(eb[2]);
  const __m128d FA = sub(add(add(add(EA01, mul(aC0, EB0)), mul(aC1, EB1)), mul(aC2, EB2)), abs(T01));
  const double fa2 = ea[2] + ar20 * eb[0] + ar21 * eb[1] + ar22 * eb[2] - std::abs(t2);
  const __m128d FB = sub(add(add(add(EB01, mul(aRow0, EA0)), mul(aRow1, EA1)), mul(aR2, EA2)), abs(TB01));
  const double fb2 = eb[2] + ar02 * ea[0] + ar12 * ea[1] + ar22 * ea[2] - std::abs(tb2);

  _mm_storeu_pd(c.R, C0);
  c.R[2] = lo(R2);
  _mm_storeu_pd(c.R + 3, C1);
  c.R[5] = hi(R2);
  _mm_storeu_pd(c.R + 6, C2);
  c.R[8] = r22;
  _mm_storeu_pd(c.t, T01);
  c.t[2] = t2;
  _mm_storeu_pd(c.t + 3, TB01);
  c.t[3 + 2] = tb2;
  _mm_storeu_pd(c.face, FA);
  c.face[2] = fa2;
  _mm_storeu_pd(c.face + 3, FB);
  c.face[5] = fb2;

  const __m128d zero = _mm_setzero_pd();
  const __m128d F25 = _mm_set_pd(fb2, fa2);
  if (kMode != SatCoreMode::kAll) {
    // NaN, Inf or beyond the documented range in a face overlap or a projection (not <= is true for NaN).
    const __m128d lim = _mm_set1_pd(kSatMaxMagnitude);
    const __m128d out = _mm_or_pd(_mm_or_pd(_mm_cmpnle_pd(abs(FA), lim), _mm_cmpnle_pd(abs(FB), lim)),
                                  _mm_or_pd(_mm_or_pd(_mm_cmpnle_pd(abs(F25), lim), _mm_cmpnle_pd(abs(T01), lim)),
                                            _mm_cmpnle_sd(abs(_mm_set_sd(t2)), lim)));
    if (_mm_movemask_pd(out)) {
      c.state = SatCore<double>::kNonFinite;
      return;
    }
    if (_mm_movemask_pd(_mm_or_pd(_mm_or_pd(FA, FB), F25))) {  // a sign bit: overlap < 0 (never -0)
      c.state = SatCore<double>::kFaceSeparated;
      return;
    }
  }

  // Edges (i = 0, 1) of column j: R(i1, j) = (R(1, j), R(2, j)), R(i2, j) = (R(2, j), R(0, j)).
  const __m128d T_i1 = _mm_shuffle_pd(T01, _mm_set_sd(t2), 1);    // (t1, t2)
  const __m128d T_i2 = _mm_unpacklo_pd(_mm_set_sd(t2), T01);      // (t2, t0)
  const __m128d EA_i1 = _mm_loadu_pd(ea + 1);                     // (ea1, ea2)
  const __m128d EA_i2 = _mm_unpacklo_pd(EA2, EA01);               // (ea2, ea0)
  const __m128d eps2 = _mm_set1_pd(kParallelEdgeEpsilon2), inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
  // Separation: a tested edge with overlap < 0, read from the sign bit (an overlap is never -0: it is
  // (E_a + E_b) - |p| with E_a + E_b >= +0, and x - x = +0).
  __m128d sep = zero;
  // Key for the minimum search (kContact, sse2_edge_key). Unused (and removed by the compiler) in the
  // other modes.
  const auto edge_pair = [&](__m128d r1, __m128d r2, __m128d t_i1, __m128d t_i2, __m128d ea_i1, __m128d ea_i2,
                             __m128d eb_j1, __m128d ar_j2, __m128d eb_j2, __m128d ar_j1, int slot) {
    const __m128d proj = sub(mul(t_i2, r1), mul(t_i1, r2));
    const __m128d ra = add(mul(ea_i1, abs(r2)), mul(ea_i2, abs(r1)));
    const __m128d rb = add(mul(eb_j1, ar_j2), mul(eb_j2, ar_j1));
    const __m128d ov = sub(add(ra, rb), abs(proj));
    const __m128d len2 = add(mul(r1, r1), mul(r2, r2));
    const __m128d untested = _mm_cmplt_pd(len2, eps2);
    sep = _mm_or_pd(sep, _mm_andnot_pd(untested, ov));
    _mm_storeu_pd(c.eo + slot, ov);
    _mm_storeu_pd(c.ep + slot, proj);
    _mm_storeu_pd(c.el + slot, len2);
    return sse2_edge_key(ov, len2, untested, inf);
  };
  const __m128d X0 = R2, X1 = dup_hi(R2), X2 = _mm_set_sd(r22);  // R(2, j) in the low lane
  const __m128d q0 =
      edge_pair(_mm_shuffle_pd(C0, X0, 1), _mm_unpacklo_pd(X0, C0), T_i1, T_i2, EA_i1, EA_i2, EB1, aC2, EB2, aC1, 0);
  const __m128d q1 =
      edge_pair(_mm_shuffle_pd(C1, X1, 1), _mm_unpacklo_pd(X1, C1), T_i1, T_i2, EA_i1, EA_i2, EB2, aC0, EB0, aC2, 2);
  const __m128d q2 =
      edge_pair(_mm_shuffle_pd(C2, X2, 1), _mm_unpacklo_pd(X2, C2), T_i1, T_i2, EA_i1, EA_i2, EB0, aC1, EB1, aC0, 4);
  // Edges (2, 0) and (2, 1): R(i1, j) = R(0, j), R(i2, j) = R(1, j).
  const __m128d aX2 = _mm_set_sd(ar22);
  const __m128d q3 = edge_pair(Row0, Row1, dup_lo(T01), dup_hi(T01), EA0, EA1,
                               _mm_loadu_pd(eb + 1), _mm_unpacklo_pd(aX2, aR2), _mm_unpacklo_pd(EB2, EB01),
                               _mm_shuffle_pd(aR2, aX2, 1), 6);
  // Edge (2, 2) (slot 8): R(i1, j) = R(0, 2), R(i2, j) = R(1, 2).
  double o8s, l8s;
  {
    const double r1 = lo(C2), r2 = hi(C2), t0 = lo(T01), t1 = hi(T01);
    const double proj = t1 * r1 - t0 * r2;
    const double ra = ea[0] * std::abs(r2) + ea[1] * std::abs(r1);
    const double rb = eb[0] * ar21 + eb[1] * ar20;
    o8s = ra + rb - std::abs(proj);
    l8s = r1 * r1 + r2 * r2;
    c.eo[8] = o8s;
    c.ep[8] = proj;
    c.el[8] = l8s;
  }
  const __m128d o8 = _mm_set1_pd(o8s), l8 = _mm_set1_pd(l8s);
  const __m128d untested8 = _mm_cmplt_pd(l8, eps2);
  sep = _mm_or_pd(sep, _mm_andnot_pd(untested8, o8));
  if (kMode == SatCoreMode::kAll) return;
  if (_mm_movemask_pd(sep)) {
    c.state = SatCore<double>::kEdgeSeparated;
    return;
  }
  if (kMode != SatCoreMode::kContact) return;

  // Coded keys (see sat_coded_key; code = axis number) and their minimum, whose low bits name the winner.
  const __m128d q8 = sse2_edge_key(o8, l8, untested8, inf);
  const __m128d big = _mm_set1_pd(std::numeric_limits<double>::max());
  const __m128d clear = _mm_castsi128_pd(_mm_set1_epi64x(~static_cast<long long>((1u << kKeyCodeBits) - 1u)));
  const auto coded = [&](__m128d k, long long lo, long long hi) {  // min(k, max): +inf and NaN give max
    return _mm_or_pd(_mm_and_pd(_mm_min_pd(k, big), clear), _mm_castsi128_pd(_mm_set_epi64x(hi, lo)));
  };
  // Lanes: faces (0, 1), (3, 4), (2, 5); edge slots (0, 3), (1, 4), (2, 5), (6, 7), 8 (both lanes).
  const __m128d cA = coded(mul(FA, FA), 0, 1), cB = coded(mul(FB, FB), 3, 4), c25 = coded(mul(F25, F25), 2, 5);
  const __m128d c0 = coded(q0, 6, 9), c1 = coded(q1, 7, 10), c2 = coded(q2, 8, 11), c3 = coded(q3, 12, 13),
                c8 = coded(q8, 14, 14);
  __m128d km = _mm_min_pd(_mm_min_pd(_mm_min_pd(cA, cB), _mm_min_pd(c25, c8)),
                          _mm_min_pd(_mm_min_pd(c0, c1), _mm_min_pd(c2, c3)));
  km = _mm_min_pd(km, _mm_shuffle_pd(km, km, 1));
  const int w = static_cast<int>(_mm_cvtsi128_si32(_mm_castpd_si128(km)) & ((1 << kKeyCodeBits) - 1));
  const bool face = w < 6;
  const int slot = kEdgeSlot[face ? 0 : w - 6];
  sat_finish(A, B, w, face ? c.face[w] : c.eo[slot], face ? c.t[w] : c.ep[slot], face ? 1.0 : c.el[slot], c);
}
#endif

/// Contact point for a face axis: the reference box owns the face (normal s * e_k in its own axes); the
/// incident box has centre c and axes Q (columns) in the reference box's axes. Every incident corner is
/// weighted by how far it has passed the reference face (max(0, penetration)), after clamping it into the
/// face rectangle; the point lies halfway through the depth. This is continuous in the poses (no jump
/// between corners when faces become parallel), and exact (the patch centre) for parallel faces.
/// Q is given as Q(r, col) = q[r * q_row + col * q_col], so R and R^T share the code.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE Vector3<S> face_point(const S* c, const S* q, int q_row, int q_col, const S* e_ref,
                                           const S* e_inc, int k, S s, S depth) noexcept {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  // Rows k, k1, k2 of Q scaled by the incident extents (the corner offsets along the three components).
  S qk[3], qu[3], qv[3];
  for (int m = 0; m < 3; ++m) {
    qk[m] = q[k * q_row + m * q_col] * e_inc[m];
    qu[m] = q[k1 * q_row + m * q_col] * e_inc[m];
    qv[m] = q[k2 * q_row + m * q_col] * e_inc[m];
  }
  // Corner m (bit b of m: sign of offset b) = ((c + +-q0) + +-q1) + +-q2, shared through a sum tree.
  S pk[8], pu[8], pv[8];
  {
    S k1s[2], u1[2], v1[2];
    for (int b0 = 0; b0 < 2; ++b0) {
      k1s[b0] = c[k] + (b0 ? qk[0] : -qk[0]);
      u1[b0] = c[k1] + (b0 ? qu[0] : -qu[0]);
      v1[b0] = c[k2] + (b0 ? qv[0] : -qv[0]);
    }
    S k2s[4], u2[4], v2[4];
    for (int m = 0; m < 4; ++m) {
      const bool b1 = (m & 2) != 0;
      k2s[m] = k1s[m & 1] + (b1 ? qk[1] : -qk[1]);
      u2[m] = u1[m & 1] + (b1 ? qu[1] : -qu[1]);
      v2[m] = v1[m & 1] + (b1 ? qv[1] : -qv[1]);
    }
    for (int m = 0; m < 8; ++m) {
      const bool b2 = (m & 4) != 0;
      pk[m] = k2s[m & 3] + (b2 ? qk[2] : -qk[2]);
      pu[m] = u2[m & 3] + (b2 ? qu[2] : -qu[2]);
      pv[m] = v2[m & 3] + (b2 ? qv[2] : -qv[2]);
    }
  }
  const S ek = e_ref[k], eu = e_ref[k1], ev = e_ref[k2];
  S w_sum = S(0), u_sum = S(0), v_sum = S(0);
  for (int m = 0; m < 8; ++m) {
    const S pen = ek - s * pk[m];
    const S w = pen > S(0) ? pen : S(0);
    const S u = std::min(eu, std::max(-eu, pu[m]));
    const S v = std::min(ev, std::max(-ev, pv[m]));
    w_sum += w;
    u_sum += w * u;
    v_sum += w * v;
  }
  Vector3<S> point;
  point[k] = s * (ek - depth / S(2));
  if (w_sum > S(0)) {
    point[k1] = u_sum / w_sum;
    point[k2] = v_sum / w_sum;
  } else {  // touching (depth 0): the deepest corner (the first one of the deepest)
    S best_pen = -std::numeric_limits<S>::infinity(), best_u = S(0), best_v = S(0);
    for (int m = 0; m < 8; ++m) {
      const S pen = ek - s * pk[m];
      if (pen > best_pen) {
        best_pen = pen;
        best_u = std::min(eu, std::max(-eu, pu[m]));
        best_v = std::min(ev, std::max(-ev, pv[m]));
      }
    }
    point[k1] = best_u;
    point[k2] = best_v;
  }
  return point;
}

#if ROBOSSIS_SAT_SSE2
/// SSE2 version of face_point: the two in-face components (k1, k2) share a register, the normal
/// component k is duplicated in both lanes (so the weights need no broadcast). Same operations per value.
[[nodiscard]] ROBOSSIS_SAT_INLINE Vector3<double> face_point(const double* c, const double* q, int q_row, int q_col,
                                                            const double* e_ref, const double* e_inc, int k, double s,
                                                            double depth) noexcept {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  __m128d K[3], UV[3];
  for (int m = 0; m < 3; ++m) {
    const __m128d e = _mm_set1_pd(e_inc[m]);
    K[m] = _mm_mul_pd(_mm_set1_pd(q[k * q_row + m * q_col]), e);
    UV[m] = _mm_mul_pd(_mm_set_pd(q[k2 * q_row + m * q_col], q[k1 * q_row + m * q_col]), e);
  }
  // Corner m (bit b of m: sign of offset b) = ((c + +-q0) + +-q1) + +-q2, shared through a sum tree.
  const __m128d ck = _mm_set1_pd(c[k]), cuv = _mm_set_pd(c[k2], c[k1]);
  const __m128d k1s[2] = {_mm_sub_pd(ck, K[0]), _mm_add_pd(ck, K[0])};
  const __m128d uv1[2] = {_mm_sub_pd(cuv, UV[0]), _mm_add_pd(cuv, UV[0])};
  __m128d k2s[4], uv2[4];
  for (int m = 0; m < 4; ++m) {
    k2s[m] = (m & 2) ? _mm_add_pd(k1s[m & 1], K[1]) : _mm_sub_pd(k1s[m & 1], K[1]);
    uv2[m] = (m & 2) ? _mm_add_pd(uv1[m & 1], UV[1]) : _mm_sub_pd(uv1[m & 1], UV[1]);
  }
  // pen = e_k - s * p_k (s = +-1: a sign flip), w = max(0, pen), (u, v) clamped into the face.
  const __m128d flip = _mm_and_pd(_mm_set1_pd(s), _mm_set1_pd(-0.0));
  const __m128d ek = _mm_set1_pd(e_ref[k]), euv = _mm_set_pd(e_ref[k2], e_ref[k1]);
  const __m128d neg_euv = _mm_xor_pd(euv, _mm_set1_pd(-0.0));
  const __m128d zero = _mm_setzero_pd();
  __m128d w_sum = zero, uv_sum = zero;
  for (int m = 0; m < 8; ++m) {
    const __m128d pk = (m & 4) ? _mm_add_pd(k2s[m & 3], K[2]) : _mm_sub_pd(k2s[m & 3], K[2]);
    const __m128d puv = (m & 4) ? _mm_add_pd(uv2[m & 3], UV[2]) : _mm_sub_pd(uv2[m & 3], UV[2]);
    const __m128d w = _mm_max_pd(_mm_sub_pd(ek, _mm_xor_pd(pk, flip)), zero);
    w_sum = _mm_add_pd(w_sum, w);
    uv_sum = _mm_add_pd(uv_sum, _mm_mul_pd(w, _mm_min_pd(_mm_max_pd(puv, neg_euv), euv)));
  }
  Vector3<double> point;
  point[k] = s * (e_ref[k] - depth / 2.0);
  if (_mm_comigt_sd(w_sum, zero)) {
    const __m128d uv = _mm_div_pd(uv_sum, w_sum);
    point[k1] = _mm_cvtsd_f64(uv);
    point[k2] = _mm_cvtsd_f64(_mm_unpackhi_pd(uv, uv));
  } else {  // touching (depth 0): the deepest corner (the first one of the deepest)
    double best_pen = -std::numeric_limits<double>::infinity(), best_u = 0.0, best_v = 0.0;
    for (int m = 0; m < 8; ++m) {
      const __m128d pk = (m & 4) ? _mm_add_pd(k2s[m & 3], K[2]) : _mm_sub_pd(k2s[m & 3], K[2]);
      const __m128d puv = (m & 4) ? _mm_add_pd(uv2[m & 3], UV[2]) : _mm_sub_pd(uv2[m & 3], UV[2]);
      const double pen = _mm_cvtsd_f64(_mm_sub_pd(ek, _mm_xor_pd(pk, flip)));
      if (pen > best_pen) {
        const __m128d uv = _mm_min_pd(_mm_max_pd(puv, neg_euv), euv);
        best_pen = pen;
        best_u = _mm_cvtsd_f64(uv);
        best_v = _mm_cvtsd_f64(_mm_unpackhi_pd(uv, uv));
      }
    }
    point[k1] = best_u;
    point[k2] = best_v;
  }
  return point;
}
#endif

/// x when keep, else +0 (branch-free).
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE S keep_if(bool keep, S x) noexcept {
  return keep ? x : S(0);
}
#if ROBOSSIS_SAT_SSE2
[[nodiscard]] ROBOSSIS_SAT_INLINE double keep_if(bool keep, double x) noexcept {
  return _mm_cvtsd_f64(_mm_and_pd(_mm_castsi128_pd(_mm_set1_epi64x(-static_cast<long long>(keep))), _mm_set_sd(x)));
}
#endif

/// Contact point for edge axis a_i x b_j with unit normal n (a's axes, from a toward b): the midpoint of
/// the closest points of the two contacting edges (a's edge furthest along +n, b's furthest along -n),
/// each clamped to its edge. R is the relative rotation (column-major), t = R_a^T (c_b - c_a).
template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE Vector3<S> edge_point(const S* R, const S* t, S len2, const S* ea, const S* eb,
                                                        int i, int j, const S* n) noexcept {
  S pa[3], pb[3] = {t[0], t[1], t[2]};
  for (int m = 0; m < 3; ++m) pa[m] = keep_if(m != i, ea[m] * sign_of(n[m]));
  for (int m = 0; m < 3; ++m) {
    const S* col = R + 3 * m;
    const S g = eb[m] * sign_of(n[0] * col[0] + n[1] * col[1] + n[2] * col[2]);
    for (int r = 0; r < 3; ++r) pb[r] -= keep_if(m != j, g * col[r]);  // x - (+0) == x
  }
  const S* c = R + 3 * j;
  const S d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
  const S bij = c[i], ad = d[i], cd = c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
  const S denom = len2;  // = 1 - (a_i . b_j)^2 > 0 for a tested edge axis
  S s = (ad - bij * cd) / denom, u = (bij * ad - cd) / denom;
  s = std::min(ea[i], std::max(-ea[i], s));
  u = std::min(eb[j], std::max(-eb[j], u));
  Vector3<S> p;
  // pa[m] != 0 for m != i (extents > 0), so adding +0 there changes nothing.
  for (int r = 0; r < 3; ++r) p[r] = (pa[r] + keep_if(r == i, s) + pb[r] + u * c[r]) / S(2);
  return p;
}

// The layout the SIMD core relies on: center, rotation, half_extents contiguous, no padding.
static_assert(sizeof(ObbT<double>) == 15 * sizeof(double), "Obb must hold 15 contiguous doubles");

}  // namespace detail
}  // namespace robossis

namespace robossis {

/// What sat_contact computes besides the flag, depth, normal and axis.
enum class SatOutput : std::uint8_t {
  kWithPoint,    ///< also the contact point estimate (needed for torques); the default
  kDepthNormal,  ///< skip the contact point (point stays zero): depth and normal only
};

namespace detail {

#if defined(__GNUC__) || defined(__clang__)
#define ROBOSSIS_SAT_COLD __attribute__((noinline, cold))
#else
#define ROBOSSIS_SAT_COLD
#endif
/// The status of a pair the core refused: kNonFiniteInput for NaN / Inf anywhere in the boxes, else
/// kDegenerateInput (finite but outside the range of kSatMaxMagnitude). Out of line: the rare path.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_COLD ContactStatus sat_input_status(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  const bool finite = a.center.allFinite() && a.rotation.allFinite() && a.half_extents.allFinite() &&
                      b.center.allFinite() && b.rotation.allFinite() && b.half_extents.allFinite();
  return finite ? ContactStatus::kDegenerateInput : ContactStatus::kNonFiniteInput;
}

/// sat_contact's result from a core computed by any path (Core = SatCore<S> or SatCoreAvx2).
template <class S, class Core>
ROBOSSIS_SAT_INLINE ContactT<S> sat_contact_from_core(const ObbT<S>& a, const ObbT<S>& b, const Core& c,
                                                      SatOutput output) noexcept {
  ContactT<S> out;
  if (c.state != Core::kColliding) {
    if (c.state == Core::kNonFinite) {
      out.status = sat_input_status(a, b);
    } else {  // report the first separating axis and its gap
      for (int k = 0; k < 6; ++k) {
        if (c.face_overlap(k) < S(0)) {
          out.axis = k;
          out.separation = -c.face_overlap(k);
          return out;
        }
      }
      if (c.state == Core::kFaceSeparated) return out;  // (not reached: a face overlap was negative)
      for (int k = 0; k < 9; ++k) {
        const int slot = Core::edge_index(k);
        if (c.edge_o()[slot] < S(0) && c.edge_l()[slot] >= S(kParallelEdgeEpsilon2)) {
          out.axis = 6 + k;
          out.separation = -c.edge_o()[slot] / std::sqrt(c.edge_l()[slot]);
          return out;
        }
      }
    }
    return out;
  }
  const int axis = c.axis;
  const S s = c.s, best_len2 = c.len2;
  out.colliding = true;
  out.axis = axis;
  out.depth = c.depth();
  out.normal = Vector3<S>(c.normal()[0], c.normal()[1], c.normal()[2]);
  // Finite rotations always give finite results; junk matrices (the precondition broken) can overflow.
  // One check keeps a NaN from ever reaching a force.
  const auto degenerate = [&out] {
    out = ContactT<S>{};
    out.status = ContactStatus::kDegenerateInput;
    return out;
  };
  if (!c.result_finite()) return degenerate();
  if (output == SatOutput::kDepthNormal) return out;

  // Face point of face axis f < 6 with orientation sign sf (from a toward b) and overlap o.
  // Reference box a (axes 0-2): incident centre t, axes R. Reference box b (3-5): a's centre in b's axes
  // is -tb and a's axes are the columns of R^T; b's face that faces a has outward normal -sf * e_k.
  const auto face_contact_point = [&a, &b, &c](int f, S sf, S o) {
    const bool ref_a = f < 3;
    const S minus_tb[3] = {-c.t_b()[0], -c.t_b()[1], -c.t_b()[2]};
    const S* ea = a.half_extents.data();
    const S* eb = b.half_extents.data();
    const ObbT<S>& ref = ref_a ? a : b;
    const Vector3<S> local = face_point(ref_a ? c.t_a() : minus_tb, c.R, ref_a ? 1 : 3, ref_a ? 3 : 1, ref_a ? ea : eb,
                                        ref_a ? eb : ea, ref_a ? f : f - 3, ref_a ? sf : -sf, o);
    return Vector3<S>(ref.center + ref.rotation * local);
  };
  if (axis < 6) {
    out.point = face_contact_point(axis, s, out.depth);
  } else {
    // The unit axis in a's axes (edge_point works there): s L / |L| with L from R by table (R[9] = 0).
    S n_a[3];
    const S l = sat_sqrt(best_len2);
    for (int m = 0; m < 3; ++m) {
      const int idx = kAxisIndex[axis][m];
      n_a[m] = s * (S(kAxisSign[axis][m]) * (idx == 9 ? S(0) : c.R[idx]) / l);
    }
    out.point = a.center + a.rotation * edge_point(c.R, c.t_a(), best_len2, a.half_extents.data(), b.half_extents.data(),
                                                   (axis - 6) / 3, (axis - 6) % 3, n_a);
    // Where two faces press flat together, an edge axis a_i x b_j can equal a face normal (edges crossing in
    // the face plane) or undercut it by a hair once the faces tilt; the edges' crossing is then a corner of
    // the contact patch, not its middle, and the point would jump by the patch size whenever the argmin
    // passes between the edge and the face. So the point moves from the best face's estimate (edge overlap
    // equal to the face's) to the edge estimate (edge overlap kEdgePointBlend below it) linearly: continuous
    // through the change of winner.
    int f = 0;
    for (int k = 1; k < 6; ++k) f = c.face_overlap(k) < c.face_overlap(f) ? k : f;
    const S excess = c.face_overlap(f) - out.depth, band = S(kEdgePointBlend) * out.depth;
    if (excess < band) {
      const S w = excess > S(0) ? excess / band : S(0);
      const Vector3<S> pf = face_contact_point(f, sign_of(f < 3 ? c.t_a()[f] : c.t_b()[f - 3]), c.face_overlap(f));
      out.point = pf + w * (out.point - pf);
    }
  }
  if (!out.point.allFinite()) return degenerate();
  return out;
}

/// The paths, for tests and reports; all give the same bits (same operations in the same order).
enum class SatPath : std::uint8_t {
  kScalar,  ///< portable C++
  kSse2,    ///< SSE2 (x86-64 baseline); the scalar code where SSE2 is not compiled in
  kAvx2,    ///< AVX2, chosen at run time when the CPU has it (GCC/Clang on x86)
  kAvx512,  ///< the same SIMD core built for AVX-512 F/VL/DQ (GCC on x86), chosen before AVX2 when present
};

template <class S>
ROBOSSIS_SAT_INLINE ContactT<S> sat_contact_scalar(const ObbT<S>& a, const ObbT<S>& b, SatOutput output) noexcept {
  SatCore<S> c;
  sat_core<SatCoreMode::kContact, S>(a, b, c);  // explicit S: the generic template, never the SSE2 overload
  return sat_contact_from_core(a, b, c, output);
}
template <class S>
ROBOSSIS_SAT_INLINE ContactT<S> sat_contact_sse2(const ObbT<S>& a, const ObbT<S>& b, SatOutput output) noexcept {
  SatCore<S> c;
  sat_core<SatCoreMode::kContact>(a, b, c);  // the SSE2 overload for double when compiled in
  return sat_contact_from_core(a, b, c, output);
}
template <class S>
ROBOSSIS_SAT_INLINE bool sat_overlap_scalar(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  SatCore<S> c;
  sat_core<SatCoreMode::kOverlap, S>(a, b, c);
  return c.state == SatCore<S>::kColliding;
}
template <class S>
ROBOSSIS_SAT_INLINE bool sat_overlap_sse2(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  SatCore<S> c;
  sat_core<SatCoreMode::kOverlap>(a, b, c);
  return c.state == SatCore<S>::kColliding;
}

#if ROBOSSIS_SAT_AVX2
// The SSE2 path out of line where a SIMD build can be chosen, so that the dispatching entry points stay a
// load, a compare and a call, and the SIMD cores call it for rare reports (the SSE2 code inlined there would
// give them a large stack frame).
[[nodiscard]] __attribute__((noinline)) inline Contact sat_contact_sse2_out(const Obb& a, const Obb& b,
                                                                           SatOutput output) noexcept {
  return sat_contact_sse2(a, b, output);
}
[[nodiscard]] __attribute__((noinline)) inline bool sat_overlap_sse2_out(const Obb& a, const Obb& b) noexcept {
  return sat_overlap_sse2(a, b);
}
#endif

}  // namespace detail
}  // namespace robossis

#if ROBOSSIS_SAT_AVX2
#include "robossis/contact/detail/sat_core_avx2.hpp"
#else
#undef ROBOSSIS_SAT_AVX512  // the AVX-512 build is part of the SIMD core
#define ROBOSSIS_SAT_AVX512 0
#endif

namespace robossis {
namespace detail {

#if ROBOSSIS_SAT_AVX2
/// True when the CPU (and OS) support AVX2; asked once.
[[nodiscard]] inline bool sat_avx2_available() noexcept {
#if defined(__AVX2__)
  return true;
#else
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return available;
#endif
}
#else
[[nodiscard]] constexpr bool sat_avx2_available() noexcept { return false; }
#endif
#if ROBOSSIS_SAT_AVX512
/// True when the CPU (and OS: __builtin_cpu_supports checks that the registers are enabled) support
/// AVX-512 F, VL and DQ; asked once.
[[nodiscard]] inline bool sat_avx512_available() noexcept {
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0 &&
           __builtin_cpu_supports("avx512dq") != 0;
  }();
  return available;
}
#else
[[nodiscard]] constexpr bool sat_avx512_available() noexcept { return false; }
#endif

/// The widest SIMD build this CPU runs (AVX-512 before AVX2), or none. Decided once, during static
/// initialisation, so that a call reads it with one load (no guard). Before that (a call from another
/// static initialiser) it reads kNone: the SSE2 path, which gives the same bits.
enum class SatSimd : std::uint8_t { kNone, kAvx2, kAvx512 };
inline const SatSimd kSatSimd = sat_avx512_available() ? SatSimd::kAvx512
                                : sat_avx2_available() ? SatSimd::kAvx2
                                                       : SatSimd::kNone;
[[nodiscard]] inline SatSimd sat_simd() noexcept { return kSatSimd; }

/// sat_contact / sat_overlap on a SIMD build, or on the SSE2 path for kNone.
[[nodiscard]] inline Contact sat_contact_simd(SatSimd simd, const Obb& a, const Obb& b, SatOutput output) noexcept {
  const bool dn = output == SatOutput::kDepthNormal;
#if ROBOSSIS_SAT_AVX512
  if (simd == SatSimd::kAvx512) {
    return dn ? avx512::sat_contact<SatOutput::kDepthNormal>(a, b) : avx512::sat_contact<SatOutput::kWithPoint>(a, b);
  }
#endif
#if ROBOSSIS_SAT_AVX2
  if (simd == SatSimd::kAvx2) {
    return dn ? avx2::sat_contact<SatOutput::kDepthNormal>(a, b) : avx2::sat_contact<SatOutput::kWithPoint>(a, b);
  }
  return sat_contact_sse2_out(a, b, output);
#else
  (void)simd;
  (void)dn;
  return sat_contact_sse2(a, b, output);
#endif
}
[[nodiscard]] inline bool sat_overlap_simd(SatSimd simd, const Obb& a, const Obb& b) noexcept {
#if ROBOSSIS_SAT_AVX512
  if (simd == SatSimd::kAvx512) return avx512::sat_overlap(a, b);
#endif
#if ROBOSSIS_SAT_AVX2
  if (simd == SatSimd::kAvx2) return avx2::sat_overlap(a, b);
  return sat_overlap_sse2_out(a, b);
#else
  (void)simd;
  return sat_overlap_sse2(a, b);
#endif
}

/// Whether `path` can run here (kScalar and kSse2 always can: kSse2 falls back to the scalar code).
[[nodiscard]] inline bool sat_path_available(SatPath path) noexcept {
  return path == SatPath::kAvx512 ? sat_avx512_available() : path != SatPath::kAvx2 || sat_avx2_available();
}

/// sat_contact on a given path (tests compare the paths bit for bit). `path` must be available.
template <class S>
[[nodiscard]] ContactT<S> sat_contact_on(SatPath path, const ObbT<S>& a, const ObbT<S>& b,
                                         SatOutput output = SatOutput::kWithPoint) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    if (path == SatPath::kAvx2) return sat_contact_simd(SatSimd::kAvx2, a, b, output);
    if (path == SatPath::kAvx512) return sat_contact_simd(SatSimd::kAvx512, a, b, output);
  }
  return path == SatPath::kScalar ? sat_contact_scalar(a, b, output) : sat_contact_sse2(a, b, output);
}
template <class S>
[[nodiscard]] bool sat_overlap_on(SatPath path, const ObbT<S>& a, const ObbT<S>& b) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    if (path == SatPath::kAvx2) return sat_overlap_simd(SatSimd::kAvx2, a, b);
    if (path == SatPath::kAvx512) return sat_overlap_simd(SatSimd::kAvx512, a, b);
  }
  return path == SatPath::kScalar ? sat_overlap_scalar(a, b) : sat_overlap_sse2(a, b);
}

}  // namespace detail

/// The instruction set sat_contact and sat_overlap use on this machine: "avx512", "avx2", "sse2" or
/// "scalar" (for reports; every path gives the same bits).
[[nodiscard]] inline const char* sat_simd_path() noexcept {
  switch (detail::sat_simd()) {
    case detail::SatSimd::kAvx512: return "avx512";
    case detail::SatSimd::kAvx2: return "avx2";
    case detail::SatSimd::kNone: break;
  }
  return ROBOSSIS_SAT_SSE2 ? "sse2" : "scalar";
}

/// Boolean overlap test with early exit after the face axes; touching counts as overlapping.
/// Same axes and epsilon as sat_contact, so sat_overlap(a, b) == sat_contact(a, b).colliding for every input.
/// Returns false for non-finite input and outside the range of kSatMaxMagnitude. Noexcept, no heap.
template <class S>
[[nodiscard]] bool sat_overlap(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return detail::sat_overlap_simd(detail::sat_simd(), a, b);
  } else {
    return detail::sat_overlap_sse2(a, b);
  }
}

/// Full SAT contact between boxes a and b (both expressed in the same frame): colliding flag, depth,
/// normal from a toward b, winning axis and (unless `output` is kDepthNormal) a contact point estimate.
/// Ties keep the lower axis index (as FCL). Noexcept, no heap, no loops over data: O(1).
/// For double on x86 with GCC/Clang it runs the AVX-512 or AVX2 build of the SIMD core when the CPU has
/// it (chosen once at run time; same bits as the SSE2 and scalar cores). A pair outside the range of
/// kSatMaxMagnitude gives kDegenerateInput (kNonFiniteInput for NaN / Inf), not colliding.
template <class S>
[[nodiscard]] ContactT<S> sat_contact(const ObbT<S>& a, const ObbT<S>& b,
                                      SatOutput output = SatOutput::kWithPoint) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return detail::sat_contact_simd(detail::sat_simd(), a, b, output);
  } else {
    return detail::sat_contact_sse2(a, b, output);
  }
}

/// Overlaps of all 15 axes (unit axes; +infinity for a skipped near-parallel edge pair), in the axis
/// numbering above. For diagnostics and cross-checks (e.g. emulating another library's axis choice).
template <class S>
void sat_axis_overlaps(const ObbT<S>& a, const ObbT<S>& b, S (&overlaps)[15]) noexcept {
  detail::SatCore<S> c;
  detail::sat_core<detail::SatCoreMode::kAll>(a, b, c);
  for (int k = 0; k < 6; ++k) overlaps[k] = c.face[k];
  for (int k = 0; k < 9; ++k) {
    const int slot = detail::kEdgeSlot[k];
    overlaps[6 + k] = c.el[slot] < S(detail::kParallelEdgeEpsilon2) ? std::numeric_limits<S>::infinity()
                                                                    : c.eo[slot] / std::sqrt(c.el[slot]);
  }
}

/// Unit direction of axis `axis` (0-14) in the boxes' frame, not oriented; zero for a skipped edge pair.
template <class S>
[[nodiscard]] Vector3<S> sat_axis_direction(const ObbT<S>& a, const ObbT<S>& b, int axis) noexcept {
  if (axis < 0 || axis >= 15) return Vector3<S>::Zero();
  if (axis < 3) return a.rotation.col(axis);
  if (axis < 6) return b.rotation.col(axis - 3);
  const int i = (axis - 6) / 3, j = (axis - 6) % 3;
  const Vector3<S> L = a.rotation.col(i).cross(b.rotation.col(j));
  const S l = L.norm();
  return l < S(kParallelEdgeEpsilon) ? Vector3<S>::Zero() : Vector3<S>(L / l);
}

}  // namespace robossis
