// Haptic quality report (issue 8): prints the measured figures and exits non-zero if a bound is violated.
//  1. Sweeps: the distal fragment driven through contact at the velocity cap along 1000 seeded directions
//     (with a seeded constant rotation rate): max force change per tick against
//       sum over pairs in contact of k (v_max + w_max r_max) dt + c v_max (the damping step at onset),
//     on ticks where no pair changed its winning axis (an axis change moves the normal, and the force by
//     k d |n1 - n2|, which no Lipschitz bound covers; those ticks are counted and reported separately);
//     normal flips (sign or > 45 deg between consecutive ticks of a pair) with plain SAT and with coherence.
//  2. Energy: a cyclic push into the shaft contact with one tick of delay; energy injected into the hand
//     without and with the passivity controller.
//  3. Fault matrix through HapticLoop with SimulatedSigma7: each case ends with a finite force within the
//     device limit, no robot step larger than v_max dt, and the expected status.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include <Eigen/Geometry>

#include "robossis/contact/contact_coherence.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/sim/haptic_loop.hpp"
#include "robossis/sim/passivity_controller.hpp"
#include "robossis/sim/stability_guard.hpp"

using namespace robossis;

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  if (!ok) {
    std::printf("  BOUND VIOLATED: %s\n", what);
    ++failures;
  }
}

struct SweepStats {
  double max_df_smooth = 0.0, max_ratio = 0.0, max_df_switch = 0.0;
  long flips = 0, switches = 0, ticks_in_contact = 0;
};

void sweeps(const BoneModel& m, int n_sweeps, double v_max, double w_max, double dt) {
  const PenaltyParameters pp{};
  double r_max = 0.0;  // farthest box corner from the ring centre (rotation moves it at w r)
  for (const auto& o : m.distal_M) r_max = std::max(r_max, o.center.norm() + o.half_extents.norm());
  SweepStats stat[2];
  BoneContactData data(m);
  ContactCoherenceState cs(m);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double top = m.proximal_F[0].center.z() + m.proximal_F[0].half_extents.z();
  const double bottom = m.distal_M[0].center.z() - m.distal_M[0].half_extents.z();
  for (int s = 0; s < n_sweeps; ++s) {
    Vector3d dir(g(rng), g(rng), g(rng));
    dir.z() = -std::abs(dir.z()) - 1.0;  // toward the proximal fragment, within ~60 deg of -z
    dir.normalize();
    const Vector3d axis = Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Matrix3d R0 = Eigen::AngleAxisd(0.15 * u(rng), Vector3d(g(rng), g(rng), g(rng)).normalized()).toRotationMatrix();
    const Vector3d p0(0.01 * u(rng), 0.01 * u(rng), top - bottom + 0.002);
    for (int mode = 0; mode < 2; ++mode) {
      const ContactQualityOptions opt = mode == 0 ? ContactQualityOptions{} : ContactQualityOptions::coherent();
      cs.reset();
      const Twist V{v_max * dir, w_max * axis};
      Vector3d f_prev = Vector3d::Zero();
      std::vector<int> axis_prev(data.pairs.size(), -1);
      std::vector<Vector3d> n_prev(data.pairs.size(), Vector3d::Zero());
      for (int k = 0; k < 600; ++k) {
        const double t = k * dt;
        const Pose X{p0 + V.linear * t, Matrix3d(Eigen::AngleAxisd(w_max * t, axis).toRotationMatrix() * R0)};
        compute_bone_contact(m, pp, opt, X, V, data, cs);
        bool switched = false;
        for (std::size_t i = 0; i < data.pairs.size(); ++i) {
          const Contact& c = data.pairs[i].contact;
          if (c.colliding && axis_prev[i] >= 0) {
            if (c.axis != axis_prev[i]) switched = true;
            if (c.normal.dot(n_prev[i]) < std::cos(EIGEN_PI / 4)) ++stat[mode].flips;
          }
          axis_prev[i] = c.colliding ? c.axis : -1;
          n_prev[i] = c.normal;
        }
        const double df = (data.wrench_F.force - f_prev).norm();
        f_prev = data.wrench_F.force;
        if (data.contact_count > 0) ++stat[mode].ticks_in_contact;
        const double bound = data.contact_count * pp.stiffness * (v_max + w_max * r_max) * dt + pp.damping * v_max + 1e-9;
        if (switched) {
          ++stat[mode].switches;
          stat[mode].max_df_switch = std::max(stat[mode].max_df_switch, df);
        } else {
          stat[mode].max_df_smooth = std::max(stat[mode].max_df_smooth, df);
          stat[mode].max_ratio = std::max(stat[mode].max_ratio, df / bound);
        }
        if (data.max_depth > 0.006) break;  // through contact, 6 mm deep
      }
    }
  }
  std::printf("1. Sweeps: %d directions x 2 modes, v_max = %.3f m/s, w_max = %.2f rad/s, dt = %.0f ms, k = %.0f N/m, c = %.0f N*s/m\n",
              n_sweeps, v_max, w_max, dt * 1e3, pp.stiffness, pp.damping);
  const char* names[2] = {"plain SAT (paper)", "coherent + guard "};
  for (int mode = 0; mode < 2; ++mode) {
    const SweepStats& st = stat[mode];
    std::printf("   %s: ticks in contact %ld, max |dF|/tick (no axis change) %.4f N = %.3f x bound, axis-change ticks %ld "
                "(max |dF| %.4f N), normal flips %ld\n",
                names[mode], st.ticks_in_contact, st.max_df_smooth, st.max_ratio, st.switches, st.max_df_switch, st.flips);
    check(st.max_ratio <= 1.0, "force change per tick above k (v + w r) dt + c v");
  }
  check(stat[1].flips <= stat[0].flips, "coherence flips more than plain SAT");
  check(stat[1].switches <= stat[0].switches, "coherence switches axes more than plain SAT");
}

