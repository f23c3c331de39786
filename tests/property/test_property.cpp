/// Property tests over every public entry point on generated hostile input: finite normal values, 0, -0,
/// denormals, 1e-300, 1e300, 1e308, DBL_MAX, NaN, +-Inf and values just outside the documented limits;
/// vectors and rotations valid, scaled, NaN-filled or not orthonormal. The promise checked: no exception on
/// a noexcept path (a throw there terminates the program), throwing entry points throw only
/// robossis::InvalidArgument, and a success status never comes with a non-finite or out-of-limit output.
/// ROBOSSIS_PROPERTY_CASES sets the cases per entry point (default 20000); the seed is fixed, so a failure
/// repeats. The references are the documented contracts (limits, unit norms, is_rotation on the output).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/contact/sat_batch.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/imaging/carm.hpp"
#include "robossis/imaging/fluoroscopy_render.hpp"
#include "robossis/imaging/xray_scene.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/jacobian.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/robot/statics.hpp"
#include "robossis/robot/workspace.hpp"
#include "robossis/sigma7/delta_fk.hpp"
#include "robossis/sigma7/delta_ik.hpp"
#include "robossis/sigma7/device_state.hpp"
#include "robossis/sigma7/model.hpp"
#include "robossis/sigma7/wrist.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/teleop/mapper.hpp"
#include "support/random.hpp"

