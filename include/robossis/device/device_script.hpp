/// @file
/// Scripted hand motions for the simulated sigma.7 (device/simulated_sigma7.hpp): where the surgeon's hand
/// wants the handle at time t, in the device frame {D}. A line, a 6-DOF sine, a waypoint path with
/// minimum-jerk segments (the fracture-reduction script is one); the replay of a recorded CSV is in
/// device/csv_replay_script.hpp.
/// Construction allocates and throws InvalidArgument on bad input; sample() is noexcept and heap-free.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"

namespace robossis {

/// What the hand does at one instant.
struct ScriptSample {
  Pose X_DH;                   ///< desired handle pose in {D}
  double gripper_angle = 0.0;  ///< [rad]
  std::uint32_t buttons = 0;   ///< bit i = button i held
};

/// A hand motion: sample(t) for t >= 0 (times past duration() hold the last sample, times before 0 and a NaN
/// time hold the first one: sample() has no status, so it never returns a non-finite pose).
class DeviceScript {
 public:
  virtual ~DeviceScript() = default;
  virtual void sample(double t, ScriptSample& out) const noexcept = 0;
  [[nodiscard]] virtual double duration() const noexcept = 0;
};

/// Minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 on u in [0, 1] (zero velocity and acceleration at both ends).
/// A NaN u (a NaN sample time) gives 0: the script holds its start rather than returning a NaN pose.
[[nodiscard]] inline double min_jerk(double u) noexcept {
  u = u > 0.0 ? std::min(u, 1.0) : 0.0;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/// Pose a -> b: position along the segment, rotation along the geodesic, both with the blend s in [0, 1].
/// The position is (1 - s) a + s b, not a + s (b - a): b - a overflows for finite far-apart positions (a
/// replay CSV may hold any finite number) and 0 * inf would then give a NaN pose; this form also returns a
/// and b exactly at s = 0 and 1.
[[nodiscard]] inline Pose interpolate_pose(const Pose& a, const Pose& b, double s) noexcept {
  const Vector3d w = so3_log(Matrix3d(b.rotation * a.rotation.transpose()));
  return {(1.0 - s) * a.position + s * b.position, so3_exp(Vector3d(s * w)) * a.rotation};
}

/// Straight line from `start` to `end` in `duration` seconds (minimum jerk), then holds.
class LineScript final : public DeviceScript {
 public:
  LineScript(const Pose& start, const Pose& end, double duration) : start_(start), end_(end), duration_(duration) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(duration) && duration > 0,
                          "line duration = " << duration << " s; expected > 0");
    (void)Pose::checked(start.position, start.rotation, "line start");
    (void)Pose::checked(end.position, end.rotation, "line end");
    // sample() interpolates start + s (end - start): that difference must be finite for every sample to be.
    ROBOSSIS_THROW_UNLESS((end.position - start.position).allFinite(),
                          "line end - start = [" << (end.position - start.position).transpose()
                                                 << "] m overflows; expected finite positions closer than 1.8e308 m");
  }
  void sample(double t, ScriptSample& out) const noexcept override {
    out = ScriptSample{};
    out.X_DH = interpolate_pose(start_, end_, min_jerk(t / duration_));
  }
  [[nodiscard]] double duration() const noexcept override { return duration_; }

 private:
  Pose start_, end_;
  double duration_;
};

/// Bounds of SineScript, per axis: |a_i| <= kSineScriptMaxAmplitude [m or rad], peak rate 2 pi |f_i a_i| <=
/// kSineScriptMaxRate [m/s or rad/s], and the sine's argument 2 pi |f_i| duration + |phase_i| <=
/// kSineScriptMaxArgument [rad] (far beyond any hand motion; they keep every sample finite and accurate).
inline constexpr double kSineScriptMaxAmplitude = 10.0;
inline constexpr double kSineScriptMaxRate = 100.0;
inline constexpr double kSineScriptMaxArgument = 1e9;