// 2. Cyclic push into the shaft end contact, force applied one tick late. The hand moves the fragment
// (scale 1) by z(t) = -A (1 - cos w t) from touching; the force on the hand is the contact force of the
// previous tick; energy into the hand = sum dt F . v.
void energy(const BoneModel& m, double dt) {
  const PenaltyParameters pp{};
  BoneContactData data(m);
  const double top = m.proximal_F[0].center.z() + m.proximal_F[0].half_extents.z();
  const double bottom = m.distal_M[0].center.z() - m.distal_M[0].half_extents.z();
  const double A = 0.003, w = 2 * EIGEN_PI * 2.0;
  for (int with_pc = 0; with_pc < 2; ++with_pc) {
    PassivityController pc;
    Vector3d f_delayed = Vector3d::Zero();
    Vector3d p_prev(0, 0, top - bottom);
    double e_hand = 0.0, e_max = 0.0;
    for (int n = 1; n <= 5000; ++n) {  // 10 cycles
      const Vector3d p(0, 0, top - bottom - A * (1 - std::cos(w * n * dt)));
      const Vector3d v = (p - p_prev) / dt;
      Vector3d f = f_delayed;  // force computed last tick (spring only: the delay is what makes it active)
      if (with_pc) f = pc.step(f, v, dt).force;
      e_hand += dt * f.dot(v);
      e_max = std::max(e_max, e_hand);
      compute_bone_contact(m, PenaltyParameters{pp.stiffness, 0.0, 0.0}, Pose{p, Matrix3d::Identity()},
                           Twist{v, Vector3d::Zero()}, data);
      f_delayed = data.wrench_F.force;
      p_prev = p;
    }
    std::printf("2. Energy into the hand, 10 cycles of a %.0f mm push at 2 Hz, 1 tick delay, k = %.0f N/m, %s passivity controller: "
                "%.3e J (max running %.3e J)\n",
                A * 1e3, pp.stiffness, with_pc ? "with   " : "without", e_hand, e_max);
    // Residual: energy observed while |v| < velocity_floor (near the turning points) is carried, not dissipated.
    if (with_pc) check(e_max <= 1e-6, "passivity controller let more than 1 uJ into the hand");
    else check(e_hand > 0.0, "the delayed wall was expected to be active (report construction)");
  }
}

