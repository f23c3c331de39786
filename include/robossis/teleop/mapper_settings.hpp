/// @file
/// The settings of TeleopMapper (teleop/mapper.hpp): velocity caps, motion and rotation scale, jump
/// threshold, mode, registration and axis locks, with the checks its setters run at the API boundary
/// (they throw InvalidArgument; the step itself never does).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "robossis/core/check.hpp"
#include "robossis/core/types.hpp"
#include "robossis/teleop/mapper_mode.hpp"

namespace robossis {

/// Bits of TeleopMapper::set_locks: components in the robot frame {F} that do not move.
enum AxisLock : std::uint8_t {
  kLockNone = 0,
  kLockX = 1u << 0,
  kLockY = 1u << 1,
  kLockZ = 1u << 2,
  kLockRotX = 1u << 3,  ///< so3: axis-angle component about x of {F}; paper: alpha
  kLockRotY = 1u << 4,  ///< beta
  kLockRotZ = 1u << 5,  ///< gamma
  kLockTranslation = kLockX | kLockY | kLockZ,
  kLockRotation = kLockRotX | kLockRotY | kLockRotZ,
};

/// Largest motion scale and rotation scale of TeleopMapper. A scale beyond it would turn sensor noise of the
/// device (micrometres) into robot jumps, and keeps scale * increment far from overflow.
inline constexpr double kTeleopMaxScale = 1e3;

/// Everything the mapping law reads besides the poses.
struct MapperSettings {
  double max_linear_velocity = 0.0;   ///< Max_v of eq. 2 [m/s] on the robot's speed (+inf: no cap)
  double max_angular_velocity = 0.0;  ///< Max_w [rad/s]
  double scale = 1.0;                 ///< motion scale of the translation
  double rotation_scale = 1.0;        ///< scale of the rotation increment
  double jump_speed = std::numeric_limits<double>::infinity();  ///< device speed [m/s] taken as a tracking jump
  MapperMode mode = MapperMode::kSo3;
  Matrix3d R_FD = Matrix3d::Identity();  ///< registration: v_F = R_FD v_D
  std::uint8_t locks = kLockNone;        ///< AxisLock bits
};

/// Caps > 0 and not NaN (+inf: no cap); throws InvalidArgument otherwise.
inline void validate_max_velocities(double max_linear_velocity, double max_angular_velocity) {
  ROBOSSIS_THROW_UNLESS(max_linear_velocity > 0 && !std::isnan(max_linear_velocity),
                        "max_linear_velocity = " << max_linear_velocity << " m/s; expected > 0 (inf: no cap)");
  ROBOSSIS_THROW_UNLESS(max_angular_velocity > 0 && !std::isnan(max_angular_velocity),
                        "max_angular_velocity = " << max_angular_velocity << " rad/s; expected > 0 (inf: no cap)");
}

/// A motion or rotation scale in (0, kTeleopMaxScale]; `name` is the setting's name in the message.
inline void validate_mapper_scale(double scale, const char* name) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(scale) && scale > 0 && scale <= kTeleopMaxScale,
                        name << " = " << scale << "; expected 0 < " << name << " <= " << kTeleopMaxScale);
}

/// A jump threshold > 0 and not NaN (+inf: off).
inline void validate_jump_threshold(double speed) {
  ROBOSSIS_THROW_UNLESS(speed > 0 && !std::isnan(speed),
                        "jump threshold = " << speed << " m/s; expected > 0 (inf: off)");
}

/// Zero the locked components of an increment in {F} (bits 0-2: linear, 3-5: angular).
inline void apply_locks(std::uint8_t locks, Vector3d& linear, Vector3d& angular) noexcept {
  for (int i = 0; i < 3; ++i) {
    if (locks & (1u << i)) linear[i] = 0.0;
    if (locks & (1u << (i + 3))) angular[i] = 0.0;
  }
}

}  // namespace robossis
