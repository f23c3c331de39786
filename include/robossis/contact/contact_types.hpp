/// @file
/// What the SAT contact solver (contact/sat.hpp) and its cores (contact/detail/) share: the axis numbering,
/// the result ContactT with its status, what to compute (SatOutput) and the three constants that fix the
/// results. A header of its own so that the public header and the cores need not include each other.
#pragma once

#include <cstdint>

#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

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

/// The 15 candidate axes, numbered as in FCL's boxBox2 so that results compare axis by axis:
/// 0-2 the face normals of a (a's local x, y, z), 3-5 those of b, 6 + 3 i + j the edge axis a_i x b_j.
inline constexpr int kSatAxisCount = 15;
inline constexpr int kSatFirstFaceAxisOfB = 3;
inline constexpr int kSatFirstEdgeAxis = 6;

/// The number of the edge axis a_i x b_j (i, j in 0-2).
[[nodiscard]] constexpr int sat_edge_axis(int i, int j) noexcept { return kSatFirstEdgeAxis + 3 * i + j; }

/// Which kind of feature the winning (or separating) axis belongs to.
enum class SatAxisKind : std::uint8_t {
  kNone,   ///< no axis (non-finite input)
  kFaceA,  ///< face normal of box a (axis 0-2)
  kFaceB,  ///< face normal of box b (axis 3-5)
  kEdge,   ///< edge-edge cross product a_i x b_j (axis 6-14)
};

[[nodiscard]] inline const char* to_string(SatAxisKind k) noexcept {
  switch (k) {
    case SatAxisKind::kNone: return "none";
    case SatAxisKind::kFaceA: return "face_a";
    case SatAxisKind::kFaceB: return "face_b";
    case SatAxisKind::kEdge: return "edge";
  }
  return "?";
}

[[nodiscard]] constexpr SatAxisKind sat_axis_kind(int axis) noexcept {
  return axis < 0                      ? SatAxisKind::kNone
         : axis < kSatFirstFaceAxisOfB ? SatAxisKind::kFaceA
         : axis < kSatFirstEdgeAxis    ? SatAxisKind::kFaceB
                                       : SatAxisKind::kEdge;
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
  S depth = S(0);                          ///< [m] minimum overlap over the unit axes; 0 when not colliding
  Vector3<S> normal = Vector3<S>::Zero();  ///< unit, from a's centre toward b's; zero when not colliding
  Vector3<S> point = Vector3<S>::Zero();   ///< contact point estimate (for torques); zero when not colliding
  S separation = S(0);                     ///< [m] when not colliding: the gap along the separating axis
                                           ///< found (a lower bound on the distance); 0 otherwise
  int axis = -1;                           ///< winning axis (colliding) or separating axis (not), see above
  ContactStatus status = ContactStatus::kOk;

  [[nodiscard]] SatAxisKind axis_kind() const noexcept { return sat_axis_kind(axis); }
};

using Contact = ContactT<double>;

/// What sat_contact computes besides the flag, depth, normal and axis.
enum class SatOutput : std::uint8_t {
  kWithPoint,    ///< also the contact point estimate (needed for torques); the default
  kDepthNormal,  ///< skip the contact point (point stays zero): depth and normal only
};

}  // namespace robossis
