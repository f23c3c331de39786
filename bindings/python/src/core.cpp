// Core types: Pose (X_AB), Twist [v; w], Wrench [f; tau], rotation checks and the SO(3) exp/log.
#include <sstream>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"

namespace robossis::python {

namespace {

void bind_pose(py::module_& m) {
  py::class_<Pose>(m, "Pose",
                   "Rigid pose X_AB: the pose of frame B measured and expressed in frame A. A point p_B maps to A "
                   "as p_A = rotation @ p_B + position. Composition X_AC = X_AB * X_BC.")
      .def(py::init([](const py::object& position, const py::object& rotation) {
             const Vector3d p = position.is_none() ? Vector3d::Zero() : vec3(position, "position");
             const Matrix3d R = rotation.is_none() ? Matrix3d::Identity() : rotation3(rotation, "rotation");
             return Pose{p, R};
           }),
           "position"_a = py::none(), "rotation"_a = py::none(),
           "Pose(position=(0,0,0) [m] (3,), rotation=I (3,3) orthonormal, det +1 within 1e-9). Raises "
           "ValueError on a wrong shape/dtype, NaN/Inf or a non-rotation.")
      .def_static("identity", &Pose::identity, "The identity pose.")
      .def_static(
          "from_quaternion",
          [](const py::object& position, const py::object& quaternion) {
            const Eigen::Vector4d q = vecn<4>(quaternion, "quaternion");
            return Pose::from_quaternion(vec3(position, "position"), Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                                         "pose");
          },
          "position"_a, "quaternion"_a,
          "Pose from a position [m] (3,) and a quaternion (w, x, y, z) (4,), normalised here; ValueError if the "
          "quaternion has zero norm.")
      .def_property_readonly(
          "position", [](const Pose& X) { return to_numpy<3>(X.position); },
          "Origin of B in A [m], numpy (3,) (a copy).")
      .def_property_readonly(
          "rotation", [](const Pose& X) { return to_numpy(X.rotation); },
          "R_AB, numpy (3, 3) (a copy); columns are B's axes in A.")
      .def(
          "quaternion",
          [](const Pose& X) {
            const Eigen::Quaterniond q = X.quaternion();
            return to_numpy<4>(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
          },
          "Rotation as a unit quaternion (w, x, y, z), numpy (4,).")
      .def(
          "matrix",
          [](const Pose& X) {
            py::array_t<double> out({4, 4});
            auto a = out.mutable_unchecked<2>();
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) a(i, j) = 0.0;
            for (int i = 0; i < 3; ++i) {
              for (int j = 0; j < 3; ++j) a(i, j) = X.rotation(i, j);
              a(i, 3) = X.position[i];
            }
            a(3, 3) = 1.0;
            return out;
          },
          "Homogeneous 4x4 transform [[R, p], [0, 1]], numpy (4, 4).")
      .def("inverse", &Pose::inverse, "X_BA from X_AB.")
      .def("__mul__", &Pose::operator*, "X_BC"_a, "Composition X_AC = X_AB * X_BC.")
      .def(
          "transform_point",
          [](const Pose& X, const py::object& p) { return to_numpy<3>(X.transform_point(vec3(p, "p_B"))); }, "p_B"_a,
          "Point p_B [m] (3,) given in B, returned in A: R p_B + position.")
      .def(
          "transform_vector",
          [](const Pose& X, const py::object& v) { return to_numpy<3>(X.transform_vector(vec3(v, "v_B"))); }, "v_B"_a,
          "Direction v_B (3,) given in B, returned in A: R v_B.")
      .def("__repr__", [](const Pose& X) {
        return "Pose(position=" + fmt(X.position) + ", rotation=" + fmt_rot(X.rotation) + ")";
      });
}

void bind_spatial(py::module_& m) {
  py::class_<Twist>(m, "Twist",
                    "Twist [v; w]: linear velocity v [m/s] of the frame origin and angular velocity w "
                    "[rad/s], both expressed in the frame named by the variable.")
      .def(py::init([](const py::object& linear, const py::object& angular) {
             return Twist{linear.is_none() ? Vector3d::Zero() : vec3(linear, "linear"),
                          angular.is_none() ? Vector3d::Zero() : vec3(angular, "angular")};
           }),
           "linear"_a = py::none(), "angular"_a = py::none(), "Twist(linear [m/s] (3,), angular [rad/s] (3,)).")
      .def_static(
          "from_vector", [](const py::object& x) { return Twist::from_vector(vecn<6>(x, "x")); }, "x"_a,
          "From a 6-vector [v; w] (6,).")
      .def_property_readonly(
          "linear", [](const Twist& t) { return to_numpy<3>(t.linear); }, "v [m/s], numpy (3,).")
      .def_property_readonly(
          "angular", [](const Twist& t) { return to_numpy<3>(t.angular); }, "w [rad/s], numpy (3,).")
      .def(
          "vector", [](const Twist& t) { return to_numpy<6>(t.vector()); }, "[v; w] as numpy (6,).")
      .def("__repr__",
           [](const Twist& t) { return "Twist(linear=" + fmt(t.linear) + ", angular=" + fmt(t.angular) + ")"; });

  py::class_<Wrench>(m, "Wrench", "Wrench [f; tau]: force f [N] and torque tau [N m] about a stated reference point.")
      .def(py::init([](const py::object& force, const py::object& torque) {
             return Wrench{force.is_none() ? Vector3d::Zero() : vec3(force, "force"),
                           torque.is_none() ? Vector3d::Zero() : vec3(torque, "torque")};
           }),
           "force"_a = py::none(), "torque"_a = py::none(), "Wrench(force [N] (3,), torque [N m] (3,)).")
      .def_static(
          "from_vector", [](const py::object& x) { return Wrench::from_vector(vecn<6>(x, "x")); }, "x"_a,
          "From a 6-vector [f; tau] (6,).")
      .def_property_readonly(
          "force", [](const Wrench& w) { return to_numpy<3>(w.force); }, "f [N], numpy (3,).")
      .def_property_readonly(
          "torque", [](const Wrench& w) { return to_numpy<3>(w.torque); }, "tau [N m], numpy (3,).")
      .def(
          "vector", [](const Wrench& w) { return to_numpy<6>(w.vector()); }, "[f; tau] as numpy (6,).")
      .def("power", &Wrench::power, "twist"_a, "Power [W] on a twist expressed in the same frame about the same point.")
      .def("__repr__",
           [](const Wrench& w) { return "Wrench(force=" + fmt(w.force) + ", torque=" + fmt(w.torque) + ")"; });
}

void bind_rotation(py::module_& m) {
  m.attr("ROTATION_TOLERANCE") = kRotationTolerance;
  m.def(
      "is_rotation",
      [](const py::object& R, double tol) { return is_rotation(mat3(R, "R"), finite_scalar(tol, "tol", "")); }, "R"_a,
      "tol"_a = kRotationTolerance,
      "True when R (3, 3) is orthonormal with det +1 within tol (max |R^T R - I| and |det R - 1|). R must be "
      "finite (NaN/Inf: ValueError).");
  m.def(
      "validate_rotation",
      [](const py::object& R, const std::string& name) { validate_rotation(mat3(R, name.c_str()), name); }, "R"_a,
      "name"_a = "R", "Raise ValueError naming `name` unless R (3, 3) is a rotation within 1e-9.");
  m.def(
      "so3_exp", [](const py::object& w) { return to_numpy(so3_exp(vec3(w, "w"))); }, "w"_a,
      "SO(3) exponential: rotation (3, 3) by angle |w| [rad] about w/|w|; w is an axis-angle vector (3,).");
  m.def(
      "so3_log", [](const py::object& R) { return to_numpy<3>(so3_log(rotation3(R, "R"))); }, "R"_a,
      "SO(3) logarithm: axis-angle vector w (3,) with |w| in [0, pi] and so3_exp(w) = R (R a rotation (3, 3)).");
  m.def(
      "hat", [](const py::object& w) { return to_numpy(hat(vec3(w, "w"))); }, "w"_a,
      "Skew-symmetric matrix [w]x (3, 3) with [w]x v = w x v.");
}

}  // namespace

void bind_core(py::module_& m) {
  bind_pose(m);
  bind_spatial(m);
  bind_rotation(m);
}

}  // namespace robossis::python
