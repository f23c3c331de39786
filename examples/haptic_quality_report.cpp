// Haptic quality report: prints the measured figures and exits non-zero if a bound is violated.
//  1. Sweeps: the distal fragment driven through contact at the velocity cap along 1000 seeded directions
//     (with a seeded constant rotation rate): max force change per tick against
//       sum over pairs in contact of k (v_max + w_max r_max) dt + c v_max (the damping step at onset),
//     on ticks where no pair changed its winning axis (an axis change moves the normal, and the force by
//     k d |n1 - n2|, which no Lipschitz bound covers; those ticks are counted and reported separately);
//     normal flips (sign or > 45 deg between consecutive ticks of a pair) with plain SAT and with coherence.
//  2. Energy: a cyclic push into the shaft contact through HapticLoop and the simulated sigma.7 (one tick
//     of delay); energy injected into the hand without and with the passivity controller.
//  3. Fault matrix through HapticLoop with SimulatedSigma7: each case ends with a finite force within the
//     device limit, no robot step larger than v_max dt, and the expected status. The faults start during the
//     push into contact; the jitter case (tick intervals uniform in (0, 10] ms, the device clock advanced by
//     the same intervals) runs from the start, so the motion into contact happens under jitter. A freeze
//     longer than stale_timeout and a disconnect latch the loop fault: the report prints the reason and the
//     ticks to latch against the timeout, checks that the latch holds (zero force) once the device is back
//     and that reenable() refuses while it is not, then recovers with reenable(): no robot step above
//     v_max dt, zero force while the hand still presses harder than force_enable_threshold (the enable
//     wait), then the force rise from that point as the hand eases off.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/contact/contact_coherence.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/scene/scene.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/loop/passivity_controller.hpp"
#include "robossis/loop/stability_guard.hpp"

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
  // One draw per statement: the order in which function arguments are evaluated is unspecified, so GCC and
  // clang would draw different sweeps from the same seed. The order below (last component first) keeps the
  // sweeps the GCC builds have always drawn.
  const auto gaussian_vector = [&g, &rng]() {
    Vector3d v;
    v.z() = g(rng);
    v.y() = g(rng);
    v.x() = g(rng);
    return v;
  };
  for (int s = 0; s < n_sweeps; ++s) {
    Vector3d dir = gaussian_vector();
    dir.z() = -std::abs(dir.z()) - 1.0;  // toward the proximal fragment, within ~60 deg of -z
    dir.normalize();
    const Vector3d axis = gaussian_vector().normalized();
    const Vector3d tilt_axis = gaussian_vector().normalized();
    const double tilt = 0.15 * u(rng);
    const Matrix3d R0 = Eigen::AngleAxisd(tilt, tilt_axis).toRotationMatrix();
    const double p0_y = 0.01 * u(rng);
    const double p0_x = 0.01 * u(rng);
    const Vector3d p0(p0_x, p0_y, top - bottom + 0.002);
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
        const double bound =
            data.contact_count * pp.stiffness * (v_max + w_max * r_max) * dt + pp.damping * v_max + 1e-9;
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
  std::printf(
      "1. Sweeps: %d directions x 2 modes, v_max = %.3f m/s, w_max = %.2f rad/s, dt = %.0f ms, k = %.0f N/m, c = %.0f "
      "N*s/m\n",
      n_sweeps, v_max, w_max, dt * 1e3, pp.stiffness, pp.damping);
  const char* names[2] = {"plain SAT (paper)", "coherent + guard "};
  for (int mode = 0; mode < 2; ++mode) {
    const SweepStats& st = stat[mode];
    std::printf(
        "   %s: ticks in contact %ld, max |dF|/tick (no axis change) %.4f N = %.3f x bound, axis-change ticks %ld "
        "(max |dF| %.4f N), normal flips %ld\n",
        names[mode], st.ticks_in_contact, st.max_df_smooth, st.max_ratio, st.switches, st.max_df_switch, st.flips);
    check(st.max_ratio <= 1.0, "force change per tick above k (v + w r) dt + c v");
  }
  check(stat[1].flips <= stat[0].flips, "coherence flips more than plain SAT");
  check(stat[1].switches <= stat[0].switches, "coherence switches axes more than plain SAT");
}

