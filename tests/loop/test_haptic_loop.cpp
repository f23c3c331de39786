// HapticLoop: contact force and penetration against the stiffness prediction, zero force without contact,
// faults (stale, NaN, disconnect) zeroing the force within one tick while the robot holds (a disconnect
// latches and needs reenable(); the latch and the enable wait are covered in test_haptic_loop_safety.cpp),
// ideal-drive tracking, clutch from a button, and the recorder's tracking-error analysis.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "support/loop_fixture.hpp"
#include "robossis/session/session_recorder.hpp"
#include "support/random.hpp"

namespace {

using namespace robossis;
using robossis::test::fast_mapper;
using robossis::test::ideal_config;
using robossis::test::LoopSetup;

// Static equilibrium of hand spring and contact: the hand target is e (device) past the contact point, the
// robot moves s times the device, the device feels g k d. k_h (e - x) = g k d, d = s x  =>
// d = s k_h e / (k_h + g k s).
double predicted_depth(double s, double k_hand, double e, double g, double k) {
  return s * k_hand * e / (k_hand + g * k * s);
}

void check_push(DriveMode mode, double rel_tol) {
  const double s = 0.5, gap = 0.005, e = 0.010;
  HapticLoopConfig c;
  c.drive.mode = mode;
  SimulatedSigma7Options o;
  LoopSetup L(robossis::test::push_script(gap / s + e), fast_mapper(s), c, o);
  double max_depth = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const HapticSnapshot& snap = L.loop->tick(1e-3);
    ASSERT_EQ(snap.status, LoopStatus::kOk) << k;
    max_depth = std::max(max_depth, snap.max_depth);
    if (snap.contact_count > 0) {
      // The fragment is pushed back up the femur axis (+z of {F}), the hand back along +y of {D}.
      EXPECT_GT(snap.spring_F.force.z(), 0.0);
      EXPECT_LT(std::abs(snap.spring_F.force.x()) + std::abs(snap.spring_F.force.y()),
                1e-9 * snap.spring_F.force.norm());
      EXPECT_LT((snap.force_D_request - L.loop->mapper().to_device(snap.wrench_F.force)).norm(), 1e-12);
      EXPECT_GT(snap.command.force_D.y(), 0.0);
    }
  }
  const HapticSnapshot& last = L.loop->snapshot();
  const double d = predicted_depth(s, o.hand.stiffness, e, c.force_gain, c.penalty.stiffness);
  ASSERT_EQ(last.contact_count, 1);
  EXPECT_NEAR(last.max_depth, d, rel_tol * d);
  EXPECT_LE(max_depth, 1.25 * d);  // bounded during the approach too
  EXPECT_NEAR(last.command.force_D.norm(), c.penalty.stiffness * last.max_depth, 1e-6);
  EXPECT_LT(last.command.force_D.norm(), 12.0);
  EXPECT_FALSE(last.force_saturated);
}

TEST(HapticLoop, PushPenetrationMatchesTheStiffnessPredictionIdealDrive) { check_push(DriveMode::kIdeal, 1e-3); }
TEST(HapticLoop, PushPenetrationMatchesTheStiffnessPredictionDynamicDrive) { check_push(DriveMode::kDynamic, 1e-2); }

TEST(HapticLoop, StiffContactSaturatesTheDeviceForce) {
  HapticLoopConfig c = ideal_config();
  c.penalty.stiffness = 20000.0;  // device would need 10 N/mm
  SimulatedSigma7Options o;
  o.hand.stiffness = 2000.0;  // a firm grip, able to push harder than the device can render
  o.hand.damping = 40.0;
  LoopSetup L(robossis::test::push_script(0.04), fast_mapper(), c, o);
  const HapticSnapshot& s = L.run(3000);
  ASSERT_GT(s.contact_count, 0);
  EXPECT_TRUE(s.force_saturated);
  EXPECT_NEAR(s.command.force_D.norm(), 12.0, 1e-12);
  EXPECT_LT((s.command.force_D.normalized() - s.force_D_request.normalized()).norm(), 1e-12);
  EXPECT_GT(s.counters.force_saturated, 0u);
}

