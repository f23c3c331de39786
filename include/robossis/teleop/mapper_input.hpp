/// @file
/// The device samples TeleopMapper can step from: a finite position, a rotation within the run-time
/// tolerance kPoseInputRotationTolerance and, when given, a finite twist. The mapper refuses any other
/// sample (MapperStatus::kInvalidInput); a caller that has already checked its sample with this function
/// (the haptic loop's sample gate does) may skip the mapper's second check. Noexcept, no heap.
#pragma once

#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/teleop/finite_entries.hpp"

namespace robossis {

/// `twist` may be null (no twist given).
[[nodiscard]] inline bool is_valid_mapper_input(const Vector3d& position, const Matrix3d& rotation,
                                                const Twist* twist) noexcept {
  return all_entries_finite(position) && is_rotation(rotation, kPoseInputRotationTolerance) &&
         (twist == nullptr || (all_entries_finite(twist->linear) && all_entries_finite(twist->angular)));
}

}  // namespace robossis