// 2. Energy into the hand through HapticLoop + SimulatedSigma7 (hand model on): the hand target goes down
// to 1 mm above the shaft contact, then cycles y = -A (1 - cos w t) into it (10 cycles at 2 Hz, up to 9 mm of
// target past the contact); scale 1, k = 1000 N/m, c = 0 (spring only: the delay is what makes it active).
// The force decided at tick n acts during the device step of tick n+1 (one tick of delay). Energy into the
// hand = sum over device steps of applied force . handle displacement, measured at the simulated device;
// reference without the controller: k/2 sum (Delta d)^2 - k d_end^2 / 2 (a spring sampled and held).
class CyclicPushScript final : public DeviceScript {
 public:
  CyclicPushScript(double touch, double amplitude, double hz, double approach)
      : touch_(touch), a_(amplitude), w_(2 * EIGEN_PI * hz), approach_(approach) {}
  void sample(double t, ScriptSample& out) const noexcept override {
    out = ScriptSample{};
    const double y = t < approach_ ? -touch_ * t / approach_ : -touch_ - a_ * (1 - std::cos(w_ * (t - approach_)));
    out.X_DH = Pose{Vector3d(0.0, y, 0.0), Matrix3d::Identity()};
  }
  [[nodiscard]] double duration() const noexcept override { return 1e9; }

 private:
  double touch_, a_, w_, approach_;
};

