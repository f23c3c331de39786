/// @file
/// sat_contact's result from the quantities a core computed (SatCore, or SatCoreSimd of the compiled
/// SIMD paths): the separating axis and gap, the refusal status, or the depth, normal and contact point.
/// Shared by every path, so the paths differ only in their cores. Not a public header.
#pragma once

#include <cmath>
#include <limits>

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_contact_point.hpp"
#include "robossis/contact/detail/sat_core.hpp"
#include "robossis/contact/obb.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

/// The status of a pair the core refused: kNonFiniteInput for NaN / Inf anywhere in the boxes, else
/// kDegenerateInput (finite but outside the range of kSatMaxMagnitude). Out of line: the rare path.
template <class S>
[[nodiscard]] ROBOSSIS_SAT_COLD ContactStatus sat_input_status(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  const bool finite = a.center.allFinite() && a.rotation.allFinite() && a.half_extents.allFinite() &&
                      b.center.allFinite() && b.rotation.allFinite() && b.half_extents.allFinite();
  return finite ? ContactStatus::kDegenerateInput : ContactStatus::kNonFiniteInput;
}

/// Fills `out` (default-constructed) for a pair the core did not find colliding: its first separating axis
/// and the gap along it, or (refused input) the status alone.
template <class S, class Core>
ROBOSSIS_SAT_INLINE void sat_report_separation(const ObbT<S>& a, const ObbT<S>& b, const Core& c,
                                               ContactT<S>& out) noexcept {
  if (c.state == Core::kNonFinite) {
    out.status = sat_input_status(a, b);
    return;
  }
  for (int k = 0; k < 6; ++k) {
    if (c.face_overlap(k) < S(0)) {
      out.axis = k;
      out.separation = -c.face_overlap(k);
      return;
    }
  }
  if (c.state == Core::kFaceSeparated) return;  // (not reached: a face overlap was negative)
  for (int k = 0; k < 9; ++k) {
    if (c.edge_overlap(k) < S(0) && c.edge_length2(k) >= S(kParallelEdgeEpsilon2)) {
      out.axis = kSatFirstEdgeAxis + k;
      out.separation = -c.edge_overlap(k) / std::sqrt(c.edge_length2(k));
      return;
    }
  }
}

/// Sets `point` to the contact point of a colliding pair, from the core's winner (axis, sign, |L|^2) and
/// depth: the face point of a face axis; for an edge axis the edges' crossing, blended toward the best
/// face's point when that face comes within kEdgePointBlend of the depth. Written in place rather than
/// returned: returning the vector measured about 3 % slower in the SIMD builds' with-point call.
template <class Math, class S, class Core>
ROBOSSIS_SAT_INLINE void sat_contact_point(const ObbT<S>& a, const ObbT<S>& b, const Core& c, S depth,
                                           Vector3<S>& point) noexcept {
  const int axis = c.axis;
  // Face point of face axis f < 6 with orientation sign sf (from a toward b) and overlap o.
  // Reference box a (axes 0-2): incident centre t, axes R. Reference box b (3-5): a's centre in b's axes
  // is -tb and a's axes are the columns of R^T; b's face that faces a has outward normal -sf * e_k.
  const auto face_contact_point = [&a, &b, &c](int f, S sf, S o) {
    const bool ref_a = f < 3;
    const S minus_tb[3] = {-c.offset_in_b()[0], -c.offset_in_b()[1], -c.offset_in_b()[2]};
    const S* ea = a.half_extents.data();
    const S* eb = b.half_extents.data();
    const ObbT<S>& ref = ref_a ? a : b;
    const Vector3<S> local = Math::face_point(ref_a ? c.offset_in_a() : minus_tb, c.R, ref_a ? 1 : 3, ref_a ? 3 : 1,
                                              ref_a ? ea : eb, ref_a ? eb : ea, ref_a ? f : f - 3, ref_a ? sf : -sf, o);
    return Vector3<S>(ref.center + ref.rotation * local);
  };
  if (axis < 6) {
    point = face_contact_point(axis, c.axis_sign, depth);
    return;
  }
  // The unit axis in a's axes (sat_edge_point works there): s L / |L| with L from R by table (R[9] = 0).
  S n_a[3];
  const S l = Math::sqrt(c.axis_length2);
  for (int m = 0; m < 3; ++m) {
    const int idx = kAxisIndex[axis][m];
    n_a[m] = c.axis_sign * (S(kAxisSign[axis][m]) * (idx == 9 ? S(0) : c.R[idx]) / l);
  }
  point = a.center + a.rotation * sat_edge_point<Math>(c.R, c.offset_in_a(), c.axis_length2, a.half_extents.data(),
                                                       b.half_extents.data(), (axis - 6) / 3, (axis - 6) % 3, n_a);
  // Where two faces press flat together, an edge axis a_i x b_j can equal a face normal (edges crossing in
  // the face plane) or undercut it by a hair once the faces tilt; the edges' crossing is then a corner of
  // the contact patch, not its middle, and the point would jump by the patch size whenever the argmin
  // passes between the edge and the face. So the point moves from the best face's estimate (edge overlap
  // equal to the face's) to the edge estimate (edge overlap kEdgePointBlend below it) linearly: continuous
  // through the change of winner.
  int f = 0;
  for (int k = 1; k < 6; ++k) f = c.face_overlap(k) < c.face_overlap(f) ? k : f;
  const S excess = c.face_overlap(f) - depth, band = S(kEdgePointBlend) * depth;
  if (excess < band) {
    const S w = excess > S(0) ? excess / band : S(0);
    const Vector3<S> pf =
        face_contact_point(f, sign_of(f < 3 ? c.offset_in_a()[f] : c.offset_in_b()[f - 3]), c.face_overlap(f));
    point = pf + w * (point - pf);
  }
}

/// sat_contact's result from a core computed by any path (Core = SatCore<S> or SatCoreSimd). Math: the
/// helpers of the path (SatPortableMath, or SatSse2Math in src/contact/).
template <class Math, class S, class Core>
[[nodiscard]] ROBOSSIS_SAT_INLINE ContactT<S> sat_contact_from_core(const ObbT<S>& a, const ObbT<S>& b, const Core& c,
                                                                    SatOutput output) noexcept {
  ContactT<S> out;
  if (c.state != Core::kColliding) {
    sat_report_separation(a, b, c, out);
    return out;
  }
  out.colliding = true;
  out.axis = c.axis;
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
  sat_contact_point<Math>(a, b, c, out.depth, out.point);
  if (!out.point.allFinite()) return degenerate();
  return out;
}

/// The 15 unit-axis overlaps of sat_axis_overlaps from a core run in mode kAll (+infinity for a skipped
/// near-parallel edge pair).
template <class S>
ROBOSSIS_SAT_INLINE void sat_axis_overlaps_from_core(const SatCore<S>& c, S (&overlaps)[kSatAxisCount]) noexcept {
  for (int k = 0; k < 6; ++k) overlaps[k] = c.face_overlaps[k];
  for (int k = 0; k < 9; ++k) {
    overlaps[kSatFirstEdgeAxis + k] = c.edge_length2(k) < S(kParallelEdgeEpsilon2)
                                          ? std::numeric_limits<S>::infinity()
                                          : c.edge_overlap(k) / std::sqrt(c.edge_length2(k));
  }
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
