// Fuzz target: SAT contact from raw doubles. Two boxes from 30 doubles (centre, rotation as a quaternion
// that is normalised when finite and non-zero, else the raw 3x3 entries, half extents). Checks: never a
// NaN/Inf in depth, normal or point; non-finite input gives kNonFiniteInput; colliding results have
// depth >= 0 and (for proper rotations and sane sizes) a unit normal; then sat_overlap also agrees with
// sat_contact (junk matrices may overflow in the full contact and report kDegenerateInput instead).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <Eigen/Geometry>

#include "robossis/contact/sat.hpp"

namespace {
robossis::Obb box_from(const double* v) {
  robossis::Obb b;
  b.center = Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double n = q.norm();
  if (std::isfinite(n) && n > 1e-6 && n < 1e6) {
    b.rotation = q.normalized().toRotationMatrix();
  } else {
    b.rotation << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];  // junk rotation: any output finite
  }
  b.half_extents = Eigen::Vector3d(std::abs(v[12]), std::abs(v[13]), std::abs(v[14]));
  return b;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  double v[30] = {};
  std::memcpy(v, data, size < sizeof v ? size : sizeof v);
  const robossis::Obb a = box_from(v), b = box_from(v + 15);
  const robossis::Contact c = robossis::sat_contact(a, b);
  if (!std::isfinite(c.depth) || !c.normal.allFinite() || !c.point.allFinite()) std::abort();
  const bool finite_input = a.center.allFinite() && a.rotation.allFinite() && a.half_extents.allFinite() &&
                            b.center.allFinite() && b.rotation.allFinite() && b.half_extents.allFinite();
  if (!finite_input) {
    if (c.status != robossis::ContactStatus::kNonFiniteInput || c.colliding) std::abort();
    return 0;
  }
  // Proper rotations and magnitudes far from the double range must give a regular result; beyond that
  // (squares of 1e160 overflow) kDegenerateInput is the documented answer.
  const auto sane = [](const robossis::Obb& o) {
    return o.center.cwiseAbs().maxCoeff() < 1e50 && o.half_extents.maxCoeff() < 1e50;
  };
  const bool proper = robossis::is_rotation(a.rotation) && robossis::is_rotation(b.rotation) && sane(a) && sane(b);
  if (c.status == robossis::ContactStatus::kDegenerateInput && (proper || c.colliding)) std::abort();
  if (c.colliding) {
    if (c.depth < 0) std::abort();
    if (proper && std::abs(c.normal.norm() - 1.0) > 1e-9) std::abort();
  }
  if (proper && robossis::sat_overlap(a, b) != c.colliding) std::abort();
  return 0;
}