void energy(double dt) {
  const Scene scene = default_scene();
  double e_without = 0.0;
  for (int with_pc = 0; with_pc < 2; ++with_pc) {
    TeleopMapper mapper(1.0, 10.0, 1.0);
    mapper.set_registration(Eigen::AngleAxisd(EIGEN_PI / 2, Vector3d::UnitX()).toRotationMatrix());
    HapticLoopConfig cfg;
    cfg.drive.mode = DriveMode::kIdeal;
    cfg.penalty.damping = 0.0;
    cfg.passivity_control = with_pc != 0;
    SimulatedSigma7 sim(Sigma7Model{}, std::make_shared<CyclicPushScript>(0.004, 0.005, 2.0, 0.3));
    HapticLoop loop(scene, sim, mapper, cfg);
    loop.start();
    double e_hand = 0.0, e_max = 0.0, d_prev = 0.0, sum_dd2 = 0.0;
    long contact = 0;
    for (int n = 0; n < 5300; ++n) {
      const Vector3d p0 = sim.hand().X_DH.position;
      const HapticSnapshot& s = loop.tick(dt);
      e_hand += sim.applied_force().dot(sim.hand().X_DH.position - p0);
      e_max = std::max(e_max, e_hand);
      sum_dd2 += (s.max_depth - d_prev) * (s.max_depth - d_prev);
      d_prev = s.max_depth;
      contact += s.contact_count > 0;
    }
    const double k = cfg.penalty.stiffness, ref = 0.5 * k * sum_dd2 - 0.5 * k * d_prev * d_prev;
    const HapticSnapshot& s = loop.snapshot();
    std::printf(
        "2. Energy into the hand through HapticLoop, 10 cycles at 2 Hz into the shaft contact, k = %.0f N/m, c = 0, "
        "1 tick delay, %s passivity controller: %.3e J (max running %.3e J; sampled-spring closed form %.3e J; "
        "%ld contact ticks)\n",
        k, with_pc ? "with   " : "without", e_hand, e_max, ref, contact);
    if (with_pc) {
      std::printf("   controller: observed E %.3e J (= -energy into the hand), dissipated %.3e J, %llu damped ticks\n",
                  s.passivity_energy, s.passivity_dissipated,
                  static_cast<unsigned long long>(s.counters.passivity_damped));
      check(e_hand <= 1e-6, "passivity controller let more than 1 uJ into the hand");
      check(e_hand < 0.01 * e_without, "passivity controller did not remove 99 % of the injected energy");
      check(std::abs(s.passivity_energy + e_hand) <= 1e-12, "observer differs from the port energy");
    } else {
      e_without = e_hand;
      check(e_hand > 0.0, "the delayed wall was expected to be active (report construction)");
      check(std::abs(e_hand - ref) <= 0.01 * ref,
            "energy without the controller differs from the closed form by > 1 %");
    }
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
  const Scene scene = default_scene();
  const Sigma7Model sigma7{};
  const double v_max = 0.05, w_max = 1.0;
  TeleopMapper mapper(v_max, w_max, 0.5);
  mapper.set_registration(Eigen::AngleAxisd(EIGEN_PI / 2, Vector3d::UnitX()).toRotationMatrix());
  HapticLoopConfig cfg;
  cfg.drive.mode = DriveMode::kIdeal;
  SimulatedSigma7Options opt;
  const double dt = 1e-3;
  if (fc == Case::kJitter) opt.auto_advance = false;  // the loop advances the device clock by its jittered dt
  std::shared_ptr<DeviceScript> script;
  if (fc == Case::kIkUnreachable) {  // move the handle 70 mm sideways at scale 8: the robot target leaves the workspace
    mapper.set_scale(8.0);
    opt.hand_model = false;  // the handle follows the script exactly
    script = std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.07, 0.0, 0.0), Matrix3d::Identity()}, 5.0);
  } else {  // push the distal fragment into the proximal one (robot -z), hold, ease off, push in again
    const auto at = [](double y) { return Pose{Vector3d(0.0, y, 0.0), Matrix3d::Identity()}; };
    script = std::make_shared<WaypointScript>(std::vector<Waypoint>{{0.0, at(0.0), 0u, 0.0},
                                                                    {1.0, at(-0.03), 0u, 0.0},
                                                                    {1.2, at(-0.03), 0u, 0.0},
                                                                    {2.0, at(-0.012), 0u, 0.0},
                                                                    {2.6, at(-0.03), 0u, 0.0}});
  }
  SimulatedSigma7 sim(sigma7, script, opt);
  NanVelocityDevice dev(sim);
  HapticLoop loop(scene, dev, mapper, cfg);
  loop.start();
  const double max_force = sim.capabilities().max_force;
  // 0.7 s of good ticks: the faults hit during the push (contact from ~0.33 s, the script moves until 1 s).
  const int good_ticks = fc == Case::kIkUnreachable || fc == Case::kJitter ? 0 : 700;
  for (int k = 0; k < good_ticks; ++k) loop.tick(dt);
  const int contact_before = loop.snapshot().contact_count;
  switch (fc) {
    case Case::kFreeze: sim.inject_fault(SimulatedFault::kFreeze); break;
    case Case::kDisconnect: sim.inject_fault(SimulatedFault::kDisconnect); break;
    case Case::kNanPose: sim.inject_fault(SimulatedFault::kNonFinite); break;
    case Case::kNanVelocity: dev.corrupt = true; break;
    default: break;
  }
  double max_f = 0.0, max_step_ratio = 0.0;
  bool finite = true, seen = false, all_expected = true, robot_held = true;
  const bool latches = fc == Case::kFreeze || fc == Case::kDisconnect;
  int ticks_to_latch = -1;
  Vector3d p_prev = loop.snapshot().X_FM.position;
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> jitter_dt(1e-5, 0.010);
  long contact_moving = 0;
  double sim_time = 0.0;
  const int n = fc == Case::kIkUnreachable ? 12000 : fc == Case::kJitter ? 400 : 300;
  for (int k = 0; k < n; ++k) {
    double tick_dt = fc == Case::kDtZero ? 0.0 : fc == Case::kDt50ms ? 0.05 : dt;
    if (fc == Case::kJitter) {
      tick_dt = jitter_dt(rng);
      sim.advance(tick_dt);
      sim_time += tick_dt;
    }
    const HapticSnapshot& s = loop.tick(tick_dt);
    if (fc == Case::kJitter && s.contact_count > 0 && sim_time < 1.0) ++contact_moving;  // script still moving
    // What reached the device, and the snapshot says the same (also on the zero writes of kInvalidDt).
    const DeviceCommand& written = sim.last_command();
    const Vector3d& f = written.force_D;
    finite = finite && f.allFinite() && written.torque_D.allFinite();
    check(s.command.force_D == f, "snapshot command differs from what was written");
    max_f = std::max(max_f, f.norm());
    const double step = (s.X_FM.position - p_prev).norm();
    // the mapper caps by the device's sample interval (it equals the loop dt except under jitter)
    const double allowed = v_max * std::max({tick_dt, s.device_dt, 1e-3}) + 1e-9;
    max_step_ratio = std::max(max_step_ratio, step / allowed);
    p_prev = s.X_FM.position;
    seen = seen || s.status == expected;
    robot_held = robot_held && (s.status != LoopStatus::kIkRefused || step <= 1e-12);
    if (latches && ticks_to_latch < 0 && s.fault_latched) ticks_to_latch = k + 1;
    if (fc == Case::kFreeze) {  // stale until the timeout, then latched for good
      all_expected =
          all_expected && s.status == (ticks_to_latch < 0 ? LoopStatus::kStaleData : LoopStatus::kFaultLatched);
      continue;
    }
    if (fc != Case::kIkUnreachable && fc != Case::kJitter && fc != Case::kDt50ms)
      all_expected = all_expected && s.status == expected;
    if (fc == Case::kJitter || fc == Case::kDt50ms) all_expected = all_expected && (s.status == LoopStatus::kOk);
  }
  const HapticSnapshot& s = loop.snapshot();
  const bool zero_expected = fc == Case::kFreeze || fc == Case::kDisconnect || fc == Case::kNanPose ||
                             fc == Case::kNanVelocity || fc == Case::kDtZero;
  std::printf(
      "   %-15s contact before %d | status %-15s (expected %-15s) | max |F| %.3f N (limit %.0f) | final |F| %.3f N | "
      "max step / (v_max dt) %.3f\n",
      name, contact_before, to_string(s.status), to_string(expected), max_f, max_force,
      sim.last_command().force_D.norm(), max_step_ratio);
  if (fc == Case::kJitter) {
    std::printf("   %-15s %ld ticks in contact while the script still moved (device time %.3f s at the end)\n", "",
                contact_moving, sim_time);
    check(contact_moving > 10, "jitter case did not run during the motion into contact");
  }
  check(finite, "non-finite force");
  check(max_f <= max_force + 1e-9, "force above the device limit");
  check(max_step_ratio <= 1.0, "robot step above v_max dt");
  check(seen && all_expected, "wrong fault reason");
  check(robot_held, "robot moved on an IK-refused tick");
  if (zero_expected) check(sim.last_command().force_D.norm() == 0.0, "force not zero under the fault");
  if (!latches) return;

  // Latched: the reason, the ticks to latch against the timeout (the first tick past it), the latch holding
  // once the device is back, reenable() refusing while it is not, then the recovery.
  const LoopFault want = fc == Case::kFreeze ? LoopFault::kStale : LoopFault::kDisconnected;
  const int timeout_ticks = static_cast<int>(std::floor(cfg.stale_timeout / dt + 1e-9)) + 1;
  std::printf("   %-15s latched '%s' (device reason '%s') after %d tick(s)", "", to_string(s.latched_fault),
              to_string(s.latched_device_reason), ticks_to_latch);
  if (fc == Case::kFreeze) {
    std::printf(" = the first 1 ms tick past stale_timeout %.0f ms (expected %d)", cfg.stale_timeout * 1e3,
                timeout_ticks);
    check(ticks_to_latch == timeout_ticks, "stale latch not on the first tick past the timeout");
  } else {
    check(ticks_to_latch == 1, "disconnect did not latch in its first tick");
  }
  std::printf("\n");
  check(s.latched_fault == want, "wrong latched reason");
  std::string refused = "(accepted)";
  try {
    loop.reenable();
  } catch (const InvalidArgument& e) {
    refused = e.what();
  }
  check(refused.find(to_string(want)) != std::string::npos,
        "reenable() with the device still faulty did not refuse naming the reason");
  sim.clear_fault();
  bool held = true;
  double rec_step = 0.0;
  for (int k = 0; k < 50; ++k) {
    const HapticSnapshot& h = loop.tick(dt);
    held = held && h.status == LoopStatus::kFaultLatched && sim.last_command().force_D.norm() == 0.0;
    rec_step = std::max(rec_step, (h.X_FM.position - p_prev).norm() / (v_max * dt + 1e-9));
    p_prev = h.X_FM.position;
  }
  check(held, "the latch did not hold zero force once the device was back");
  loop.reenable();
  long waited = 0, bad_force = 0;
  int rise_tick = -1;
  double wait_request = 0.0;
  bool rec_ok = true;
  for (int k = 0; k < 1600; ++k) {  // until the hand has pushed in again (2.6 s of the script)
    const HapticSnapshot& r = loop.tick(dt);
    rec_ok = rec_ok && r.status == LoopStatus::kOk;
    const Vector3d& f = sim.last_command().force_D;
    if (r.force_waiting) {
      ++waited;
      wait_request = std::max(wait_request, r.force_D_request.norm());
      bad_force += f.norm() != 0.0;
    } else {
      if (rise_tick < 0) rise_tick = k + 1;
      bad_force += !r.force_slew_limited && (f - r.force_ramp * r.force_D_request).norm() > 1e-9;
    }
    rec_step = std::max(rec_step, (r.X_FM.position - p_prev).norm() / (v_max * dt + 1e-9));
    p_prev = r.X_FM.position;
  }
  const HapticSnapshot& e = loop.snapshot();
  std::printf("   %-15s reenable() while faulty refused: \"%s\"\n", "", refused.c_str());
  std::printf(
      "   %-15s after reenable(): wait %ld ticks (request up to %.2f N > threshold %.1f N), rise from tick %d, "
      "ramp %.2f at the end, final |F| %.3f N (request %.3f N), max step / (v_max dt) %.3f, reenables %llu\n",
      "", waited, wait_request, cfg.force_enable_threshold, rise_tick, e.force_ramp, sim.last_command().force_D.norm(),
      e.force_D_request.norm(), rec_step, static_cast<unsigned long long>(e.counters.reenables));
  check(rec_ok, "status not ok after reenable()");
  check(rec_step <= 1.0, "robot step above v_max dt after reenable()");
  check(bad_force == 0, "force after reenable() not zero while waiting or not ramp x request after");
  check(waited > 0, "the hand still pressed in: the enable wait was expected to hold the force");
  check(e.force_ramp == 1.0 && sim.last_command().force_D.norm() > 0.0, "the force did not come back after reenable()");
}

