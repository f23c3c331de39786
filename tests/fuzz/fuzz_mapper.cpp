// Fuzz target: teleoperation mapper steps from raw doubles. The first 4 doubles are the caps, the scale and
// the rotation scale, passed as they are (NaN, inf, negative, huge): the constructor and the setters either
// take them or throw InvalidArgument, and a mapper with refused values keeps its previous (default) ones.
// The sign of the 4th picks the mode. Then each step takes 8 doubles (device position, device rotation as a
// quaternion, dt). Checks on every step: the robot target stays finite and a rotation whatever the status
// (a step that cannot give one must say so in its status and hold); a refused or guarded step keeps the
// previous target; an accepted step moves the robot no faster than the caps (paper eq. 1-2: the increment
// is scaled to Max_v and Max_w) allow.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/teleop/mapper.hpp"

namespace {
// Runs a configuration call; only InvalidArgument may come out of it (anything else reaches libFuzzer as
// an uncaught exception, a crash). Returns whether the value was taken.
template <class F>
bool accepts(F&& f) {
  try {
    f();
    return true;
  } catch (const robossis::InvalidArgument&) {
    return false;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kHeader = 4, kStep = 8, kMaxSteps = 64;
  double v[kHeader + kStep * kMaxSteps] = {};
  std::memcpy(v, data, size < sizeof v ? size : sizeof v);
  const std::size_t steps = size <= kHeader * sizeof(double) ? 0 : (size / sizeof(double) - kHeader) / kStep;
  const robossis::MapperMode mode = std::signbit(v[3]) ? robossis::MapperMode::kSo3 : robossis::MapperMode::kPaper;
  std::optional<robossis::TeleopMapper> built;
  if (!accepts([&] { built.emplace(v[0], v[1], v[2], mode); })) {
    // Refused in the constructor: the same values through the setters of a default mapper, one by one.
    built.emplace(0.025, 0.3, 1.0, mode);
    const bool velocities = accepts([&] { built->set_max_velocities(v[0], v[1]); });
    const bool scale = accepts([&] { built->set_scale(v[2]); });
    if (velocities && scale) std::abort();  // the constructor refused what the setters take
    if (!velocities && (built->max_linear_velocity() != 0.025 || built->max_angular_velocity() != 0.3)) std::abort();
    if (!scale && built->scale() != 1.0) std::abort();
  }
  robossis::TeleopMapper& mapper = *built;
  const double before = mapper.rotation_scale();
  if (!accepts([&] { mapper.set_rotation_scale(std::abs(v[3])); }) && mapper.rotation_scale() != before) std::abort();
  const double max_v = mapper.max_linear_velocity();
  Eigen::Vector3d robot_p(0, 0, 0.25);
  Eigen::Matrix3d robot_R = Eigen::Matrix3d::Identity();
  mapper.reset(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), robot_p, robot_R);
  for (std::size_t k = 0; k < steps && k < kMaxSteps; ++k) {
    const double* s = v + kHeader + kStep * k;
    const Eigen::Vector3d p(s[0], s[1], s[2]);
    const Eigen::Quaterniond q(s[3], s[4], s[5], s[6]);
    const double n = q.norm();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (std::isfinite(n) && n > 1e-6 && n < 1e6) R = q.normalized().toRotationMatrix();
    else R << s[3], s[4], s[5], s[6], 0, 0, 0, 0, 1;  // junk: the mapper must refuse it, not propagate it
    const double dt = s[7];
    const robossis::MapperOutput out = mapper.step(p, R, dt);
    if (!out.robot_position.allFinite() || !robossis::is_rotation(out.robot_rotation, 1e-6)) std::abort();
    const double moved = (out.robot_position - robot_p).norm();
    if (out.refused() && moved != 0.0) std::abort();
    if (out.ok() && std::isfinite(dt) && dt > 0) {
      // Rounding of robot_p + increment is relative to the positions: a huge earlier dt may have carried
      // the target far out (e.g. 7e10 m, where one ulp is 1.5e-5 m), so allow a few ulps of them.
      const double ulps = 4.0 * std::numeric_limits<double>::epsilon() * (robot_p.norm() + out.robot_position.norm());
      if (moved > max_v * dt * (1 + 1e-9) + 1e-15 + ulps) std::abort();
    }
    robot_p = out.robot_position;
    robot_R = out.robot_rotation;
  }
  return 0;
}
