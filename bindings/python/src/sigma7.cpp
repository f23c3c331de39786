// Sigma.7 leader model: loader, delta FK/IK/Jacobian/torques, wrist FK/IK/Jacobian, grasp, device state
// conversions, workspace radius. Positions are in the device frame {D} (origin = workspace centre).
#include <sstream>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "robossis/sigma7.hpp"

namespace robossis::python {
namespace {

std::string path_arg(const py::object& path) {
  if (path.is_none()) return default_sigma7_urdf_path();
  return path_string(path, "path");
}

std::string hand(Handedness h) { return to_string(h); }

}  // namespace

namespace {

void bind_delta_results(py::module_& m) {
  py::class_<DeltaFkResult>(m, "DeltaFkResult",
                            "Delta forward kinematics result, position in {D} (returned by Sigma7Model.delta_fk).")
      .def_property_readonly("ok", &DeltaFkResult::ok, "True when status is 'ok' (an assembly exists for the angles).")
      .def_property_readonly(
          "status", [](const DeltaFkResult& r) { return to_string(r.status); },
          "'ok', 'no_solution' (the arms cannot close), 'degenerate' or 'invalid_input' (an angle "
          "not finite or beyond one turn).")
      .def_property_readonly(
          "position", [](const DeltaFkResult& r) { return to_numpy<3>(r.position); },
          "Effector position [m] in {D}, numpy (3,); zero unless ok.")
      .def_readonly("h_squared", &DeltaFkResult::h_squared,
                    "h^2 [m^2] of the trilateration; -> 0 at the direct singularity.")
      .def("__repr__", [](const DeltaFkResult& r) {
        return std::string("DeltaFkResult(ok=") + (r.ok() ? "True" : "False") + ", status='" + to_string(r.status) +
               "', position=" + fmt(r.position) + ")";
      });

  py::class_<DeltaIkResult>(m, "DeltaIkResult",
                            "Delta inverse kinematics result, elbow-out branch (returned by Sigma7Model.delta_ik).")
      .def_property_readonly("ok", &DeltaIkResult::ok, "True when every arm reaches the position within its limits.")
      .def_property_readonly(
          "status", [](const DeltaIkResult& r) { return to_string(r.status); },
          "'ok', 'unreachable' (angles are the closest approach), 'joint_limit' or 'invalid_input' "
          "(a non-finite position).")
      .def_property_readonly(
          "angles", [](const DeltaIkResult& r) { return to_numpy<3>(r.angles); },
          "Delta joint angles q [rad], numpy (3,); always finite.")
      .def_readonly("arm", &DeltaIkResult::arm, "First failing arm 0..2, -1 when ok.")
      .def("__repr__", [](const DeltaIkResult& r) {
        return std::string("DeltaIkResult(ok=") + (r.ok() ? "True" : "False") + ", status='" + to_string(r.status) +
               "', angles=" + fmt(r.angles) + ", arm=" + std::to_string(r.arm) + ")";
      });

  py::class_<DeltaJacobianResult>(m, "DeltaJacobianResult",
                                  "Delta Jacobian with its singularity measures (returned by "
                                  "Sigma7Model.delta_jacobian_detailed).")
      .def_property_readonly("ok", &DeltaJacobianResult::ok,
                             "True when J is valid: the configuration exists and is not at a direct singularity.")
      .def_property_readonly(
          "J", [](const DeltaJacobianResult& r) { return to_numpy(r.J); },
          "p_dot = J q_dot [m/rad] in {D}, numpy (3, 3); zero unless ok.")
      .def_property_readonly(
          "position", [](const DeltaJacobianResult& r) { return to_numpy<3>(r.position); },
          "Effector position [m] in {D} where J was evaluated, numpy (3,).")
      .def_readonly("direct_measure", &DeltaJacobianResult::direct_measure,
                    "det A / L_b^3 (unitless, |value| <= 1); 0 at the direct singularity.")
      .def_property_readonly(
          "inverse_measure", [](const DeltaJacobianResult& r) { return to_numpy<3>(r.inverse_measure); },
          "Per arm B_ii / (L_a L_b) (unitless, in [-1, 1]), numpy (3,); 0 at an inverse singularity.")
      .def_readonly("direct_singular", &DeltaJacobianResult::direct_singular,
                    "|direct_measure| is below the singularity tolerance; J is then zero.")
      .def_readonly("inverse_singular", &DeltaJacobianResult::inverse_singular,
                    "Some |inverse_measure[i]| is below the singularity tolerance; J is then rank deficient.")
      .def("__repr__", [](const DeltaJacobianResult& r) {
        return std::string("DeltaJacobianResult(ok=") + (r.ok() ? "True" : "False") + ", J=" + fmt_rot(r.J) + ")";
      });

  py::class_<DeltaTorquesResult>(m, "DeltaTorquesResult",
                                 "Delta joint torques tau = J^T F (returned by Sigma7Model.delta_joint_torques).")
      .def_property_readonly("ok", &DeltaTorquesResult::ok,
                             "True when the configuration exists and J is available (not direct singular).")
      .def_property_readonly(
          "torques", [](const DeltaTorquesResult& r) { return to_numpy<3>(r.torques); },
          "Joint torques tau [N m] per delta joint, numpy (3,); zero unless ok.")
      .def_readonly("direct_singular", &DeltaTorquesResult::direct_singular,
                    "J is unavailable (det A near 0); torques are then zero.")
      .def("__repr__", [](const DeltaTorquesResult& r) {
        return std::string("DeltaTorquesResult(ok=") + (r.ok() ? "True" : "False") + ", torques=" + fmt(r.torques) +
               ")";
      });
}

void bind_wrist_and_state_results(py::module_& m) {
  py::class_<WristIkResult>(m, "WristIkResult",
                            "Wrist inverse kinematics with gimbal / limit status (returned by "
                            "Sigma7Model.wrist_ik_detailed).")
      .def_property_readonly("ok", &WristIkResult::ok, "True when status is 'ok'.")
      .def_property_readonly(
          "status", [](const WristIkResult& r) { return to_string(r.status); },
          "'ok', 'gimbal' (axes 1 and 3 aligned: q_3 = 0, q_1 carries the rotation), 'joint_limit' "
          "or 'invalid_input' (a non-finite rotation).")
      .def_property_readonly(
          "angles", [](const WristIkResult& r) { return to_numpy<3>(r.angles); },
          "Wrist joint angles q [rad], numpy (3,); always finite.")
      .def_readonly("joint", &WristIkResult::joint, "First wrist joint out of range (0..2), -1 if none.")
      .def("__repr__", [](const WristIkResult& r) {
        return std::string("WristIkResult(ok=") + (r.ok() ? "True" : "False") + ", status='" + to_string(r.status) +
               "', angles=" + fmt(r.angles) + ")";
      });

  py::class_<Sigma7StateResult>(m, "Sigma7StateResult",
                                "Device state (pose in {D} + gripper) from the 7 joint angles (returned by "
                                "Sigma7Model.state_from_joints).")
      .def_property_readonly("ok", &Sigma7StateResult::ok, "True when status is 'ok'.")
      .def_property_readonly(
          "status", [](const Sigma7StateResult& r) { return to_string(r.status); },
          "Delta FK status (as DeltaFkResult.status), or 'joint_limit' when a joint is outside "
          "the model's limits (the state is then still the FK of the joints).")
      .def_property_readonly(
          "position", [](const Sigma7StateResult& r) { return to_numpy<3>(r.state.pose.position); },
          "Handle position [m] in {D}, numpy (3,).")
      .def_property_readonly(
          "rotation", [](const Sigma7StateResult& r) { return to_numpy(r.state.pose.rotation); },
          "Handle rotation in {D}, numpy (3, 3).")
      .def_property_readonly(
          "pose", [](const Sigma7StateResult& r) { return r.state.pose; }, "X_DH as a Pose.")
      .def_property_readonly(
          "gripper_angle", [](const Sigma7StateResult& r) { return r.state.gripper_angle; },
          "Signed gripper angle [rad].")
      .def_property_readonly(
          "gripper_gap", [](const Sigma7StateResult& r) { return r.state.gripper_gap; },
          "Gap between the gripper fingers [m].")
      .def("__repr__", [](const Sigma7StateResult& r) {
        return std::string("Sigma7StateResult(ok=") + (r.ok() ? "True" : "False") +
               ", position=" + fmt(r.state.pose.position) + ", gripper_angle=" + std::to_string(r.state.gripper_angle) +
               ")";
      });

  py::class_<Sigma7JointsResult>(m, "Sigma7JointsResult",
                                 "The 7 joint angles for a handle pose and gripper angle (returned by "
                                 "Sigma7Model.joints_from_state).")
      .def_property_readonly("ok", &Sigma7JointsResult::ok,
                             "True when the delta arms and the wrist reach the pose (the gripper does not enter).")
      .def_property_readonly(
          "joints", [](const Sigma7JointsResult& r) { return to_numpy<7>(r.joints); },
          "(q0..q2 delta, q3..q5 wrist, q6 gripper) [rad], numpy (7,).")
      .def_property_readonly(
          "delta_status", [](const Sigma7JointsResult& r) { return to_string(r.delta_status); },
          "Delta IK status (as DeltaIkResult.status).")
      .def_readonly("arm", &Sigma7JointsResult::arm, "Failing delta arm 0..2, -1 if none.")
      .def_property_readonly(
          "wrist_status", [](const Sigma7JointsResult& r) { return to_string(r.wrist_status); },
          "Wrist IK status (as WristIkResult.status).")
      .def_readonly("wrist_joint", &Sigma7JointsResult::wrist_joint, "Wrist joint 0..2 out of range, -1 if none.")
      .def_property_readonly(
          "gripper_status", [](const Sigma7JointsResult& r) { return to_string(r.gripper_status); },
          "'ok', or 'clamped to the hand's range' when the gripper angle was outside it (joints[6] "
          "is then the nearer stop). ok covers the arm and the wrist only.")
      .def("__repr__", [](const Sigma7JointsResult& r) {
        return std::string("Sigma7JointsResult(ok=") + (r.ok() ? "True" : "False") + ", joints=" + fmt(r.joints) +
               ", gripper_status='" + to_string(r.gripper_status) + "')";
      });
}

void bind_sigma7_model_geometry(py::class_<Sigma7Model>& c) {
  c.def_property_readonly(
       "handedness", [](const Sigma7Model& s) { return hand(s.handedness); }, "'right' or 'left'.")
      .def_property_readonly(
          "workspace_centre", [](const Sigma7Model& s) { return to_numpy<3>(s.workspace_centre); },
          "Workspace centre c_0 (the origin of {D}) in the delta frame [m], numpy (3,).")
      .def_property_readonly(
          "delta_to_device", [](const Sigma7Model& s) { return to_numpy(s.delta_to_device); },
          "Rotation M from the delta frame to {D}: p_dev = M (p_delta - c_0), numpy (3, 3).")
      .def_property_readonly(
          "delta_lower", [](const Sigma7Model& s) { return to_numpy<3>(s.delta_lower); },
          "Lower motor-angle limit per delta arm [rad], numpy (3,).")
      .def_property_readonly(
          "delta_upper", [](const Sigma7Model& s) { return to_numpy<3>(s.delta_upper); },
          "Upper motor-angle limit per delta arm [rad], numpy (3,).")
      .def_property_readonly(
          "wrist_lower", [](const Sigma7Model& s) { return to_numpy<3>(s.wrist_lower); },
          "Lower wrist joint limits [rad], numpy (3,).")
      .def_property_readonly(
          "wrist_upper", [](const Sigma7Model& s) { return to_numpy<3>(s.wrist_upper); },
          "Upper wrist joint limits [rad], numpy (3,).")
      .def_property_readonly(
          "grasp_range", [](const Sigma7Model& s) { return py::make_tuple(s.grasp_lower(), s.grasp_upper()); },
          "(lower, upper) gripper angle [rad] for this hand.")
      .def_property_readonly(
          "geometry",
          [](const Sigma7Model& s) {
            py::dict d;
            d["base_radius"] = s.delta.base_radius();
            d["effector_radius"] = s.delta.effector_radius();
            d["upper_arm"] = s.delta.upper_arm();
            d["forearm"] = s.delta.forearm();
            d["arm_angles"] = to_numpy<3>(Vector3d(s.delta.arm_angles()));
            d["finger_radius"] = s.grasp.finger_radius;
            return d;
          },
          "Delta geometry R_B, r_E, L_a, L_b [m], arm angles [rad], finger radius L_g [m] (dict).");
}

void bind_sigma7_model_kinematics(py::class_<Sigma7Model>& c) {
  c.def(
       "delta_fk", [](const Sigma7Model& s, const py::object& q) { return s.delta_fk(vec3(q, "angles")); }, "angles"_a,
       "Delta FK: joint angles q [rad] (3,) -> DeltaFkResult (.ok, .position [m] in {D}). No limit check.")
      .def(
          "delta_ik", [](const Sigma7Model& s, const py::object& p) { return s.delta_ik(vec3(p, "position")); },
          "position"_a, "Delta IK (elbow-out): position [m] (3,) in {D} -> DeltaIkResult (.ok, .angles [rad], .arm).")
      .def(
          "delta_jacobian",
          [](const Sigma7Model& s, const py::object& q) { return to_numpy(s.delta_jacobian(vec3(q, "angles"))); },
          "angles"_a, "J (3, 3) [m/rad] with p_dot = J q_dot in {D}; zero where no configuration exists.")
      .def(
          "delta_jacobian_detailed",
          [](const Sigma7Model& s, const py::object& q) { return s.delta_jacobian_detailed(vec3(q, "angles")); },
          "angles"_a, "Delta Jacobian at joint angles [rad] (3,) with its singularity measures (DeltaJacobianResult).")
      .def(
          "delta_joint_torques",
          [](const Sigma7Model& s, const py::object& q, const py::object& f) {
            return s.delta_joint_torques(vec3(q, "angles"), vec3(f, "force"));
          },
          "angles"_a, "force"_a,
          "Joint torques tau = J^T F [N m] for joint angles [rad] (3,) and an effector force F [N] (3,) in {D} "
          "(DeltaTorquesResult).")
      .def(
          "wrist_fk", [](const Sigma7Model& s, const py::object& q) { return to_numpy(s.wrist_fk(vec3(q, "angles"))); },
          "angles"_a, "Handle rotation (3, 3) in {D} for wrist angles [rad] (3,).")
      .def(
          "wrist_ik",
          [](const Sigma7Model& s, const py::object& R) { return to_numpy<3>(s.wrist_ik(rotation3(R, "rotation"))); },
          "rotation"_a, "Wrist angles [rad] (3,) for a handle rotation (3, 3) in {D} (cos q_2 >= 0 branch).")
      .def(
          "wrist_ik_detailed",
          [](const Sigma7Model& s, const py::object& R) { return s.wrist_ik_detailed(rotation3(R, "rotation")); },
          "rotation"_a,
          "As wrist_ik for a handle rotation (3, 3) in {D}, with gimbal and joint-limit status (WristIkResult).")
      .def(
          "wrist_jacobian",
          [](const Sigma7Model& s, const py::object& q) { return to_numpy(s.wrist_jacobian(vec3(q, "angles"))); },
          "angles"_a, "Wrist Jacobian (3, 3) at wrist angles [rad] (3,): omega [rad/s] in {D} = J_w q_dot.");
}

void bind_sigma7_model_device_state(py::class_<Sigma7Model>& c) {
  c.def(
       "grasp_gap", [](const Sigma7Model& s, double a) { return s.grasp_gap(finite_scalar(a, "angle", "rad")); },
       "angle"_a, "Gripper gap [m] for a signed gripper angle [rad].")
      .def(
          "grasp_angle", [](const Sigma7Model& s, double g) { return s.grasp_angle(finite_scalar(g, "gap", "m")); },
          "gap"_a, "Signed gripper angle [rad] for a gap [m].")
      .def(
          "state_from_joints",
          [](const Sigma7Model& s, const py::object& joints) {
            return state_from_joints(s, vecn<7>(joints, "joints"));
          },
          "joints"_a,
          "Device state (pose in {D} + gripper) for the 7 joint angles [rad] (7,) (SDK order): Sigma7StateResult.")
      .def(
          "joints_from_state",
          [](const Sigma7Model& s, const py::object& position, const py::object& rotation, double gripper_angle) {
            return joints_from_state(s, Pose{vec3(position, "position"), rotation3(rotation, "rotation")},
                                     finite_scalar(gripper_angle, "gripper_angle", "rad"));
          },
          "position"_a, "rotation"_a, "gripper_angle"_a = 0.0,
          "The 7 joint angles for a handle pose (position [m] (3,), rotation (3, 3)) in {D} and a gripper angle [rad] "
          "(Sigma7JointsResult).")
      .def(
          "delta_condition_at",
          [](const Sigma7Model& s, const py::object& p) { return delta_condition_at(s, vec3(p, "position")); },
          "position"_a, "2-norm condition number of the delta Jacobian at a device position [m] (inf if invalid).")
      .def(
          "reachable_workspace_radius",
          [](const Sigma7Model& s, double max_condition, const IntArg& directions_arg) {
            const int directions = int_value<int>(directions_arg, "directions", 1, std::numeric_limits<int>::max());
            finite_scalar(max_condition, "max_condition", "");
            WorkspaceRadiusResult r;
            {
              py::gil_scoped_release release;
              r = reachable_workspace_radius(s, max_condition, directions);
            }
            return py::make_tuple(r.radius, to_numpy<3>(r.limiting_direction));
          },
          "max_condition"_a = 4.0, "directions"_a = 2000,
          "Radius [m] of the ball around the workspace centre where the delta Jacobian's condition number stays "
          "<= max_condition; returns (radius, limiting_direction (3,)). GIL released.")
      .def("mirrored", &Sigma7Model::mirrored, "The mirror-image device (left <-> right).")
      .def("__repr__", [](const Sigma7Model& s) { return "Sigma7Model(handedness='" + hand(s.handedness) + "')"; });
}

void bind_sigma7_model(py::module_& m) {
  py::class_<Sigma7Model> c(m, "Sigma7Model",
                            "Sigma.7 delta + wrist + grasp model. Positions in the device frame {D}: x toward the "
                            "operator, y right, z up, origin at the workspace centre. Load with load_sigma7().");
  bind_sigma7_model_geometry(c);
  bind_sigma7_model_kinematics(c);
  bind_sigma7_model_device_state(c);
}

void bind_sigma7_loaders(py::module_& m) {
  m.def(
      "load_sigma7",
      [](const py::object& path) {
        const std::string p = path_arg(path);
        set_last_path(p);
        Sigma7Model model = load_sigma7(p);
        set_last_path("");
        return model;
      },
      "path"_a = py::none(),
      "Load the Sigma.7 model from a URDF file (None: the bundled urdf/sigma7.urdf). FileNotFoundError when "
      "the file does not exist; ValueError naming the element for malformed content.");
  m.def(
      "load_sigma7_from_string",
      [](const std::string& xml, const std::string& source) { return load_sigma7_from_string(xml, source); }, "xml"_a,
      "source"_a = "<string>", "Load the Sigma.7 model from URDF text; ValueError for malformed content.");
  m.def("default_sigma7_urdf_path", &default_sigma7_urdf_path, "Path of the bundled sigma7.urdf.");
}

}  // namespace

void bind_sigma7(py::module_& m) {
  bind_delta_results(m);
  bind_wrist_and_state_results(m);
  bind_sigma7_model(m);
  bind_sigma7_loaders(m);
}

}  // namespace robossis::python