namespace {

using namespace robossis;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();

std::size_t property_cases() {
  if (const char* s = std::getenv("ROBOSSIS_PROPERTY_CASES")) {
    const long long n = std::atoll(s);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return 20000;
}

/// Seeded source of hostile values. About half of the draws are ordinary (near a nominal value), the rest
/// come from the special pool, so both the success paths and the refusals are exercised.
class Hostile {
 public:
  explicit Hostile(std::uint64_t seed) : rng_(seed) {}

  double special() {
    static constexpr double kPool[] = {0.0,
                                       -0.0,
                                       std::numeric_limits<double>::denorm_min(),
                                       -std::numeric_limits<double>::denorm_min(),
                                       std::numeric_limits<double>::min() / 8,  // a denormal
                                       1e-300,
                                       -1e-300,
                                       1e300,
                                       -1e300,
                                       1e308,
                                       -1e308,
                                       kMax,
                                       -kMax,
                                       1.3e154,  // squares overflow
                                       kNan,
                                       kInf,
                                       -kInf,
                                       1e15,
                                       -1e15,
                                       1e100,
                                       1e101};
    return kPool[index(sizeof(kPool) / sizeof(kPool[0]))];
  }
  /// nominal + spread * U(-1, 1) half of the time, else a special value; `lo`, `hi` (a documented range)
  /// add values just outside it.
  double around(double nominal, double spread, double lo = kNan, double hi = kNan) {
    const int k = clean_ ? 0 : static_cast<int>(index(8));
    if (k < 4) return nominal + spread * test::uniform(rng_, -1.0, 1.0);
    if (k == 4 && std::isfinite(lo)) return std::nextafter(lo, -kInf) - 1e-9 * std::abs(lo);
    if (k == 5 && std::isfinite(hi)) return std::nextafter(hi, kInf) + 1e-9 * std::abs(hi);
    return special();
  }
  Vector3d vector(const Vector3d& nominal, double spread) {
    switch (clean_ ? 5 : index(6)) {
      case 0: return Vector3d::Constant(special());
      case 1: {
        Vector3d v = nominal + test::uniform_vector(rng_, -spread, spread);
        v[static_cast<int>(index(3))] = special();
        return v;
      }
      case 2: return Vector3d(special(), special(), special());
      default: return nominal + test::uniform_vector(rng_, -spread, spread);
    }
  }
  /// Valid (half of the time), scaled, NaN-filled, one entry hostile, or a random non-orthonormal matrix.
  /// The valid ones are uniform, or within `angle` rad of `base` when angle > 0.
  Matrix3d rotation(double angle = 0, const Matrix3d& base = Matrix3d::Identity()) {
    const Matrix3d R = angle > 0 ? Matrix3d(so3_exp(Vector3d(test::uniform_vector(rng_, -angle, angle))) * base)
                                 : test::uniform_rotation(rng_);
    switch (clean_ ? 9 : index(10)) {
      case 0: return R * (1 + 1e-7 * test::uniform(rng_, -1, 1));
      case 1: return R * special();
      case 2: return Matrix3d::Constant(kNan);
      case 3: {
        Matrix3d M = R;
        M(static_cast<int>(index(3)), static_cast<int>(index(3))) = special();
        return M;
      }
      case 4: return Matrix3d::Random();
      default: return R;
    }
  }
  Vector6d vector6(double spread) {
    Vector6d v;
    v << vector(Vector3d::Zero(), spread), vector(Vector3d::Zero(), spread);
    return v;
  }
  /// Start a case: half of the cases draw only ordinary values, so that every success path is reached.
  void next_case() { clean_ = index(2) == 0; }
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  test::Rng& rng() { return rng_; }

 private:
  test::Rng rng_;
  bool clean_ = false;
};

/// Cases, successes, refusals (a failure status or InvalidArgument) and violations of one entry point.
struct Tally {
  explicit Tally(std::string entry_point) : name(std::move(entry_point)) {}
  Tally(const Tally&) = delete;
  Tally& operator=(const Tally&) = delete;

  std::string name;
  std::size_t cases = 0, ok = 0, refused = 0, violations = 0;
  std::string first;

  void violation(const std::string& what) {
    if (violations++ == 0) first = what;
  }
  void check(bool good, const std::string& what) {
    if (!good) violation(what);
  }
  ~Tally() {
    std::cout << "[property] " << name << ": cases " << cases << ", ok " << ok << ", refused " << refused
              << ", violations " << violations << "\n";
    EXPECT_EQ(violations, 0u) << name << ": first violation: " << first;
  }
};

/// Run `f` and classify what it throws: InvalidArgument is a refusal, anything else a violation.
template <class F>
bool throws_only_invalid_argument(Tally& t, F&& f) {
  try {
    f();
    return true;
  } catch (const InvalidArgument&) {
    ++t.refused;
  } catch (const std::exception& e) {
    t.violation(std::string("threw a non-InvalidArgument exception: ") + e.what());
  } catch (...) {
    t.violation("threw a non-std exception");
  }
  return false;
}

std::string str(const Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v.transpose() << "]";
  return s.str();
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

bool finite_pose(const Pose& X) { return X.position.allFinite() && is_rotation(X.rotation, 1e-6); }

// ---- core ---------------------------------------------------------------------------------------------

TEST(PropertyCore, So3ExpLogRotationChecksAndPose) {
  Hostile h(101);
  Tally exp{"so3_exp"}, log{"so3_log"}, val{"is_rotation/validate_rotation"}, pose{"Pose::checked/from_quaternion"};
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const Vector3d w = h.vector(Vector3d::Zero(), 4.0);
    const Matrix3d R = so3_exp(w);
    ++exp.cases;
    if (w.allFinite()) {
      ++exp.ok;
      exp.check(is_rotation(R), "finite w = " + str(w) + " gave a non-rotation");
    } else {
      ++exp.refused;
      exp.check(!is_rotation(R), "non-finite w = " + str(w) + " gave a rotation");
    }

    const Matrix3d M = h.rotation();
    ++log.cases;
    const Vector3d l = so3_log(M);  // precondition: M a rotation; other input has no promise but must not crash
    if (is_rotation(M)) {
      ++log.ok;
      log.check(l.allFinite() && l.norm() <= EIGEN_PI + 1e-12, "rotation gave log " + str(l));
    } else {
      ++log.refused;
    }

    ++val.cases;
    const bool rot = is_rotation(M);
    val.check(!rot || M.allFinite(), "is_rotation accepted a non-finite matrix");
    if (throws_only_invalid_argument(val, [&] { validate_rotation(M, "R"); })) {
      ++val.ok;
      val.check(rot, "validate_rotation accepted what is_rotation rejects");
    } else {
      val.check(!rot, "validate_rotation threw for a rotation");
    }

    const Vector3d p = h.vector(Vector3d::Zero(), 1.0);
    ++pose.cases;
    if (throws_only_invalid_argument(pose, [&] { (void)Pose::checked(p, M); })) {
      ++pose.ok;
      pose.check(p.allFinite() && is_rotation(M), "Pose::checked accepted " + str(p));
    }
    const Eigen::Quaterniond q(h.around(1, 1), h.around(0, 1), h.around(0, 1), h.around(0, 1));
    ++pose.cases;
    Pose X;
    if (throws_only_invalid_argument(pose, [&] { X = Pose::from_quaternion(p, q); })) {
      ++pose.ok;
      pose.check(finite_pose(X), "from_quaternion gave a non-finite pose");
    }
  }
}

// ---- contact ------------------------------------------------------------------------------------------

Obb hostile_box(Hostile& h, const Vector3d& centre) {
  Obb b;
  b.center = h.vector(centre, 0.05);
  b.rotation = h.rotation();
  b.half_extents = h.vector(Vector3d::Constant(0.03), 0.025);
  return b;
}

void check_contact(Tally& t, const Obb& a, const Obb& b, const Contact& c, SatOutput output, bool overlap) {
  ++t.cases;
  if (c.status != ContactStatus::kOk) {
    ++t.refused;
    t.check(!c.colliding && c.normal == Vector3d::Zero() && c.point == Vector3d::Zero() && c.depth == 0,
            "refused pair reported outputs");
    t.check(!overlap, "sat_overlap true for a refused pair");
    return;
  }
  ++t.ok;
  t.check(std::isfinite(c.depth) && std::isfinite(c.separation) && c.normal.allFinite() && c.point.allFinite(),
          "ok contact with a non-finite output: normal " + str(c.normal) + " point " + str(c.point));
  t.check(overlap == c.colliding, "sat_overlap disagrees with sat_contact");
  // A unit normal is promised for rotation matrices; other matrices only promise finite outputs.
  const bool rotations = is_rotation(a.rotation) && is_rotation(b.rotation);
  if (c.colliding) {
    t.check(c.depth >= 0 && (!rotations || std::abs(c.normal.norm() - 1) < 1e-9) && c.axis >= 0 && c.axis < 15,
            "colliding with depth " + std::to_string(c.depth) + " |n| " + std::to_string(c.normal.norm()));
  } else {
    t.check(c.separation >= 0 && c.depth == 0, "separated with depth or negative separation");
  }
  if (output == SatOutput::kDepthNormal) t.check(c.point == Vector3d::Zero(), "kDepthNormal set a point");
}

TEST(PropertyContact, SatContactOverlapAndBatch) {
  Hostile h(202);
  Tally single{"sat_contact/sat_overlap"}, batch{"sat_contact_batch/sat_overlap_batch"};
  constexpr std::size_t kBatch = 8;
  Obb a[kBatch], b[kBatch];
  Contact out[kBatch];
  bool over[kBatch];
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const Obb A = hostile_box(h, Vector3d::Zero());
    const Obb B = hostile_box(h, Vector3d(0.04, 0.0, 0.03));
    for (SatOutput o : {SatOutput::kWithPoint, SatOutput::kDepthNormal})
      check_contact(single, A, B, sat_contact(A, B, o), o, sat_overlap(A, B));
    a[n % kBatch] = A;
    b[n % kBatch] = B;
    if (n % kBatch == kBatch - 1) {
      sat_contact_batch(a, b, kBatch, out);
      sat_overlap_batch(a, b, kBatch, over);
      for (std::size_t k = 0; k < kBatch; ++k) check_contact(batch, a[k], b[k], out[k], SatOutput::kWithPoint, over[k]);
    }
  }
}

TEST(PropertyContact, ComputeBoneContactAndPenaltyParameters) {
  Hostile h(303);
  Tally t{"compute_bone_contact"}, params{"PenaltyParameters::checked"};
  const BoneModel bones = BoneModel::default_femur();
  BoneContactData data(bones);
  const PenaltyParameters k{};
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    ++params.cases;
    if (throws_only_invalid_argument(params, [&] {
          const PenaltyParameters p =
              PenaltyParameters::checked(h.around(1000, 900, 0), h.around(10, 9, 0), h.around(0.1, 0.1, 0));
          params.check(std::isfinite(p.stiffness) && p.stiffness > 0 && std::isfinite(p.damping) && p.damping >= 0 &&
                           std::isfinite(p.angular_damping) && p.angular_damping >= 0,
                       "accepted parameters out of range");
        })) {
      ++params.ok;
    }
    const Pose X{h.vector(Vector3d(0, 0, 0.245), 0.02), h.rotation(0.2)};
    const Twist V{h.vector(Vector3d::Zero(), 0.5), h.vector(Vector3d::Zero(), 1.0)};
    const BoneContactStatus s = compute_bone_contact(bones, k, X, V, data);
    ++t.cases;
    const bool finite = data.wrench_F.force.allFinite() && data.wrench_F.torque.allFinite() &&
                        data.spring_F.force.allFinite() && data.spring_F.torque.allFinite();
    t.check(finite, "non-finite wrench (status " + std::to_string(static_cast<int>(s)) + ")");
    if (s == BoneContactStatus::kOk) {
      ++t.ok;
      t.check(std::isfinite(data.max_depth) && data.max_depth >= 0 && data.contact_count <= bones.pair_count(),
              "ok with depth " + std::to_string(data.max_depth));
    } else {
      ++t.refused;
      t.check(data.contact_count == 0 && data.wrench_F.force == Vector3d::Zero(), "refused update with a wrench");
    }
  }
}