/// 6-DOF sine about `centre`: p = p_c + a_lin (.) sin(2 pi f_lin t + phase), R = exp(a_ang (.) sin(...)) R_c,
/// per axis of {D}; amplitudes [m], [rad], frequencies [Hz], phases [rad]. Runs for `duration`; t is clamped
/// to [0, duration] (a NaN t samples t = 0).
class SineScript final : public DeviceScript {
 public:
  SineScript(const Pose& centre, const Vector6d& amplitude, const Vector6d& frequency_hz, const Vector6d& phase,
             double duration)
      : centre_(centre), amplitude_(amplitude), frequency_(frequency_hz), phase_(phase), duration_(duration) {
    ROBOSSIS_THROW_UNLESS(amplitude.allFinite() && frequency_hz.allFinite() && phase.allFinite(),
                          "sine amplitude/frequency/phase must be finite");
    ROBOSSIS_THROW_UNLESS(std::isfinite(duration) && duration > 0,
                          "sine duration = " << duration << " s; expected > 0");
    for (int i = 0; i < 6; ++i) {
      const double a = std::abs(amplitude[i]), f = std::abs(frequency_hz[i]);
      ROBOSSIS_THROW_UNLESS(a <= kSineScriptMaxAmplitude, "sine amplitude["
                                                              << i << "] = " << amplitude[i] << (i < 3 ? " m" : " rad")
                                                              << "; expected |a| <= " << kSineScriptMaxAmplitude);
      ROBOSSIS_THROW_UNLESS(2.0 * EIGEN_PI * f * a <= kSineScriptMaxRate,
                            "sine axis " << i << " peak rate 2 pi f a = " << 2.0 * EIGEN_PI * f * a
                                         << (i < 3 ? " m/s" : " rad/s") << " (amplitude " << amplitude[i]
                                         << ", frequency " << frequency_hz[i]
                                         << " Hz); expected <= " << kSineScriptMaxRate);
      ROBOSSIS_THROW_UNLESS(2.0 * EIGEN_PI * f * duration <= kSineScriptMaxArgument,
                            "sine frequency_hz[" << i << "] = " << frequency_hz[i] << " Hz over duration " << duration
                                                 << " s; expected 2 pi f duration <= " << kSineScriptMaxArgument
                                                 << " rad");
      ROBOSSIS_THROW_UNLESS(std::abs(phase[i]) <= kSineScriptMaxArgument,
                            "sine phase[" << i << "] = " << phase[i]
                                          << " rad; expected |phase| <= " << kSineScriptMaxArgument);
    }
    (void)Pose::checked(centre.position, centre.rotation, "sine centre");
  }
  void sample(double t, ScriptSample& out) const noexcept override {
    out = ScriptSample{};
    t = t > 0.0 ? std::min(t, duration_) : 0.0;
    Vector6d x;
    for (int i = 0; i < 6; ++i) x[i] = amplitude_[i] * std::sin(2.0 * EIGEN_PI * frequency_[i] * t + phase_[i]);
    out.X_DH.position = centre_.position + x.head<3>();
    out.X_DH.rotation = so3_exp(Vector3d(x.tail<3>())) * centre_.rotation;
  }
  [[nodiscard]] double duration() const noexcept override { return duration_; }

 private:
  Pose centre_;
  Vector6d amplitude_, frequency_, phase_;
  double duration_;
};

/// Largest |gripper angle| a script may ask for [rad]: the grasp model's chord 2 L_g sin(q / 2) is monotonic
/// only up to pi.
inline constexpr double kScriptMaxGripperAngle = EIGEN_PI;

/// One waypoint: reach `pose` at `time` (minimum-jerk from the previous one); `buttons` and `gripper_angle`
/// hold from the previous waypoint's time until this one's.
struct Waypoint {
  double time = 0.0;
  Pose pose;
  std::uint32_t buttons = 0;
  double gripper_angle = 0.0;
};

/// Piecewise minimum-jerk path through waypoints (strictly increasing times, the first at t >= 0).
class WaypointScript : public DeviceScript {
 public:
  explicit WaypointScript(std::vector<Waypoint> waypoints) : wp_(std::move(waypoints)) {
    ROBOSSIS_THROW_UNLESS(!wp_.empty(), "waypoint script: 0 waypoints; expected >= 1");
    for (std::size_t i = 0; i < wp_.size(); ++i) {
      ROBOSSIS_THROW_UNLESS(std::isfinite(wp_[i].time) && wp_[i].time >= 0 && (i == 0 || wp_[i].time > wp_[i - 1].time),
                            "waypoint " << i << " time = " << wp_[i].time
                                        << " s; expected finite, >= 0 and after the previous waypoint");
      (void)Pose::checked(wp_[i].pose.position, wp_[i].pose.rotation, "waypoint " + std::to_string(i));
      // sample() interpolates between neighbours through their difference: it must be finite.
      ROBOSSIS_THROW_UNLESS(i == 0 || (wp_[i].pose.position - wp_[i - 1].pose.position).allFinite(),
                            "waypoint " << i << " - waypoint " << i - 1 << " = ["
                                        << (wp_[i].pose.position - wp_[i - 1].pose.position).transpose()
                                        << "] m overflows; expected finite positions closer than 1.8e308 m");
      ROBOSSIS_THROW_UNLESS(std::abs(wp_[i].gripper_angle) <= kScriptMaxGripperAngle,
                            "waypoint " << i << " gripper_angle = " << wp_[i].gripper_angle
                                        << " rad; expected |angle| <= " << kScriptMaxGripperAngle);
    }
  }
  void sample(double t, ScriptSample& out) const noexcept override {
    out = ScriptSample{};
    if (!(t > wp_.front().time)) {  // also a NaN t: hold the first waypoint
      out.X_DH = wp_.front().pose;
      out.buttons = wp_.front().buttons;
      out.gripper_angle = wp_.front().gripper_angle;
      return;
    }
    const auto it = std::upper_bound(wp_.begin(), wp_.end(), t, [](double x, const Waypoint& w) { return x < w.time; });
    if (it == wp_.end()) {
      out.X_DH = wp_.back().pose;
      out.buttons = wp_.back().buttons;
      out.gripper_angle = wp_.back().gripper_angle;
      return;
    }
    const Waypoint& b = *it;
    const Waypoint& a = *(it - 1);
    out.X_DH = interpolate_pose(a.pose, b.pose, min_jerk((t - a.time) / (b.time - a.time)));
    out.buttons = b.buttons;
    out.gripper_angle = b.gripper_angle;
  }
  [[nodiscard]] double duration() const noexcept override { return wp_.back().time; }
  [[nodiscard]] const std::vector<Waypoint>& waypoints() const noexcept { return wp_; }

