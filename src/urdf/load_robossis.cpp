/// @file
/// robossis::load_robossis and load_robossis_scene: build the RobossisModel (and, for the scene, the bone
/// model) from urdf/robossis.urdf (convention in include/robossis/robot/load_robossis.hpp and
/// docs/robossis_kinematics.md). One file parses once for both: the scene's robot is the robot loader's.
#include "robossis/robot/load_robossis.hpp"

#include <algorithm>
#include <sstream>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "robossis/contact/obb.hpp"
#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/units.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "urdf_reader.hpp"

namespace robossis {
namespace {

using namespace urdf_detail;

constexpr double kPositionTol = kUrdfLengthTolerance;    // [m] joint centres that must coincide
constexpr double kAxisTol = kRobossisUrdfAxisTolerance;  // joint axes and zero rotations

std::string fmt(const Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

void require_zero_offset(const UrdfDocument& doc, const urdf::Joint& j, const std::string& why) {
  const Vector3d p = joint_origin(j).position;
  ROBOSSIS_THROW_UNLESS(p.norm() <= kPositionTol, doc.source << ": joint '" << j.name << "' <origin xyz=\""
                                                             << p.transpose() << "\">: expected 0 0 0 (" << why << ")");
}

void require_chain(const UrdfDocument& doc, const urdf::Joint& j, const urdf::Joint& parent) {
  ROBOSSIS_THROW_UNLESS(j.parent_link_name == parent.child_link_name,
                        doc.source << ": joint '" << j.name << "' has parent link '" << j.parent_link_name
                                   << "'; expected '" << parent.child_link_name << "' (the child of joint '"
                                   << parent.name << "')");
}

void require_axis(const UrdfDocument& doc, const urdf::Joint& j, const Vector3d& expected, const char* name) {
  const Vector3d a = joint_axis(doc, j);
  ROBOSSIS_THROW_UNLESS((a - expected).norm() <= kAxisTol,
                        doc.source << ": joint '" << j.name << "' <axis xyz=\"" << a.transpose() << "\">: expected "
                                   << expected.transpose() << " (the " << name
                                   << " rotation of the spherical joint's ZYX decomposition)");
}

/// Half-angle allowed by a spherical-joint tilt revolute: min(-lower, upper), pi for a continuous joint.
double tilt_limit(const UrdfDocument& doc, const urdf::Joint& j) {
  if (j.type == urdf::Joint::CONTINUOUS) return kPi;
  const JointLimits l = require_limits(doc, j);
  const double v = std::min(-l.lower, l.upper);
  ROBOSSIS_THROW_UNLESS(v > 0.0, doc.source << ": joint '" << j.name << "' <limit lower=\"" << l.lower << "\" upper=\""
                                            << l.upper
                                            << "\">: expected lower < 0 < upper (the cone half-angle "
                                               "of the spherical joint)");
  return std::min(v, kPi);
}

/// The root {F}, the moving ring {M} and its home pose X_FM0.
void read_home(const UrdfDocument& doc, RobossisModel& m) {
  (void)require_link(doc, "fixed_ring", "the fixed ring, base frame {F}");
  const auto root = doc.model->getRoot();
  ROBOSSIS_THROW_UNLESS(root != nullptr && root->name == "fixed_ring", doc.source << ": root link is '"
                                                                                  << (root ? root->name : std::string())
                                                                                  << "'; expected 'fixed_ring'");
  (void)require_link(doc, "moving_ring", "the moving ring, frame {M}");
  const urdf::Joint& fl =
      require_joint(doc, "moving_ring_float", {urdf::Joint::FLOATING}, "the moving ring and its home pose");
  ROBOSSIS_THROW_UNLESS(fl.child_link_name == "moving_ring", doc.source << ": joint 'moving_ring_float' has child '"
                                                                        << fl.child_link_name
                                                                        << "'; expected 'moving_ring'");
  const Pose home = fixed_pose_in(doc, fl.parent_link_name, "fixed_ring") * joint_origin(fl);
  m.home_position = home.position;
  m.home_rotation = home.rotation;
}

/// The six joints of one leg, parent to child: U-joint (theta, psi), prismatic d, spherical (z, y, x).
struct LegJoints {
  const urdf::Joint* theta;
  const urdf::Joint* psi;
  const urdf::Joint* d;
  const urdf::Joint* sph_z;
  const urdf::Joint* sph_y;
  const urdf::Joint* sph_x;
};

/// Leg k's joints, checked to form the chain theta -> psi -> d -> sph_z -> sph_y -> sph_x with the axes and
/// zero offsets of the convention (include/robossis/robot/load_robossis.hpp).
LegJoints require_leg_joints(const UrdfDocument& doc, std::size_t k) {
  const std::vector<int> rev{urdf::Joint::REVOLUTE};
  const std::vector<int> rev_or_cont{urdf::Joint::REVOLUTE, urdf::Joint::CONTINUOUS};
  const std::string p = "leg" + std::to_string(k + 1);
  const std::string leg_name = "leg " + std::to_string(k + 1);
  const urdf::Joint& jt = require_joint(doc, p + "_theta", rev, leg_name + " actuated revolute theta");
  const urdf::Joint& jp = require_joint(doc, p + "_psi", rev, leg_name + " passive revolute psi");
  const urdf::Joint& jd = require_joint(doc, p + "_d", {urdf::Joint::PRISMATIC}, leg_name + " prismatic d");
  const urdf::Joint& jz = require_joint(doc, p + "_sph_z", rev_or_cont, leg_name + " spherical joint");
  const urdf::Joint& jy = require_joint(doc, p + "_sph_y", rev_or_cont, leg_name + " spherical joint");
  const urdf::Joint& jx = require_joint(doc, p + "_sph_x", rev_or_cont, leg_name + " spherical joint");
  (void)require_link(doc, p + "_tip", "the loop closure of " + leg_name + " (frame on the leg tip)");
  (void)require_link(doc, "ring_anchor" + std::to_string(k + 1),
                     "the loop closure of " + leg_name + " (frame on the moving ring)");
  require_chain(doc, jp, jt);
  require_chain(doc, jd, jp);
  require_chain(doc, jz, jd);
  require_chain(doc, jy, jz);
  require_chain(doc, jx, jy);
  require_zero_offset(doc, jp, "the universal-joint axes intersect at A_i");
  require_zero_offset(doc, jd, "the prismatic joint value is the pivot-to-pivot length");
  for (const urdf::Joint* j : {&jz, &jy, &jx}) {
    require_zero_offset(doc, *j, "the spherical joint's three axes meet at B_i");
    const Matrix3d Rj = joint_origin(*j).rotation;
    ROBOSSIS_THROW_UNLESS((Rj - Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kAxisTol,
                          doc.source << ": joint '" << j->name
                                     << "' <origin rpy> is not zero; expected 0 0 0 (ZYX decomposition of the "
                                        "spherical joint)");
  }
  require_axis(doc, jz, Vector3d::UnitZ(), "first (z)");
  require_axis(doc, jy, Vector3d::UnitY(), "second (y)");
  require_axis(doc, jx, Vector3d::UnitX(), "third (x)");
  return {&jt, &jp, &jd, &jz, &jy, &jx};
}

/// Leg k: anchors, leg frame Q, socket rotation, joint ranges and actuator ratings.
void read_leg(const UrdfDocument& doc, std::size_t k, Leg& leg) {
  const LegJoints joints = require_leg_joints(doc, k);
  const urdf::Joint &jt = *joints.theta, &jp = *joints.psi, &jd = *joints.d;
  const urdf::Joint &jy = *joints.sph_y, &jx = *joints.sph_x;
  const std::string p = "leg" + std::to_string(k + 1);
  const std::string leg_name = "leg " + std::to_string(k + 1);
  const Pose tip = fixed_pose_in(doc, p + "_tip", jx.child_link_name);  // X_(sph_x child)_tip
  ROBOSSIS_THROW_UNLESS(tip.position.norm() <= kPositionTol,
                        doc.source << ": link '" << p << "_tip' is offset by " << fmt(tip.position) << " m from joint '"
                                   << jx.name << "'; expected it at the spherical centre (offset 0)");
  const Pose anchor = fixed_pose_in(doc, "ring_anchor" + std::to_string(k + 1), "moving_ring");  // X_M_anchor

  const Pose O_t = fixed_pose_in(doc, jt.parent_link_name, "fixed_ring") * joint_origin(jt);
  const Matrix3d R_psi = O_t.rotation * joint_origin(jp).rotation;
  const Vector3d a1 = O_t.rotation * joint_axis(doc, jt);
  const Vector3d a2 = R_psi * joint_axis(doc, jp);
  const Vector3d e0 = R_psi * joint_origin(jd).rotation * joint_axis(doc, jd);
  Matrix3d Q;
  Q << a1, a2, e0;
  ROBOSSIS_THROW_UNLESS(is_rotation(Q, kLegFrameTolerance),
                        doc.source << ": " << leg_name << ": axes of joints '" << jt.name << "' " << fmt(a1) << ", '"
                                   << jp.name << "' " << fmt(a2) << " and '" << jd.name << "' " << fmt(e0)
                                   << " (in fixed_ring); expected orthonormal with a1 x a2 = e0");

  leg.base_anchor = O_t.position;
  leg.platform_anchor = anchor.position;
  leg.frame = Q;
  leg.socket_rotation = anchor.rotation * tip.rotation.transpose();
  const JointLimits lt = require_limits(doc, jt), lp = require_limits(doc, jp), ld = require_limits(doc, jd);
  leg.active = {lt.lower, lt.upper};
  leg.passive = {lp.lower, lp.upper};
  leg.length = {ld.lower, ld.upper};
  leg.max_torque = lt.effort;
  leg.max_force = ld.effort;
  leg.cone_limit = std::min(tilt_limit(doc, jy), tilt_limit(doc, jx));
  // The actuators' ratings carry the load (statics): a zero rating cannot hold the fragment.
  for (const auto& [name, effort] : {std::pair<std::string, double>{jt.name, lt.effort}, {jd.name, ld.effort}}) {
    ROBOSSIS_THROW_UNLESS(effort > 0.0, doc.source << ": joint '" << name << "' <limit effort=\"" << effort
                                                   << "\">: expected > 0 (the actuator's rating)");
  }
  ROBOSSIS_THROW_UNLESS(ld.lower > 0.0, doc.source << ": joint '" << jd.name << "' <limit lower=\"" << ld.lower
                                                   << "\">: expected > 0 m (pivot-to-pivot length)");
  ROBOSSIS_THROW_UNLESS(lp.lower > -kPi / 2 && lp.upper < kPi / 2,
                        doc.source << ": joint '" << jp.name << "' <limit lower=\"" << lp.lower << "\" upper=\""
                                   << lp.upper << "\">: expected within (-pi/2, pi/2) (U-joint singularity)");
}

/// Bones: <collision><box> of proximal_bone (in {F}) and distal_bone (in {M}).
BoneModel read_bones(const UrdfDocument& doc) {
  auto boxes_in = [&](const std::string& link, const std::string& frame) {
    const Pose X = fixed_pose_in(doc, link, frame);
    std::vector<Obb> out;
    const auto boxes = collision_boxes(doc, link);
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      const Pose X_box = X * boxes[b].X_LB;
      out.push_back(Obb::checked(X_box.position, X_box.rotation, boxes[b].size / 2.0,
                                 doc.source + ": link '" + link + "' <collision> #" + std::to_string(b)));
    }
    return out;
  };
  return BoneModel::checked(boxes_in("proximal_bone", "fixed_ring"), boxes_in("distal_bone", "moving_ring"));
}

/// Throws InvalidArgument naming the leg and joint unless the home pose is within every joint limit.
void require_reachable_home(const UrdfDocument& doc, const RobossisModel& m) {
  const IkResult r = ik(m, m.home_position, m.home_rotation);
  if (r.ok()) return;
  const int i = r.failed_leg();
  std::ostringstream s;
  s << doc.source
    << ": the home pose (origin of joint 'moving_ring_float') is not within the joint limits: " << to_string(r.status);
  if (i >= 0)
    s << ", leg " << i + 1 << " joint " << to_string(r.legs[static_cast<std::size_t>(i)].joint)
      << " beyond its limit by " << r.legs[static_cast<std::size_t>(i)].excess;
  throw InvalidArgument(s.str() + "; expected a reachable home pose");
}

RobossisModel build_robot(const UrdfDocument& doc) {
  RobossisModel m;
  m.name = doc.model->getName();
  read_home(doc, m);
  for (std::size_t k = 0; k < 3; ++k) read_leg(doc, k, m.legs[k]);
  double lc = 0.0;
  for (const Leg& l : m.legs) lc += l.platform_anchor.norm() / 3.0;
  m.characteristic_length = lc;
  try {
    m.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(doc.source + ": " + e.what());
  }
  require_reachable_home(doc, m);
  return m;
}

Scene build_scene(const UrdfDocument& doc) {
  Scene scene{build_robot(doc), read_bones(doc)};
  try {
    scene.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(doc.source + ": " + e.what());
  }
  return scene;
}

}  // namespace

RobossisModel load_robossis_from_string(const std::string& xml, const std::string& source) {
  return build_robot(read_urdf_string(xml, source));
}

RobossisModel load_robossis(const std::string& path) { return build_robot(read_urdf_file(path)); }

std::string default_robossis_urdf_path() { return data_file("robossis.urdf"); }

RobossisModel load_robossis() { return load_robossis(default_robossis_urdf_path()); }

Scene load_robossis_scene_from_string(const std::string& xml, const std::string& source) {
  return build_scene(read_urdf_string(xml, source));
}

Scene load_robossis_scene(const std::string& path) { return build_scene(read_urdf_file(path)); }

Scene load_robossis_scene() { return load_robossis_scene(default_robossis_urdf_path()); }

}  // namespace robossis