// ---- robot --------------------------------------------------------------------------------------------

bool within(const JointRange& r, double x) { return x >= r.lower - 1e-12 && x <= r.upper + 1e-12; }

TEST(PropertyRobot, IkJacobianStaticsFkWorkspace) {
  Hostile h(404);
  const RobossisModel m = make_robossis_model<double>();
  Tally tik{"ik"}, tj{"jacobian"}, ts{"wrench_from_efforts_checked/efforts_from_wrench"}, tfk{"fk"},
      tw{"reachable/workspace_pose"};
  const IkResult home = ik(m, m.home_position, m.home_rotation);
  ASSERT_TRUE(home.ok());
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const Vector3d P = h.vector(m.home_position, 0.03);
    const Matrix3d R = h.rotation(0.3, m.home_rotation);
    const IkResult r = ik(m, P, R);
    ++tik.cases;
    if (r.ok()) {
      ++tik.ok;
      bool in = r.lengths.allFinite() && r.angles.allFinite() && r.passive_angles.allFinite();
      for (int i = 0; i < 3; ++i) {
        const auto& leg = m.legs[static_cast<std::size_t>(i)];
        in = in && within(leg.length, r.lengths[i]) && within(leg.active, r.angles[i]) &&
             within(leg.passive, r.passive_angles[i]);
      }
      tik.check(in, "ok IK outside the joint limits or non-finite at P = " + str(P));
      const Matrix6d J = jacobian(r);
      ++tj.cases;
      ++tj.ok;
      tj.check(J.allFinite(), "non-finite Jacobian at an ok IK");
      const Vector6d tau = h.vector6(50.0);
      const WrenchResult wr = wrench_from_efforts_checked(J, tau);
      ++ts.cases;
      if (wr.ok) {
        ++ts.ok;
        ts.check(wr.wrench.allFinite(), "ok wrench not finite");
      } else {
        ++ts.refused;
      }
      const EffortsResult er = efforts_from_wrench(J, h.vector6(50.0));
      ++ts.cases;
      if (er.ok) {
        ++ts.ok;
        ts.check(er.efforts.allFinite(), "ok efforts not finite");
      } else {
        ++ts.refused;
      }
    } else {
      ++tik.refused;
      tik.check(r.status != IkStatus::kOk, "not ok with status ok");
    }

    FkOptions opt;
    opt.check_limits = (n % 2) == 0;
    const Vector3d l = h.vector(home.lengths, 0.02), th = h.vector(home.angles, 0.1),
                   seed = h.vector(home.passive_angles, 0.1);
    const FkResult f = fk(m, l, th, seed, opt);
    ++tfk.cases;
    tfk.check(f.position.allFinite() && f.rotation.allFinite() && std::isfinite(f.residual), "FK output not finite");
    if (f.ok()) {
      ++tfk.ok;
      tfk.check(is_rotation(f.rotation, 1e-6) && f.residual < 1e-6,
                "converged FK with a non-rotation or residual " + std::to_string(f.residual));
      if (opt.check_limits) {
        bool in = true;
        for (int i = 0; i < 3; ++i) in = in && within(m.legs[static_cast<std::size_t>(i)].passive, f.passive_angles[i]);
        tfk.check(in, "converged FK with a passive angle outside its limits");
      }
    } else {
      ++tfk.refused;
    }

    const Vector6d off = h.vector6(0.05);
    const Pose X = workspace_pose(m, off);
    ++tw.cases;
    if (reachable(m, X)) {
      ++tw.ok;
      tw.check(finite_pose(X), "reachable non-finite pose");
    } else {
      ++tw.refused;
    }
  }
}