// The stability guard as HapticLoop runs it: at construction/start and again when the motion scale changes.
void loop_guard() {
  const Scene scene = default_scene();
  TeleopMapper mapper(0.05, 1.0, 0.5);
  SimulatedSigma7 sim(Sigma7Model{}, std::make_shared<LineScript>(Pose{}, Pose{}, 1.0));
  for (int a = 0; a < 2; ++a) {
    HapticLoopConfig cfg;
    cfg.stability.action = a == 0 ? StabilityAction::kWarn : StabilityAction::kClamp;
    HapticLoop loop(scene, sim, mapper, cfg);
    loop.start();
    const HapticSnapshot s0 = loop.tick(1e-3);
    (void)loop.set_motion_scale(1.0);
    const HapticSnapshot& s1 = loop.tick(1e-3);
    std::printf(
        "   HapticLoop guard (%s): s = 0.5 -> %s (margin %.2f N*s/m), s = 1 -> %s (margin %.2f N*s/m, hand k %.0f / "
        "%.0f N/m); "
        "k, c in use %.1f N/m, %.2f N*s/m; checks %llu, warnings %llu\n",
        to_string(cfg.stability.action), to_string(s0.stability.status), s0.stability.passivity_margin,
        to_string(s1.stability.status), s1.stability.passivity_margin, s1.stability.hand_stiffness,
        s1.stability.stiffness_limit, s1.penalty.stiffness, s1.penalty.damping,
        static_cast<unsigned long long>(s1.counters.stability_checks),
        static_cast<unsigned long long>(s1.counters.stability_warnings));
    check(s1.counters.stability_checks == 2, "the scale change did not re-run the guard");
    check(a == 0 ? s1.penalty.stiffness == cfg.penalty.stiffness : s1.stability_clamped,
          "guard action not applied as configured");
  }
}

}  // namespace