TEST(HapticLoop, NoContactGivesZeroForce) {
  HapticLoopConfig c = ideal_config();
  c.torque_gain = 1.0;  // the torque must be zero too, not merely unrendered
  LoopSetup L(std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.01, 0.0, 0.0), Matrix3d::Identity()}, 1.0),
              fast_mapper(), c);
  for (int k = 0; k < 1500; ++k) {
    const HapticSnapshot& s = L.loop->tick(1e-3);
    ASSERT_EQ(s.status, LoopStatus::kOk);
    EXPECT_EQ(s.contact_count, 0);
    EXPECT_EQ(s.command.force_D, Vector3d::Zero());
    EXPECT_EQ(s.command.torque_D, Vector3d::Zero());
    EXPECT_EQ(s.wrench_F.force, Vector3d::Zero());
  }
}

// The force comes back in contact after the recovery only without the enable wait (threshold 0): with it,
// the hand still pressing keeps the force at zero (test_haptic_loop_safety.cpp). The torque is rendered
// (gain 1) and the push is off-axis, so there is a torque to zero as well.
void check_fault_zeroes_force(SimulatedFault fault, LoopStatus expected) {
  HapticLoopConfig c = ideal_config();
  c.force_enable_threshold = 0.0;
  c.torque_gain = 1.0;
  LoopSetup L(robossis::test::offset_push_script(0.02), fast_mapper(), c);
  const HapticSnapshot& before = L.run(2500);
  ASSERT_GT(before.command.force_D.norm(), 0.5);
  ASSERT_GT(before.command.torque_D.norm(), 1e-3);
  ASSERT_GT(L.device->applied_torque().norm(), 1e-3);
  const Pose cmd = before.X_FM_command, achieved = before.X_FM;
  L.device->inject_fault(fault);
  // 15 ticks: a freeze shorter than the 20 ms stale_timeout does not latch (a disconnect latches at once).
  for (int k = 0; k < 15; ++k) {
    const HapticSnapshot& s = L.loop->tick(1e-3);
    EXPECT_EQ(s.status, expected);
    EXPECT_EQ(s.command.force_D, Vector3d::Zero()) << "tick " << k;  // zero from the first faulty tick
    EXPECT_EQ(s.command.torque_D, Vector3d::Zero()) << "tick " << k;
    EXPECT_EQ(s.X_FM_command.position, cmd.position);
    EXPECT_EQ(s.X_FM.position, achieved.position);  // the robot holds
    EXPECT_TRUE(s.X_FM.rotation.isApprox(achieved.rotation, 1e-15));
  }
  L.device->advance(1e-3);
  EXPECT_EQ(L.device->applied_force(), Vector3d::Zero());
  EXPECT_EQ(L.device->applied_torque(), Vector3d::Zero());
  // Recovery: re-anchored, no jump.
  L.device->clear_fault();
  if (fault == SimulatedFault::kDisconnect) {
    // Latched: the link being back changes nothing until reenable() (which also re-enables the device).
    const HapticSnapshot& held = L.loop->tick(1e-3);
    EXPECT_EQ(held.status, LoopStatus::kFaultLatched);
    EXPECT_EQ(held.latched_fault, LoopFault::kDisconnected);
    EXPECT_EQ(held.command.force_D, Vector3d::Zero());
    EXPECT_EQ(held.command.torque_D, Vector3d::Zero());
    L.loop->reenable();
  }
  const Vector3d anchor = L.loop->snapshot().reading.X_DH.position;
  const HapticSnapshot& s = L.loop->tick(1e-3);
  EXPECT_EQ(s.status, LoopStatus::kOk);
  // Automatic recovery: this tick re-anchors (no motion). After reenable(), which anchored at its own read,
  // it is one increment from there (scale 0.5), not the handle motion during the fault.
  const double step = fault == SimulatedFault::kDisconnect ? 0.5 * (s.reading.X_DH.position - anchor).norm() : 0.0;
  EXPECT_LE((s.X_FM_command.position - cmd.position).norm(), step + 1e-15);
  L.run(2000);
  EXPECT_GT(L.loop->snapshot().command.force_D.norm(), 0.5);  // forces back in contact
  EXPECT_GT(L.loop->snapshot().command.torque_D.norm(), 1e-3);
}