// ---- sigma.7 ------------------------------------------------------------------------------------------

TEST(PropertySigma7, DeltaWristAndDeviceState) {
  Hostile h(505);
  const Sigma7Model m;
  Tally dik{"delta_ik"}, dfk{"delta_fk"}, wr{"wrist_fk/wrist_ik"}, st{"state_from_joints"}, js{"joints_from_state"};
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const Vector3d p = h.vector(Vector3d::Zero(), 0.06);
    const DeltaIkResult ik = m.delta_ik(p);
    ++dik.cases;
    dik.check(ik.angles.allFinite(), "delta_ik angles not finite for p = " + str(p));
    if (ik.ok()) {
      ++dik.ok;
      dik.check(p.allFinite(), "delta_ik ok for a non-finite point");
    } else {
      ++dik.refused;
    }
    const Vector3d th = h.vector(Vector3d::Constant(0.2), 0.5);
    const DeltaFkResult fk = delta_fk(m.delta, th);
    ++dfk.cases;
    if (fk.ok()) {
      ++dfk.ok;
      dfk.check(fk.position.allFinite() && std::isfinite(fk.h_squared), "delta_fk ok, non-finite position");
    } else {
      ++dfk.refused;
      dfk.check(fk.position == Vector3d::Zero(), "delta_fk failed with a position");
    }
    const Vector3d q = h.vector(Vector3d::Zero(), 1.0);
    const Matrix3d Rw = m.wrist_fk(q);
    ++wr.cases;
    if (q.allFinite()) wr.check(is_rotation(Rw, 1e-6), "wrist_fk of finite q = " + str(q) + " not a rotation");
    const WristIkResult wi = m.wrist_ik_detailed(h.rotation(0.8));
    wr.check(wi.angles.allFinite(), "wrist_ik angles not finite");
    if (wi.ok()) ++wr.ok;
    else ++wr.refused;

    Sigma7Joints j;
    for (int k = 0; k < 7; ++k) {
      const double lo = k < 3 ? m.delta_lower[k] : k < 6 ? m.wrist_lower[k - 3] : m.grasp_lower();
      const double hi = k < 3 ? m.delta_upper[k] : k < 6 ? m.wrist_upper[k - 3] : m.grasp_upper();
      j[k] = (n % 3 == 0) ? h.around(0.5 * (lo + hi), 0.5 * (hi - lo), lo, hi)
                          : 0.5 * (lo + hi) + 0.45 * (hi - lo) * test::uniform(h.rng(), -1, 1);
    }
    const Sigma7StateResult s = state_from_joints(m, j);
    ++st.cases;
    st.check(s.state.pose.position.allFinite() && s.state.pose.rotation.allFinite(), "state pose not finite");
    if (s.ok()) {
      ++st.ok;
      bool in = m.delta_limit_violation(j.head<3>()) < 0 && m.wrist_limit_violation(j.segment<3>(3)) < 0 &&
                j[6] >= m.grasp_lower() && j[6] <= m.grasp_upper();
      st.check(in && finite_pose(s.state.pose) && std::isfinite(s.state.gripper_gap),
               "ok state out of limits or non-finite");
    } else {
      ++st.refused;
    }
    const Pose X{h.vector(Vector3d::Zero(), 0.05), h.rotation(0.5)};
    const Sigma7JointsResult r = joints_from_state(m, X, h.around(0.2, 0.3));
    ++js.cases;
    js.check(r.joints.allFinite(), "joints_from_state joints not finite");
    if (r.ok()) {
      ++js.ok;
      js.check(r.joints[6] >= m.grasp_lower() && r.joints[6] <= m.grasp_upper(), "ok gripper outside its range");
    } else {
      ++js.refused;
    }
  }
}