 private:
  std::vector<Waypoint> wp_;
};

/// The fracture-reduction manoeuvre in device coordinates (the surgeon's hand, before scale and
/// registration): hold, pull traction along the femur axis, derotate about it, correct the lateral offset,
/// push the fragments together past contact and press, then back off. Distances are device motion [m].
struct FractureReductionParameters {
  Vector3d femur_axis_D = Vector3d::UnitZ();  ///< femur axis (distal direction) in {D}, unit
  Vector3d lateral_D = Vector3d::UnitX();     ///< direction of the lateral correction in {D}, unit
  double traction = 0.024;                    ///< pull along +axis [m]
  double derotation = 0.14;                   ///< rotation about +axis [rad]
  double lateral = -0.004;                    ///< lateral correction [m]
  double push = 0.060;                        ///< push along -axis from the traction position [m]
  double back_off = 0.030;                    ///< release along +axis at the end [m]
  double hold = 0.3, traction_time = 1.2, derotation_time = 1.2, lateral_time = 0.6, push_time = 1.4, press_time = 1.0,
         back_off_time = 0.6;  ///< phase durations [s]
  Pose start;                  ///< hand pose at t = 0
};

/// Builds the fracture-reduction waypoint path.
[[nodiscard]] inline std::shared_ptr<WaypointScript> fracture_reduction_script(
    const FractureReductionParameters& p = {}) {
  ROBOSSIS_THROW_UNLESS(std::abs(p.femur_axis_D.norm() - 1.0) < kUnitVectorTolerance,
                        "femur_axis_D must be a unit vector");
  ROBOSSIS_THROW_UNLESS(std::abs(p.lateral_D.norm() - 1.0) < kUnitVectorTolerance, "lateral_D must be a unit vector");
  // The lateral correction must leave the femur axis: a direction along it would double the traction.
  ROBOSSIS_THROW_UNLESS(p.femur_axis_D.cross(p.lateral_D).norm() >= kParallelSineTolerance,
                        "lateral_D = [" << p.lateral_D.transpose() << "] is parallel to femur_axis_D = ["
                                        << p.femur_axis_D.transpose()
                                        << "]; expected a direction across the femur axis");
  std::vector<Waypoint> w;
  double t = 0.0;
  Pose x = p.start;
  w.push_back({t, x, 0u, 0.0});
  t += p.hold;
  w.push_back({t, x, 0u, 0.0});
  x.position += p.traction * p.femur_axis_D;
  t += p.traction_time;
  w.push_back({t, x, 0u, 0.0});
  x.rotation = Eigen::AngleAxisd(p.derotation, p.femur_axis_D).toRotationMatrix() * x.rotation;
  t += p.derotation_time;
  w.push_back({t, x, 0u, 0.0});
  x.position += p.lateral * p.lateral_D;
  t += p.lateral_time;
  w.push_back({t, x, 0u, 0.0});
  x.position -= p.push * p.femur_axis_D;
  t += p.push_time;
  w.push_back({t, x, 0u, 0.0});
  t += p.press_time;
  w.push_back({t, x, 0u, 0.0});
  x.position += p.back_off * p.femur_axis_D;
  t += p.back_off_time;
  w.push_back({t, x, 0u, 0.0});
  return std::make_shared<WaypointScript>(std::move(w));
}

}  // namespace robossis