int main() {
  const Scene scene = default_scene();
  const BoneModel& m = scene.bones;
  const double dt = 1e-3;
  const TunnellingCheck tc = check_tunnelling(m, 0.05, 1000.0);
  std::printf("0. Tunnelling: v_max dt = %.3f mm vs smallest half extent %.1f mm (ratio %.4f): %s\n", tc.step * 1e3,
              tc.smallest_half_extent * 1e3, tc.ratio, tc.ok ? "ok" : "TUNNELLING RISK");
  check(tc.ok, "tunnelling");
  StabilityGuardInput si;
  si.motion_scale = 0.5;
  const StabilityGuardResult sr = check_stability(si);
  std::printf(
      "   Stability guard (paper k = 1000 N/m, c = 10 N*s/m, s = 0.5, 1 kHz, b estimated %.2f N*s/m): %s, passivity "
      "margin %.2f "
      "N*s/m, hand k %.0f / limit %.0f N/m, hand c %.1f / limit %.1f N*s/m -> k %.1f N/m, c %.2f N*s/m\n",
      sr.physical_damping, to_string(sr.status), sr.passivity_margin, sr.hand_stiffness, sr.stiffness_limit,
      sr.hand_damping, sr.damping_limit, sr.stiffness, sr.damping);
  sweeps(m, 1000, 0.05, 0.2, dt);
  energy(dt);
  loop_guard();
  std::printf("3. Fault matrix (HapticLoop + SimulatedSigma7, ideal drives, v_max = 0.05 m/s):\n");
  fault_case(Case::kFreeze, "freeze", LoopStatus::kFaultLatched);
  fault_case(Case::kDisconnect, "disconnect", LoopStatus::kFaultLatched);
  fault_case(Case::kNanPose, "NaN pose", LoopStatus::kNonFiniteData);
  fault_case(Case::kNanVelocity, "NaN velocity", LoopStatus::kNonFiniteData);
  fault_case(Case::kDtZero, "dt = 0", LoopStatus::kInvalidDt);
  fault_case(Case::kDt50ms, "dt = 50 ms", LoopStatus::kOk);
  fault_case(Case::kJitter, "jitter 0-10 ms", LoopStatus::kOk);
  fault_case(Case::kIkUnreachable, "IK unreachable", LoopStatus::kIkRefused);
  std::printf("%s (%d violation(s))\n", failures == 0 ? "ALL BOUNDS HOLD" : "FAILED", failures);
  return failures == 0 ? 0 : 1;
}