// ---- teleop and device scripts --------------------------------------------------------------------------

TEST(PropertyTeleop, MapperConstructionAndStep) {
  Hostile h(606);
  Tally ctor{"TeleopMapper construction/reset"}, step{"TeleopMapper::step"};
  const std::size_t runs = property_cases() / 20 + 1;
  for (std::size_t run = 0; run < runs; ++run) {
    h.next_case();
    std::unique_ptr<TeleopMapper> mp;
    ++ctor.cases;
    if (!throws_only_invalid_argument(ctor, [&] {
          mp = std::make_unique<TeleopMapper>(h.around(0.2, 0.19, 0), h.around(1.0, 0.9, 0),
                                              h.around(1.0, 0.9, 0, kTeleopMaxScale),
                                              run % 2 ? MapperMode::kPaper : MapperMode::kSo3);
        })) {
      continue;
    }
    ++ctor.ok;
    if (run % 3 == 0) mp->disable_workspace_guard();
    const RobossisModel& m = mp->guard_model();
    ++ctor.cases;
    Vector3d p = Vector3d::Zero();
    if (!throws_only_invalid_argument(ctor, [&] {
          mp->reset(p, Matrix3d::Identity(), h.vector(m.home_position, 0.002), h.rotation(0.05, m.home_rotation));
        })) {
      mp->reset(p, Matrix3d::Identity(), m.home_position, m.home_rotation);
    } else {
      ++ctor.ok;
    }
    for (int k = 0; k < 20; ++k) {
      p = h.vector(p, 0.002);
      const Matrix3d R = h.rotation(0.05);
      const MapperOutput o = mp->step(p, R, h.around(1e-3, 5e-4, 0));
      if (!p.allFinite()) p = Vector3d::Zero();
      ++step.cases;
      if (o.ok() || o.guarded()) {
        ++step.ok;
        step.check(o.robot_position.allFinite() && is_rotation(o.robot_rotation, 1e-6) &&
                       o.linear_increment.allFinite() && o.angular_increment.allFinite(),
                   "ok step with a non-finite target " + str(o.robot_position));
      } else {
        ++step.refused;
      }
      step.check(mp->robot_position().allFinite() && mp->robot_rotation().allFinite(), "mapper state not finite");
    }
  }
}