TEST(HapticLoop, TorqueGainRendersTheContactTorqueAboutTheRingCentre) {
  const double gain = 2.0;
  HapticLoopConfig c = ideal_config();
  c.torque_gain = gain;
  LoopSetup L(robossis::test::offset_push_script(0.02), fast_mapper(), c);
  // The steady push: the torque holds still from tick to tick (no alternation between contact points).
  L.run(2400);
  Vector3d prev = L.loop->snapshot().spring_F.torque;
  double max_change = 0.0;
  for (int k = 0; k < 99; ++k) {
    const Vector3d t = L.loop->tick(1e-3).spring_F.torque;
    max_change = std::max(max_change, (t - prev).norm());
    prev = t;
  }
  const HapticSnapshot& s = L.loop->tick(1e-3);
  EXPECT_LT(max_change, 1e-3 * s.spring_F.torque.norm());
  ASSERT_EQ(s.status, LoopStatus::kOk);
  ASSERT_EQ(s.contact_count, 1);
  ASSERT_FALSE(s.torque_saturated);
  ASSERT_FALSE(s.torque_slew_limited);
  ASSERT_EQ(s.force_ramp, 1.0);
  int hit = -1;
  for (int k = 0; k < s.pair_count; ++k)
    if (s.pairs[static_cast<std::size_t>(k)].colliding) hit = k;
  ASSERT_GE(hit, 0);
  // Lever arm: the single pair's spring force acts at its contact point, the torque is about the ring centre.
  const SnapshotPair& sp = s.pairs[static_cast<std::size_t>(hit)];
  const Vector3d lever = sp.point - s.X_FM.position;
  EXPECT_LT((s.spring_F.torque - lever.cross(s.spring_F.force)).norm(), 1e-12 * s.spring_F.force.norm());
  // The contact point against the centroid of the two boxes' intersection, by brute force over a grid.
  // The fragments meet on the +x side of the proximal shaft, but the ring centre sits over the distal
  // shaft's axis, 5 mm further along +x: the patch (x in [-9, 14] mm) is centred 2.5 mm on the -x side of it.
  const BoneModel& bones = L.scene.bones;
  const Obb& a = bones.proximal_F[static_cast<std::size_t>(sp.proximal)];
  const Obb b = bones.distal_M[static_cast<std::size_t>(sp.distal)].transformed(s.X_FM);
  const auto inside = [](const Obb& o, const Vector3d& p) {
    return ((o.rotation.transpose() * (p - o.center)).cwiseAbs() - o.half_extents).maxCoeff() <= 0.0;
  };
  Vector3d sum = Vector3d::Zero();
  int count = 0;
  const int n = 100;
  const Vector3d lo(-0.015, -0.015, 0.147), hi(0.020, 0.015, 0.153);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vector3d p = lo + (hi - lo).cwiseProduct(Vector3d(i + 0.5, j + 0.5, k + 0.5) / static_cast<double>(n));
        if (inside(a, p) && inside(b, p)) {
          sum += p;
          ++count;
        }
      }
  ASSERT_GT(count, 1000);
  const Vector3d centroid_lever = sum / static_cast<double>(count) - s.X_FM.position;
  EXPECT_NEAR(centroid_lever.x(), -0.0025, 0.5e-3);
  EXPECT_LT((lever - centroid_lever).head<2>().norm(), 0.5e-3);
  // So the force along +z of {F} turns the fragment about +y of {F}, with about 2.5 mm |F|.
  EXPECT_LT(lever.x(), -1e-3);
  EXPECT_GT(s.spring_F.torque.y(), 1e-3);
  EXPECT_NEAR(s.spring_F.torque.y(), -centroid_lever.x() * s.spring_F.force.z(), 0.5e-3 * s.spring_F.force.norm());
  // Device torque = gain R_FD^T tau_F (the registration here is Rx(90 deg): robot -y is device +z).
  const Matrix3d R_FD = robossis::test::test_registration();
  EXPECT_LT((s.command.torque_D - gain * R_FD.transpose() * s.wrench_F.torque).norm(), 1e-12);
  EXPECT_LT(s.command.torque_D.z(), -1e-3);  // +y of {F} is -z of {D}
  EXPECT_LT((L.device->applied_torque() - s.command.torque_D).norm(), 1e-15);
  // Gain 0 (the default, the paper's force-only rendering): the same contact, no torque.
  LoopSetup F(robossis::test::offset_push_script(0.02), fast_mapper(), ideal_config());
  const HapticSnapshot& f = F.run(2500);
  ASSERT_EQ(f.contact_count, 1);
  EXPECT_GT(f.wrench_F.torque.norm(), 1e-3);
  EXPECT_EQ(f.command.torque_D, Vector3d::Zero());
}