// NaN velocity only: wraps a device and corrupts V_D.
class NanVelocityDevice final : public HapticDevice {
 public:
  explicit NanVelocityDevice(HapticDevice& d) : d_(d) {}
  bool corrupt = false;
  DeviceCapabilities capabilities() const override { return d_.capabilities(); }
  DeviceResult open() override { return d_.open(); }
  void close() override { d_.close(); }
  DeviceResult enable_forces(bool on) override { return d_.enable_forces(on); }
  DeviceResult read(DeviceReading& out) noexcept override {
    const DeviceResult r = d_.read(out);
    if (corrupt) out.V_D.linear.x() = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  DeviceResult write(const DeviceCommand& c) noexcept override { return d_.write(c); }
  DeviceState state() const noexcept override { return d_.state(); }
  FaultReason fault_reason() const noexcept override { return d_.fault_reason(); }

 private:
  HapticDevice& d_;
};

enum class Case { kFreeze, kDisconnect, kNanPose, kNanVelocity, kDtZero, kDt50ms, kJitter, kIkUnreachable };

void fault_case(Case fc, const char* name, LoopStatus expected) {
  const RobossisModel robot = make_robossis_model<double>();
  const Sigma7Model sigma7{};
  const double v_max = 0.05, w_max = 1.0;
  TeleopMapper mapper(v_max, w_max, 0.5);
  mapper.set_registration(Eigen::AngleAxisd(EIGEN_PI / 2, Vector3d::UnitX()).toRotationMatrix());
  HapticLoopConfig cfg;
  cfg.drive.mode = DriveMode::kIdeal;
  SimulatedSigma7Options opt;
  double dt = 1e-3;
  if (fc == Case::kJitter) {  // sample intervals uniform in [0, 10] ms
    opt.sample_period = 0.005;
    dt = 0.005;
  }
  std::shared_ptr<DeviceScript> script;
  if (fc == Case::kIkUnreachable) {  // move the handle 70 mm sideways at scale 8: the robot target leaves the workspace
    mapper.set_scale(8.0);
    opt.hand_model = false;  // the handle follows the script exactly
    script = std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.07, 0.0, 0.0), Matrix3d::Identity()}, 5.0);
  } else {  // push the distal fragment into the proximal one (robot -z)
    script = std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.0, -0.03, 0.0), Matrix3d::Identity()}, 1.0);
  }
  SimulatedSigma7 sim(sigma7, script, opt);
  NanVelocityDevice dev(sim);
  HapticLoop loop(robot, dev, mapper, cfg);
  loop.start();
  const double max_force = sim.capabilities().max_force;
  int good_ticks = fc == Case::kIkUnreachable ? 0 : 700;
  for (int k = 0; k < good_ticks; ++k) loop.tick(dt);
  const int contact_before = loop.snapshot().contact_count;
  switch (fc) {
    case Case::kFreeze: sim.inject_fault(SimulatedFault::kFreeze); break;
    case Case::kDisconnect: sim.inject_fault(SimulatedFault::kDisconnect); break;
    case Case::kNanPose: sim.inject_fault(SimulatedFault::kNonFinite); break;
    case Case::kNanVelocity: dev.corrupt = true; break;
    case Case::kJitter: sim.set_timing_jitter(1.0); break;
    default: break;
  }
  double max_f = 0.0, max_step_ratio = 0.0;
  bool finite = true, seen = false, all_expected = true, robot_held = true;
  Vector3d p_prev = loop.snapshot().X_FM.position;
  const int n = fc == Case::kIkUnreachable ? 12000 : 300;
  for (int k = 0; k < n; ++k) {
    const double tick_dt = fc == Case::kDtZero ? 0.0 : fc == Case::kDt50ms ? 0.05 : dt;
    const HapticSnapshot& s = loop.tick(tick_dt);
    // What reached the device (the snapshot's `command` is not refreshed by the zero writes of kInvalidDt).
    const DeviceCommand& written = sim.last_command();
    const Vector3d& f = written.force_D;
    finite = finite && f.allFinite() && written.torque_D.allFinite();
    max_f = std::max(max_f, f.norm());
    const double step = (s.X_FM.position - p_prev).norm();
    // the mapper caps by the device's sample interval (it equals the loop dt except under jitter)
    const double allowed = v_max * std::max({tick_dt, s.device_dt, 1e-3}) + 1e-9;
    max_step_ratio = std::max(max_step_ratio, step / allowed);
    p_prev = s.X_FM.position;
    seen = seen || s.status == expected;
    robot_held = robot_held && (s.status != LoopStatus::kIkRefused || step <= 1e-12);
    if (fc != Case::kIkUnreachable && fc != Case::kJitter && fc != Case::kDt50ms) all_expected = all_expected && s.status == expected;
    if (fc == Case::kJitter || fc == Case::kDt50ms) all_expected = all_expected && (s.status == LoopStatus::kOk);
  }
  const HapticSnapshot& s = loop.snapshot();
  const bool zero_expected = fc == Case::kFreeze || fc == Case::kDisconnect || fc == Case::kNanPose || fc == Case::kNanVelocity ||
                             fc == Case::kDtZero;
  std::printf("   %-15s contact before %d | status %-15s (expected %-15s) | max |F| %.3f N (limit %.0f) | final |F| %.3f N | "
              "max step / (v_max dt) %.3f\n",
              name, contact_before, to_string(s.status), to_string(expected), max_f, max_force, sim.last_command().force_D.norm(),
              max_step_ratio);
  check(finite, "non-finite force");
  check(max_f <= max_force + 1e-9, "force above the device limit");
  check(max_step_ratio <= 1.0, "robot step above v_max dt");
  check(seen && all_expected, "wrong fault reason");
  check(robot_held, "robot moved on an IK-refused tick");
  if (zero_expected) check(sim.last_command().force_D.norm() == 0.0, "force not zero under the fault");
}

}  // namespace