TEST(PropertyTeleop, DeviceScriptsSample) {
  Hostile h(707);
  Tally ctor{"LineScript/SineScript construction"}, sample{"DeviceScript::sample"};
  const std::size_t runs = property_cases() / 10 + 1;
  for (std::size_t run = 0; run < runs; ++run) {
    h.next_case();
    std::shared_ptr<DeviceScript> s;
    ++ctor.cases;
    const bool built = throws_only_invalid_argument(ctor, [&] {
      if (run % 2) {
        s = std::make_shared<LineScript>(Pose{h.vector(Vector3d::Zero(), 0.05), h.rotation()},
                                         Pose{h.vector(Vector3d::Zero(), 0.05), h.rotation()}, h.around(2, 1.9, 0));
      } else {
        s = std::make_shared<SineScript>(Pose{h.vector(Vector3d::Zero(), 0.05), h.rotation()}, h.vector6(0.02),
                                         h.vector6(1.0).cwiseAbs(), h.vector6(3.0), h.around(2, 1.9, 0));
      }
    });
    if (!built) continue;
    ++ctor.ok;
    for (int k = 0; k < 10; ++k) {
      ScriptSample o;
      const double t = h.around(1.0, 1.5);
      s->sample(t, o);
      ++sample.cases;
      ++sample.ok;
      sample.check(finite_pose(o.X_DH) && std::isfinite(o.gripper_angle),
                   std::string(run % 2 ? "LineScript" : "SineScript") + " sample(" + num(t) +
                       ") = " + str(o.X_DH.position) + ", is_rotation " +
                       std::to_string(is_rotation(o.X_DH.rotation, 1e-6)) + ", duration " + num(s->duration()));
    }
  }
}