TEST(HapticLoop, FrozenDeviceGivesZeroForceWithinOneTickAndTheRobotHolds) {
  check_fault_zeroes_force(SimulatedFault::kFreeze, LoopStatus::kStaleData);
}
TEST(HapticLoop, NanDeviceGivesZeroForceWithinOneTickAndTheRobotHolds) {
  check_fault_zeroes_force(SimulatedFault::kNonFinite, LoopStatus::kNonFiniteData);
}
TEST(HapticLoop, DisconnectGivesZeroForceAndTheRobotHolds) {
  check_fault_zeroes_force(SimulatedFault::kDisconnect, LoopStatus::kFaultLatched);
}

TEST(HapticLoop, IdealDriveTracksTheMapperTarget) {
  Vector6d a, f, ph;
  a << 0.006, 0.003, 0.006, 0.15, 0.1, 0.12;  // device; robot gets half the translation
  f << 0.7, 1.1, 0.9, 0.5, 0.8, 0.6;
  ph.setZero();
  auto sine = std::make_shared<SineScript>(Pose{}, a, f, ph, 10.0);
  TeleopMapper m(1.0, 10.0, 0.5);
  robossis::test::Rng rng(21);
  const Matrix3d R_FD = robossis::test::uniform_rotation(rng);
  m.set_registration(R_FD);
  LoopSetup L(sine, m, ideal_config());
  // Where the robot must be, from the device readings alone: below the caps the mapping is
  // P = P0 + s R_FD (p - p0) and R = R_FD (R_D R_D0^T) R_FD^T R0 (the so3 increments compose).
  const Pose X0 = L.loop->snapshot().X_FM;
  const Pose D0 = L.loop->snapshot().reading.X_DH;
  double max_moved = 0.0, max_turned = 0.0;
  SessionRecorder rec(4000);
  for (int k = 0; k < 3000; ++k) {
    const HapticSnapshot& s = L.loop->tick(1e-3);
    ASSERT_EQ(s.status, LoopStatus::kOk);
    ASSERT_EQ(s.contact_count, 0);
    EXPECT_LT(s.tracking_translation, 1e-9);
    EXPECT_LT(s.tracking_rotation, 1e-9);
    const Vector3d P = X0.position + 0.5 * (R_FD * (s.reading.X_DH.position - D0.position));
    const Matrix3d R = R_FD * s.reading.X_DH.rotation * D0.rotation.transpose() * R_FD.transpose() * X0.rotation;
    ASSERT_LT((s.X_FM.position - P).norm(), 1e-9) << k;
    ASSERT_LT(Eigen::AngleAxisd(Matrix3d(s.X_FM.rotation * R.transpose())).angle(), 1e-9) << k;
    max_moved = std::max(max_moved, (s.X_FM.position - X0.position).norm());
    max_turned = std::max(max_turned, Eigen::AngleAxisd(Matrix3d(s.X_FM.rotation * X0.rotation.transpose())).angle());
    rec.record(s);
  }
  const TrackingErrorSummary e = rec.tracking_error();
  EXPECT_EQ(e.samples, 3000u);
  EXPECT_LT(e.max_translation_mm, 1e-6);
  EXPECT_LT(e.max_rotation_deg, 1e-6);
  // The robot really moved: the scaled device motion (amplitudes 3-6 mm at the robot), rotation included
  // (0.1-0.15 rad).
  EXPECT_EQ(L.loop->snapshot().counters.ticks, 3000u);
  EXPECT_GT(max_moved, 3e-3);
  EXPECT_GT(max_turned, 0.1);
}

