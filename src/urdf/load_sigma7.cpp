/// @file
/// robossis::load_sigma7: build the Sigma7Model from urdf/sigma7.urdf (convention in
/// include/robossis/sigma7/load_sigma7.hpp and docs/sigma7_kinematics.md). Uses the shared helpers of
/// urdf_reader.hpp for parsing and error reporting; the sigma.7-specific checks are local to this file.
#include "robossis/sigma7/load_sigma7.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"
#include "urdf_reader.hpp"

namespace robossis {
namespace {

using namespace urdf_detail;

constexpr double kLengthTol = kUrdfLengthTolerance;      // [m] lengths that must agree between arms / vanish
constexpr double kAngleTol = kSigma7UrdfAngleTolerance;  // unitless: rotations and axes that must match

std::string fmt(const Vector3d& v) {
  std::ostringstream s;
  s.precision(12);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

const std::vector<int> kPassiveTypes = {urdf::Joint::CONTINUOUS, urdf::Joint::REVOLUTE};

/// The joint `name` of an allowed type linking `parent` -> `child`.
const urdf::Joint& joint_between(const UrdfDocument& doc, const std::string& name, const std::vector<int>& types,
                                 const std::string& parent, const std::string& child, const std::string& why) {
  const urdf::Joint& j = require_joint(doc, name, types, why);
  ROBOSSIS_THROW_UNLESS(j.parent_link_name == parent && j.child_link_name == child,
                        doc.source << ": joint '" << name << "' connects link '" << j.parent_link_name << "' -> '"
                                   << j.child_link_name << "'; expected '" << parent << "' -> '" << child << "' ("
                                   << why << ")");
  return j;
}

void require_axis(const UrdfDocument& doc, const urdf::Joint& j, const Vector3d& expected, const std::string& why) {
  const Vector3d a = joint_axis(doc, j);
  ROBOSSIS_THROW_UNLESS((a - expected).norm() <= kAngleTol, doc.source << ": joint '" << j.name << "' <axis xyz=\""
                                                                       << a.transpose() << "\">: expected "
                                                                       << expected.transpose() << " (" << why << ")");
}

void require_rotation(const UrdfDocument& doc, const urdf::Joint& j, const Matrix3d& expected, const std::string& why) {
  const Matrix3d R = joint_origin(j).rotation;
  ROBOSSIS_THROW_UNLESS((R - expected).cwiseAbs().maxCoeff() <= kAngleTol,
                        doc.source << ": joint '" << j.name << "' <origin rpy> gives rotation "
                                   << Eigen::AngleAxisd(R).angle() << " rad about "
                                   << Eigen::AngleAxisd(R).axis().transpose() << "; expected " << why);
}

void require_translation(const UrdfDocument& doc, const urdf::Joint& j, const Vector3d& expected,
                         const std::string& why) {
  const Vector3d p = joint_origin(j).position;
  ROBOSSIS_THROW_UNLESS((p - expected).norm() <= kLengthTol, doc.source << ": joint '" << j.name << "' <origin xyz=\""
                                                                        << p.transpose() << "\">: expected "
                                                                        << fmt(expected) << " (" << why << ")");
}

/// A length read along x of a joint origin: (L, 0, 0) with L > 0, identity rotation.
double length_along_x(const UrdfDocument& doc, const urdf::Joint& j, const std::string& what) {
  const Vector3d p = joint_origin(j).position;
  ROBOSSIS_THROW_UNLESS(p.x() > 0.0 && std::abs(p.y()) <= kLengthTol && std::abs(p.z()) <= kLengthTol,
                        doc.source << ": joint '" << j.name << "' <origin xyz=\"" << p.transpose() << "\">: expected ("
                                   << what << ", 0, 0) with " << what << " > 0");
  require_rotation(doc, j, Matrix3d::Identity(), "no rotation (rpy=\"0 0 0\")");
  return p.x();
}

void require_same(const UrdfDocument& doc, const urdf::Joint& j, const char* what, double value, double arm0) {
  ROBOSSIS_THROW_UNLESS(std::abs(value - arm0) <= kLengthTol,
                        doc.source << ": joint '" << j.name << "' gives " << what << " = " << value
                                   << " m but arm 0 gives " << arm0 << " m; expected the same for every arm");
}

Matrix3d yaw(double phi) { return Eigen::AngleAxisd(phi, Vector3d::UnitZ()).toRotationMatrix(); }

/// Axis index (0..2) and sign of an axis that must be ± a device axis.
void signed_axis(const UrdfDocument& doc, const urdf::Joint& j, const Vector3d& a_dev, int& index, double& sign) {
  a_dev.cwiseAbs().maxCoeff(&index);
  sign = a_dev[index] > 0.0 ? 1.0 : -1.0;
  ROBOSSIS_THROW_UNLESS((a_dev - sign * Vector3d::Unit(index)).norm() <= kAngleTol,
                        doc.source << ": joint '" << j.name << "' turns about " << fmt(a_dev)
                                   << " in the device frame; expected +-x, +-y or +-z (a wrist axis order)");
}

/// The root {D} and the delta -> device mapping X_DΔ = (M, −M c_0), with the effector at home.
void read_mount(const UrdfDocument& doc, Sigma7Model& m) {
  const std::string root = "sigma7_device";
  (void)require_link(doc, root, "the device frame {D}");
  ROBOSSIS_THROW_UNLESS(doc.model->getRoot() != nullptr && doc.model->getRoot()->name == root,
                        doc.source << ": root link is '" << (doc.model->getRoot() ? doc.model->getRoot()->name : "")
                                   << "'; expected '" << root << "' (the device frame)");

  const urdf::Joint& mount =
      joint_between(doc, "delta_mount", {urdf::Joint::FIXED}, root, "delta_base", "the delta -> device mapping");
  const Pose X_DDelta = joint_origin(mount);
  const Matrix3d M = X_DDelta.rotation;
  const Vector3d c0 = -(M.transpose() * X_DDelta.position);
  ROBOSSIS_THROW_UNLESS(c0.z() < 0.0, doc.source << ": joint 'delta_mount' <origin> puts the workspace centre at c_0 = "
                                                 << fmt(c0) << " in the delta frame; expected below the base (z < 0)");
  const urdf::Joint& floating = joint_between(doc, "effector_floating", {urdf::Joint::FLOATING}, "delta_base",
                                              "effector", "the effector in the tree");
  require_translation(doc, floating, c0, "the home pose: the workspace centre c_0 = -M^T delta_mount.xyz");
  require_rotation(doc, floating, Matrix3d::Identity(),
                   "no rotation: the parallelograms keep the effector parallel to the base");
  m.delta_to_device = M;
  m.workspace_centre = c0;
}

/// The geometry one delta arm gives: R_B, r_E, L_a, L_b [m] and its angle phi [rad].
struct ArmGeometry {
  double RB = 0.0, rE = 0.0, La = 0.0, Lb = 0.0, phi = 0.0;
};

/// Delta arm i: the chain motor -> elbow -> forearm -> effector, its axes and loop closure; the motor limits
/// go into m. For i > 0 (arm0 given) the lengths must equal arm 0's.
ArmGeometry read_arm(const UrdfDocument& doc, int i, const ArmGeometry* arm0, Sigma7Model& m) {
  ArmGeometry g;
  const std::string a = "arm" + std::to_string(i);
  const urdf::Joint& motor = joint_between(doc, a + "_motor", {urdf::Joint::REVOLUTE}, "delta_base", a + "_upper",
                                           "active joint of arm " + std::to_string(i));
  const Vector3d pm = joint_origin(motor).position;
  ROBOSSIS_THROW_UNLESS(std::abs(pm.z()) <= kLengthTol && std::hypot(pm.x(), pm.y()) > kLengthTol,
                        doc.source
                            << ": joint '" << motor.name << "' <origin xyz=\"" << pm.transpose()
                            << "\">: expected (R_B cos phi, R_B sin phi, 0) with R_B > 0 (motor in the base plane)");
  g.RB = std::hypot(pm.x(), pm.y());
  g.phi = std::atan2(pm.y(), pm.x());
  require_rotation(doc, motor, yaw(g.phi),
                   "a pure yaw by phi = atan2(y, x) = " + std::to_string(g.phi) +
                       " rad (motor axis tangent to the base circle)");
  require_axis(doc, motor, Vector3d::UnitY(), "the motor axis is the arm frame's y");
  const JointLimits lim = require_limits(doc, motor);
  ROBOSSIS_THROW_UNLESS(lim.lower < lim.upper, doc.source << ": joint '" << motor.name << "' <limit lower=\""
                                                          << lim.lower << "\" upper=\"" << lim.upper
                                                          << "\">: expected lower < upper");
  m.delta_lower[i] = lim.lower;
  m.delta_upper[i] = lim.upper;
  m.delta_effort[i] = lim.effort;

  const urdf::Joint& flex = joint_between(doc, a + "_elbow_flex", kPassiveTypes, a + "_upper", a + "_elbow",
                                          "elbow of arm " + std::to_string(i));
  g.La = length_along_x(doc, flex, "L_a");
  require_axis(doc, flex, Vector3d::UnitY(), "elbow flexion, parallel to the motor axis");
  const urdf::Joint& swing = joint_between(doc, a + "_elbow_swing", kPassiveTypes, a + "_elbow", a + "_forearm",
                                           "elbow of arm " + std::to_string(i));
  require_translation(doc, swing, Vector3d::Zero(), "the elbow joints intersect");
  require_rotation(doc, swing, Matrix3d::Identity(), "no rotation (rpy=\"0 0 0\")");
  require_axis(doc, swing, Vector3d::UnitZ(), "parallelogram swing");
  const urdf::Joint& eswing = joint_between(doc, a + "_effector_swing", kPassiveTypes, a + "_forearm", a + "_distal",
                                            "effector end of arm " + std::to_string(i));
  g.Lb = length_along_x(doc, eswing, "L_b");
  require_axis(doc, eswing, Vector3d::UnitZ(), "parallelogram swing, undoing elbow_swing");
  const urdf::Joint& eflex = joint_between(doc, a + "_effector_flex", kPassiveTypes, a + "_distal", a + "_tip",
                                           "effector end of arm " + std::to_string(i));
  require_translation(doc, eflex, Vector3d::Zero(), "the effector-end joints intersect");
  require_rotation(doc, eflex, Matrix3d::Identity(), "no rotation (rpy=\"0 0 0\")");
  require_axis(doc, eflex, Vector3d::UnitY(), "flexion, undoing motor + elbow_flex");

  // Loop closure: effector_arm<i> (fixed to the effector) is where arm<i>_tip must be.
  (void)require_link(doc, a + "_tip", "loop closure of arm " + std::to_string(i));
  const urdf::Joint& attach =
      joint_between(doc, "effector_arm" + std::to_string(i) + "_mount", {urdf::Joint::FIXED}, "effector",
                    "effector_arm" + std::to_string(i), "loop-closure frame of arm " + std::to_string(i));
  const Vector3d pe = joint_origin(attach).position;
  g.rE = std::hypot(pe.x(), pe.y());
  require_translation(doc, attach, g.rE * Vector3d(std::cos(g.phi), std::sin(g.phi), 0.0),
                      "r_E (cos phi, sin phi, 0) with the phi of joint '" + motor.name + "'");
  require_rotation(doc, attach, yaw(g.phi), "the yaw phi of joint '" + motor.name + "' (closes onto " + a + "_tip)");
  if (arm0 != nullptr) {
    require_same(doc, motor, "R_B", g.RB, arm0->RB);
    require_same(doc, flex, "L_a", g.La, arm0->La);
    require_same(doc, eswing, "L_b", g.Lb, arm0->Lb);
    require_same(doc, attach, "r_E", g.rE, arm0->rE);
  }
  return g;
}

/// The delta geometry from the three arms (and their motor limits into m).
void read_delta(const UrdfDocument& doc, Sigma7Model& m) {
  ArmGeometry arm[3];
  Vector3d phi;
  for (int i = 0; i < 3; ++i) {
    arm[i] = read_arm(doc, i, i > 0 ? &arm[0] : nullptr, m);
    phi[i] = arm[i].phi;
  }
  try {
    m.delta = DeltaGeometry(arm[0].RB, arm[0].rE, arm[0].La, arm[0].Lb, phi);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(doc.source + ": joints 'arm<i>_motor' / 'effector_arm<i>_mount': " + e.what());
  }
}

/// The wrist: three revolutes about distinct device axes through the effector centre; order, signs, limits.
void read_wrist(const UrdfDocument& doc, Sigma7Model& m) {
  const Matrix3d& M = m.delta_to_device;
  const std::string wl[4] = {"effector", "wrist_link_1", "wrist_link_2", "handle"};
  Matrix3d R_chain = M;  // orientation of the current joint frame in {D} at zero angles
  int index[3];
  for (int k = 0; k < 3; ++k) {
    const std::string name = "wrist_" + std::to_string(k + 1);
    const urdf::Joint& j =
        joint_between(doc, name, {urdf::Joint::REVOLUTE}, wl[k], wl[k + 1], "wrist joint " + std::to_string(k + 1));
    require_translation(doc, j, Vector3d::Zero(), "the wrist axes intersect at the effector centre");
    if (k == 0) {
      R_chain = M * joint_origin(j).rotation;
      ROBOSSIS_THROW_UNLESS((R_chain - Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kAngleTol,
                            doc.source
                                << ": joint 'wrist_1' <origin rpy>: the handle frame at zero wrist angles is not "
                                   "the identity in the device frame; expected the rotation M^T of delta_mount");
    } else {
      require_rotation(doc, j, Matrix3d::Identity(), "no rotation (rpy=\"0 0 0\")");
    }
    double sign = 1.0;
    signed_axis(doc, j, R_chain * joint_axis(doc, j), index[k], sign);
    m.wrist.sign[k] = sign;
    const JointLimits lim = require_limits(doc, j);
    ROBOSSIS_THROW_UNLESS(lim.lower < lim.upper, doc.source << ": joint '" << name << "' <limit lower=\"" << lim.lower
                                                            << "\" upper=\"" << lim.upper
                                                            << "\">: expected lower < upper");
    m.wrist_lower[k] = lim.lower;
    m.wrist_upper[k] = lim.upper;
  }
  ROBOSSIS_THROW_UNLESS(index[0] != index[1] && index[1] != index[2] && index[0] != index[2],
                        doc.source << ": joints 'wrist_1', 'wrist_2', 'wrist_3' turn about device axes " << index[0]
                                   << ", " << index[1] << ", " << index[2]
                                   << " (0 = x, 1 = y, 2 = z); expected three distinct axes");
  m.wrist.order = wrist_axis_order_from_indices(index[0], index[1], index[2]);
}

/// The gripper: handedness and largest opening from the grasp limit, finger radius L_g from its tip.
void read_grasp(const UrdfDocument& doc, Sigma7Model& m) {
  const urdf::Joint& grasp =
      joint_between(doc, "grasp", {urdf::Joint::REVOLUTE}, "handle", "grasp_finger", "the gripper");
  const JointLimits gl = require_limits(doc, grasp);
  if (gl.lower >= 0.0 && gl.upper > 0.0) {
    m.handedness = Handedness::kRight;
    m.grasp.max_opening = gl.upper;
  } else if (gl.upper <= 0.0 && gl.lower < 0.0) {
    m.handedness = Handedness::kLeft;
    m.grasp.max_opening = -gl.lower;
  } else {
    ROBOSSIS_THROW_UNLESS(false, doc.source << ": joint 'grasp' <limit lower=\"" << gl.lower << "\" upper=\""
                                            << gl.upper
                                            << "\">: expected [0, max] (right hand) or [-max, 0] (left hand)");
  }
  const urdf::Joint& tip = joint_between(doc, "grasp_finger_tip_mount", {urdf::Joint::FIXED}, "grasp_finger",
                                         "grasp_finger_tip", "the gripper finger radius L_g");
  const Vector3d ga = joint_axis(doc, grasp);
  const Vector3d pt = joint_origin(tip).position;
  m.grasp.finger_radius = (pt - pt.dot(ga) * ga).norm();
  ROBOSSIS_THROW_UNLESS(m.grasp.finger_radius > kLengthTol,
                        doc.source << ": joint 'grasp_finger_tip_mount' <origin xyz=\"" << pt.transpose()
                                   << "\"> lies on the grasp axis; expected the finger tip at L_g > 0 from it");
}

Sigma7Model build(const UrdfDocument& doc) {
  Sigma7Model m;
  read_mount(doc, m);
  read_delta(doc, m);
  read_wrist(doc, m);
  read_grasp(doc, m);
  try {
    m.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(doc.source + ": " + e.what());
  }
  return m;
}

}  // namespace

Sigma7Model load_sigma7(const std::string& path) { return build(read_urdf_file(path)); }

Sigma7Model load_sigma7_from_string(const std::string& xml, const std::string& source) {
  return build(read_urdf_string(xml, source));
}

std::string default_sigma7_urdf_path() { return data_file("sigma7.urdf"); }

Sigma7Model load_sigma7() { return load_sigma7(default_sigma7_urdf_path()); }

}  // namespace robossis