int main() {
  const RobossisModel robot = make_robossis_model<double>();
  const BoneModel& m = robot.bones;
  const double dt = 1e-3;
  const TunnellingCheck tc = check_tunnelling(m, 0.05, 1000.0);
  std::printf("0. Tunnelling: v_max dt = %.3f mm vs smallest half extent %.1f mm (ratio %.4f): %s\n", tc.step * 1e3,
              tc.smallest_half_extent * 1e3, tc.ratio, tc.ok ? "ok" : "TUNNELLING RISK");
  check(tc.ok, "tunnelling");
  StabilityGuardInput si;
  si.motion_scale = 0.5;
  const StabilityGuardResult sr = check_stability(si);
  std::printf("   Stability guard (paper k = 1000 N/m, c = 10 N*s/m, s = 0.5, 1 kHz, b estimated %.2f N*s/m): %s, passivity margin %.2f "
              "N*s/m, hand k %.0f / limit %.0f N/m, hand c %.1f / limit %.1f N*s/m -> k %.1f N/m, c %.2f N*s/m\n",
              sr.physical_damping, to_string(sr.status), sr.passivity_margin, sr.hand_stiffness, sr.stiffness_limit,
              sr.hand_damping, sr.damping_limit, sr.stiffness, sr.damping);
  sweeps(m, 1000, 0.05, 0.2, dt);
  energy(m, dt);
  std::printf("3. Fault matrix (HapticLoop + SimulatedSigma7, ideal drives, v_max = 0.05 m/s):\n");
  fault_case(Case::kFreeze, "freeze", LoopStatus::kStaleData);
  fault_case(Case::kDisconnect, "disconnect", LoopStatus::kDeviceError);
  fault_case(Case::kNanPose, "NaN pose", LoopStatus::kNonFiniteData);
  fault_case(Case::kNanVelocity, "NaN velocity", LoopStatus::kNonFiniteData);
  fault_case(Case::kDtZero, "dt = 0", LoopStatus::kInvalidDt);
  fault_case(Case::kDt50ms, "dt = 50 ms", LoopStatus::kOk);
  fault_case(Case::kJitter, "jitter 0-10 ms", LoopStatus::kOk);
  fault_case(Case::kIkUnreachable, "IK unreachable", LoopStatus::kIkRefused);
  std::printf("%s (%d violation(s))\n", failures == 0 ? "ALL BOUNDS HOLD" : "FAILED", failures);
  return failures == 0 ? 0 : 1;
}