TEST(HapticLoop, DynamicDriveTrackingErrorIsSmallAndTheRecorderAgrees) {
  Vector6d a, f, ph;
  a << 0.01, 0.01, 0.006, 0.1, 0.1, 0.1;
  f << 0.5, 0.5, 0.5, 0.5, 0.5, 0.5;
  ph << 0, 1, 2, 0, 1, 2;
  LoopSetup L(std::make_shared<SineScript>(Pose{}, a, f, ph, 10.0), fast_mapper());
  SessionRecorder rec(2000);
  double max_t = 0, sum2 = 0;
  for (int k = 0; k < 2000; ++k) {
    const HapticSnapshot& s = L.loop->tick(1e-3);
    rec.record(s);
    max_t = std::max(max_t, s.tracking_translation);
    sum2 += s.tracking_translation * s.tracking_translation;
  }
  const TrackingErrorSummary e = rec.tracking_error();
  EXPECT_NEAR(e.max_translation_mm, 1e3 * max_t, 1e-12);
  EXPECT_NEAR(e.rms_translation_mm, 1e3 * std::sqrt(sum2 / 2000), 1e-12);
  EXPECT_GT(e.max_translation_mm, 0.0);
  EXPECT_LT(e.max_translation_mm, 0.5);
  EXPECT_LT(e.max_rotation_deg, 0.5);
}

TEST(HapticLoop, ClutchButtonFreezesTheRobotWithoutJump) {
  std::vector<Waypoint> w;
  const Pose p0{}, up{Vector3d(0.0, 0.010, 0.0), Matrix3d::Identity()},
      up2{Vector3d(0.0, 0.005, 0.0), Matrix3d::Identity()};
  w.push_back({0.0, p0, 0u, 0.0});
  w.push_back({0.5, up, 0u, 0.0});
  w.push_back({1.0, p0, 1u, 0.0});  // clutched while the hand goes back down
  w.push_back({1.2, p0, 0u, 0.0});
  w.push_back({1.7, up2, 0u, 0.0});
  SimulatedSigma7Options o;
  o.hand_model = false;
  LoopSetup L(std::make_shared<WaypointScript>(w), fast_mapper(0.5), ideal_config(), o);
  Vector3d held = Vector3d::Constant(NAN);
  for (int k = 0; k < 2000; ++k) {
    const HapticSnapshot& s = L.loop->tick(1e-3);
    if (s.clutched) {
      if (!held.allFinite()) held = s.X_FM_command.position;
      EXPECT_EQ(s.X_FM_command.position, held);
    }
  }
  ASSERT_TRUE(held.allFinite());
  // The robot moved by s (10 mm + 5 mm) along +z of {F}; the clutched 10 mm back did not count.
  EXPECT_LT((L.loop->snapshot().X_FM_command.position - (L.scene.robot.home_position + Vector3d(0, 0, 0.0075))).norm(),
            1e-8);  // device FK/IK round trip
  EXPECT_GT(L.loop->snapshot().counters.clutched, 400u);
}

TEST(HapticLoop, InvalidDtIsRefused) {
  LoopSetup L(robossis::test::push_script(0.02), fast_mapper(), ideal_config());
  const Vector3d before = L.loop->snapshot().X_FM.position;
  for (double dt : {0.0, -1.0, std::nan("")}) {
    const HapticSnapshot& s = L.loop->tick(dt);
    EXPECT_EQ(s.status, LoopStatus::kInvalidDt);
    EXPECT_EQ(s.X_FM.position, before);
  }
}