// ---- imaging ------------------------------------------------------------------------------------------

TEST(PropertyImaging, CArmProjectAndRender) {
  Hostile h(808);
  Tally ctor{"CArm construction/set_angles"}, proj{"CArm::project"}, rend{"render_fluoroscopy"};
  const CArm c;
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const Vector3d p = h.vector(Vector3d::Zero(), 0.2);
    const Projection pr = c.project(p);
    ++proj.cases;
    // u, v are NaN (never Inf) unless ok(); the depth of a non-finite point may be Inf (not ok()).
    proj.check(!std::isinf(pr.u) && !std::isinf(pr.v) && (std::isfinite(pr.depth) || !p.allFinite()),
               "project(" + str(p) + ") = (" + std::to_string(pr.u) + ", " + std::to_string(pr.v) + ", " +
                   std::to_string(pr.depth) + ")");
    if (pr.ok()) ++proj.ok;
    else ++proj.refused;
  }
  const std::size_t runs = property_cases() / 100 + 1;
  for (std::size_t run = 0; run < runs; ++run) {
    h.next_case();
    std::unique_ptr<CArm> carm;
    ++ctor.cases;
    if (!throws_only_invalid_argument(ctor, [&] {
          carm = std::make_unique<CArm>(h.around(1.0, 0.5, 0), h.around(0.6, 0.3, 0), h.around(0.3, 0.2, 0), 16,
                                        h.vector(Vector3d::Zero(), 0.05));
          carm->set_angles(h.around(0, 1.5), h.around(0, 0.5));
        })) {
      continue;
    }
    ++ctor.ok;
    XrayScene scene;
    ++rend.cases;
    const bool added = throws_only_invalid_argument(rend, [&] {
      scene.add_box(h.vector(Vector3d::Zero(), 0.05), h.rotation(), h.vector(Vector3d::Constant(0.02), 0.015),
                    h.around(20, 19, 0));
    });
    if (!added) continue;
    scene.add_ellipsoid(Vector3d::Zero(), Matrix3d::Identity(), Vector3d::Constant(0.03), 30.0);
    FluoroImage img;
    const RenderStats stats = render_fluoroscopy(scene, *carm, img);
    (void)stats;
    ++rend.ok;
    rend.check(img.rows() == carm->pixels() && img.allFinite() && img.minCoeff() >= 0.0f && img.maxCoeff() <= 1.0f,
               "render produced values in [" + std::to_string(img.minCoeff()) + ", " + std::to_string(img.maxCoeff()) +
                   "] (expected [0, 1]) with the box at " + str(scene.primitive(0).center) + " size " +
                   str(scene.primitive(0).size) + " mu " + num(scene.primitive(0).mu) + ", C-arm SID " +
                   num(carm->source_to_detector()) + " SOD " + num(carm->source_to_isocenter()) + " detector " +
                   num(carm->detector_size()) + " isocenter " + str(carm->isocenter()));
  }
}

// ---- haptic loop --------------------------------------------------------------------------------------

/// A device whose readings are generated by Hostile: the pose, twist, joints, clock and sequence number.
/// Every command written is recorded as finite or not, and within the capabilities or not.
class GeneratedDevice final : public HapticDevice {
 public:
  explicit GeneratedDevice(Hostile& h) : h_(h) {}
  std::size_t writes = 0, bad_writes = 0;

