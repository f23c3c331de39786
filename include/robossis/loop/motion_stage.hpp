/// @file
/// Stage 2 of the haptic loop: motion. The mapper turns an accepted device sample into the robot target
/// X_FM (eq. 1-2, Algorithm 1 lines 10-16) and the IK gives its joint targets (line 17). A rejected sample
/// leaves the target and the joint targets where they are (the drives settle there); the first accepted
/// sample after rejected ones re-anchors the mapper instead of stepping it (no jump). A target without
/// IK keeps the last reachable joint targets (LoopStatus::kIkRefused). When the mapper's workspace guard
/// already solved the IK of the very target it returned, on the same leg geometry as this robot, that
/// solution is used instead of a second one (bit for bit the same). Noexcept, no heap on the tick.
#pragma once

#include <cstdint>

#include "robossis/core/pose.hpp"
#include "robossis/loop/haptic_snapshot.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis {

class MotionStage {
 public:
  /// `model` must outlive the stage; the mapper is copied. clutch_button: -1 for none.
  MotionStage(const RobossisModel& model, const TeleopMapper& mapper, int clutch_button)
      : model_(model), mapper_(mapper), clutch_button_(clutch_button) {
    follow_guard_model();
  }

  /// The IK of X on this robot (kept until the next tick or solve).
  const IkResult& solve(const Pose& X) noexcept {
    ik(model_, X.position, X.rotation, target_ik_);
    return target_ik_;
  }
  /// Anchor the mapper: the robot target becomes `robot` (joint targets q) and the device's increments
  /// are measured from `reading`. Throws InvalidArgument when the mapper refuses (see TeleopMapper::reset).
  void reset(const DeviceReading& reading, const Pose& robot, const Vector6d& q, MotionResult& out) {
    mapper_.reset(reading.X_DH.position, reading.X_DH.rotation, robot.position, robot.rotation);
    out.X_FM_command = robot;
    out.q_target = q;
  }
  /// Measure the next increment from this sample without moving the robot target.
  void reanchor(const DeviceReading& reading) noexcept {
    mapper_.reanchor(reading.X_DH.position, reading.X_DH.rotation);
  }

  /// `sample` is the sample gate's verdict: an accepted sample has passed is_valid_sample, so the mapper
  /// does not check it a second time.
  const MotionResult& tick(const SampleGateResult& sample, MotionResult& out) noexcept {
    out.motion_status = LoopStatus::kOk;
    if (!sample.sample_accepted) {  // hold: the target, joint targets and the last mapper output stay
      out.mapper.status = MapperStatus::kOk;
      out.mapper.linear_capped = out.mapper.angular_capped = false;
      return out;
    }
    const DeviceReading& r = sample.reading;
    if (sample.sample_recovered) {
      mapper_.reanchor(r.X_DH.position, r.X_DH.rotation);
      out.mapper = MapperOutput{};
      out.mapper.robot_position = mapper_.robot_position();
      out.mapper.robot_rotation = mapper_.robot_rotation();
      out.mapper.status = MapperStatus::kOk;
    } else {  // the gate accepted the sample: it passed is_valid_mapper_input
      mapper_.set_clutch(clutch_button_ >= 0 && r.button(clutch_button_));
      mapper_.step_checked_input(r.X_DH.position, r.X_DH.rotation, r.V_D, sample.device_dt, out.mapper);
    }
    out.clutched = mapper_.clutched();
    out.X_FM_command = {out.mapper.robot_position, out.mapper.robot_rotation};
    if (out.mapper.refused()) return out;
    const IkResult& target_ik = solve_target(out.X_FM_command);
    out.ik_status = target_ik.status;
    if (target_ik.ok()) {
      out.q_target = target_ik.q();
    } else {
      out.motion_status = LoopStatus::kIkRefused;
    }
    return out;
  }

  [[nodiscard]] TeleopMapper& mapper() noexcept { return mapper_; }
  [[nodiscard]] const TeleopMapper& mapper() const noexcept { return mapper_; }

 private:
  // The IK of the mapper's target: the guard's own when it solved this very target on this robot (read in
  // place, not copied), else solved here.
  const IkResult& solve_target(const Pose& X) noexcept {
    const bool guard_is_ours = guard_ik_is_ours();
    const IkResult* guard_ik = mapper_.last_target_ik();
    if (guard_ik != nullptr && guard_is_ours) return *guard_ik;
    return solve(X);
  }
  // Whether the guard's IK is this robot's, decided once per guard model (a new one bumps guard_version).
  bool guard_ik_is_ours() noexcept {
    if (mapper_.guard_version() != guard_version_) follow_guard_model();
    return guard_ik_is_ours_;
  }
  void follow_guard_model() noexcept {
    guard_version_ = mapper_.guard_version();
    guard_ik_is_ours_ = same_ik_geometry(mapper_.guard_model(), model_);
  }

  const RobossisModel& model_;
  TeleopMapper mapper_;
  int clutch_button_;
  IkResult target_ik_{};
  std::uint64_t guard_version_ = 0;
  bool guard_ik_is_ours_ = false;
};

}  // namespace robossis