TEST(HapticLoop, TimingJitterUsesTheDeviceClock) {
  // With jittered sample intervals the mapper's dt is the device's: below the caps the robot still follows
  // the scaled device motion exactly.
  SimulatedSigma7Options o;
  o.hand_model = false;
  LoopSetup L(std::make_shared<LineScript>(Pose{}, Pose{Vector3d(0.02, 0.0, 0.0), Matrix3d::Identity()}, 1.0),
              fast_mapper(0.5), ideal_config(), o);
  L.device->set_timing_jitter(0.5);
  const Vector3d p0 = L.loop->snapshot().X_FM_command.position;
  const Vector3d d0 = L.loop->snapshot().reading.X_DH.position;
  const HapticSnapshot& s = L.run(1500);
  EXPECT_LT((s.X_FM_command.position - p0 -
             0.5 * (robossis::test::test_registration() * (s.reading.X_DH.position - d0)))
                .norm(),
            1e-12);
  EXPECT_GT(std::abs(s.device_dt - 1e-3), 0.0);
}

}  // namespace

namespace {

using namespace robossis;

TEST(HapticLoop, ForceRisesAfterStartAndAfterRecovery) {
  HapticLoopConfig c;
  c.drive.mode = DriveMode::kIdeal;
  c.force_rise_time = 0.5;
  c.force_enable_threshold = 0.0;  // the rise alone (the wait is in test_haptic_loop_safety.cpp)
  TeleopMapper m(1.0, 10.0, 0.5);
  m.set_registration(robossis::test::test_registration());
  robossis::test::LoopSetup L(robossis::test::push_script(0.03, 0.05), m, c);  // into contact at once
  const HapticSnapshot& s = L.run(100);
  EXPECT_NEAR(s.force_ramp, 0.2, 1e-9);
  EXPECT_LT((s.command.force_D - 0.2 * s.force_D_request).norm(), 1e-12);
  L.run(500);
  EXPECT_EQ(L.loop->snapshot().force_ramp, 1.0);
  L.device->inject_fault(SimulatedFault::kFreeze);
  L.run(5);
  EXPECT_EQ(L.loop->snapshot().force_ramp, 0.0);
  L.device->clear_fault();
  L.run(51);  // re-anchor tick + 50 ms
  EXPECT_NEAR(L.loop->snapshot().force_ramp, 0.1, 1e-9);
}

TEST(HapticLoop, RenderedImpedanceAgainstTheDeviceLimits) {
  HapticLoopConfig c;  // k = 1000 N/m, c = 10 N s/m
  TeleopMapper m(1.0, 1.0, 0.5);
  const DeviceCapabilities caps = sigma7_capabilities();  // 4000 N/m and 30 N s/m at 4 kHz
  const RenderedImpedance r = rendered_impedance(c, m, caps, 1000.0);
  EXPECT_DOUBLE_EQ(r.stiffness, 500.0);
  EXPECT_DOUBLE_EQ(r.damping, 5.0);
  EXPECT_DOUBLE_EQ(r.stiffness_limit, 500.0);  // 0.5 x 4000 x (1000 / 4000)
  EXPECT_TRUE(r.ok());
  c.penalty.stiffness = 2000.0;
  EXPECT_FALSE(rendered_impedance(c, m, caps, 1000.0).ok());
  EXPECT_TRUE(rendered_impedance(c, m, caps, 4000.0).ok());
}

}  // namespace

namespace {

using namespace robossis;

TEST(HapticLoop, ReusingTheGuardIkGivesTheSameJointTargets) {
  HapticLoopConfig c;
  TeleopMapper plain(0.05, 0.5, 0.5);
  plain.set_registration(robossis::test::test_registration());
  TeleopMapper guarded = plain;
  guarded.set_workspace_guard(make_robossis_model<double>(), WorkspaceGuardMode::kBoundary);
  robossis::test::LoopSetup a(robossis::test::push_script(0.03), plain, c);
  robossis::test::LoopSetup b(robossis::test::push_script(0.03), guarded, c);
  for (int k = 0; k < 2000; ++k) {
    const HapticSnapshot& sa = a.loop->tick(1e-3);
    const HapticSnapshot& sb = b.loop->tick(1e-3);
    ASSERT_EQ(sa.q_target, sb.q_target) << k;
    ASSERT_EQ(sa.command.force_D, sb.command.force_D) << k;
  }
  EXPECT_GT(a.loop->snapshot().contact_count, 0);
}

}  // namespace