  [[nodiscard]] DeviceCapabilities capabilities() const override { return caps_; }
  DeviceResult open() override {
    state_ = DeviceState::kDisabled;
    return DeviceResult::kOk;
  }
  void close() override { state_ = DeviceState::kClosed; }
  DeviceResult enable_forces(bool on) override {
    state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
    return DeviceResult::kOk;
  }
  DeviceResult read(DeviceReading& out) noexcept override {
    const std::size_t k = h_.index(12);
    time_ += 1e-3;
    if (k != 0) ++sequence_;  // stale sometimes
    out.sequence = sequence_;
    out.time = k == 1 ? h_.special() : time_;
    p_ = k == 2 ? h_.vector(p_, 1e-3) : p_ + test::uniform_vector(h_.rng(), -2e-4, 2e-4);
    out.X_DH.position = p_;
    out.X_DH.rotation = k == 3 ? h_.rotation() : Matrix3d::Identity();
    out.V_D.linear = k == 4 ? h_.vector(Vector3d::Zero(), 0.1) : Vector3d::Zero();
    out.V_D.angular = k == 5 ? h_.vector(Vector3d::Zero(), 0.1) : Vector3d::Zero();
    out.gripper_angle = k == 6 ? h_.special() : 0.1;
    if (!p_.allFinite() || p_.norm() > 0.05) p_ = Vector3d::Zero();
    return k == 7 ? DeviceResult::kFault : DeviceResult::kOk;
  }
  DeviceResult write(const DeviceCommand& c) noexcept override {
    ++writes;
    const bool good = c.force_D.allFinite() && c.torque_D.allFinite() && std::isfinite(c.gripper_force) &&
                      c.force_D.norm() <= caps_.max_force * (1 + 1e-9) &&
                      c.torque_D.norm() <= caps_.max_torque * (1 + 1e-9) &&
                      std::abs(c.gripper_force) <= caps_.max_gripper_force * (1 + 1e-9);
    if (!good) ++bad_writes;
    return DeviceResult::kOk;
  }
  [[nodiscard]] DeviceState state() const noexcept override { return state_; }
  [[nodiscard]] FaultReason fault_reason() const noexcept override { return FaultReason::kNone; }

 private:
  Hostile& h_;
  DeviceCapabilities caps_ = sigma7_capabilities();
  DeviceState state_ = DeviceState::kClosed;
  double time_ = 0.0;
  std::uint64_t sequence_ = 0;
  Vector3d p_ = Vector3d::Zero();
};

TEST(PropertyLoop, HapticLoopTickOnGeneratedReadings) {
  Hostile h(909);
  Tally t{"HapticLoop::tick"};
  const Scene scene = default_scene();
  TeleopMapper mapper(0.2, 1.0);
  GeneratedDevice dev(h);
  HapticLoop loop(scene, dev, mapper);
  loop.start();
  for (std::size_t n = 0; n < property_cases(); ++n) {
    h.next_case();
    const double dt = h.index(10) == 0 ? h.special() : 1e-3;
    const HapticSnapshot& s = loop.tick(dt);
    ++t.cases;
    t.check(s.command.force_D.allFinite() && s.command.torque_D.allFinite(), "non-finite command in the snapshot");
    if (s.status == LoopStatus::kOk) {
      ++t.ok;
      t.check(finite_pose(s.X_FM) && finite_pose(s.X_FM_command) && s.q_target.allFinite() &&
                  s.wrench_F.force.allFinite() && s.wrench_F.torque.allFinite() && s.V_F.linear.allFinite(),
              "ok tick with a non-finite pose, target or wrench");
    } else {
      ++t.refused;
    }
    if (s.status == LoopStatus::kFaultLatched) {
      try {
        loop.reenable();
      } catch (const InvalidArgument&) {
      }
    }
  }
  t.check(dev.bad_writes == 0, std::to_string(dev.bad_writes) + " of " + std::to_string(dev.writes) +
                                   " commands written were non-finite or beyond the capabilities");
}

}  // namespace
