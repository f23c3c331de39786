// Teleoperation: MapperOutput, TeleopMapper (paper eq. 1-2, Alg. 1) and the LOCK_* bit masks.
#include <cstdint>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis::python {

namespace {

void bind_mapper_output(py::module_& m) {
  py::class_<MapperOutput>(m, "MapperOutput",
                           "One mapper step: the robot target and how it was obtained (returned by "
                           "TeleopMapper.step_detailed; HapticSnapshot.mapper).")
      .def_property_readonly(
          "robot_position", [](const MapperOutput& o) { return to_numpy<3>(o.robot_position); },
          "Target P of {M} in {F} [m], numpy (3,).")
      .def_property_readonly(
          "robot_rotation", [](const MapperOutput& o) { return to_numpy(o.robot_rotation); },
          "Target rotation R_FM, numpy (3, 3).")
      .def_property_readonly(
          "linear_increment", [](const MapperOutput& o) { return to_numpy<3>(o.linear_increment); },
          "Applied translation increment [m] in {F}, numpy (3,).")
      .def_property_readonly(
          "angular_increment", [](const MapperOutput& o) { return to_numpy<3>(o.angular_increment); },
          "so3: applied axis-angle [rad] in {F}; paper: roll/pitch/yaw increment [rad]; numpy (3,).")
      .def_readonly("linear_scale", &MapperOutput::linear_scale, "S_v of eq. 2 (1 below the cap).")
      .def_readonly("angular_scale", &MapperOutput::angular_scale, "S_w of eq. 2.")
      .def_readonly("linear_capped", &MapperOutput::linear_capped,
                    "S_v < 1: the translation was slowed to the linear cap.")
      .def_readonly("angular_capped", &MapperOutput::angular_capped,
                    "S_w < 1: the rotation was slowed to the angular cap.")
      .def_readonly("guard_fraction", &MapperOutput::guard_fraction, "Fraction of the increment the guard let through.")
      .def_property_readonly(
          "status", [](const MapperOutput& o) { return to_string(o.status); },
          "'ok', 'clutched', 'not reset', 'invalid dt', 'invalid device input', 'unreachable: held', "
          "'unreachable: boundary' or 'device jump rejected'.")
      .def_property_readonly("ok", &MapperOutput::ok, "True when status is 'ok'.")
      .def_property_readonly(
          "refused", &MapperOutput::refused,
          "The step was refused ('not reset', 'invalid dt' or 'invalid device input'): the target did "
          "not move.")
      .def_property_readonly("guarded", &MapperOutput::guarded,
                             "The workspace guard held or shortened the target ('unreachable: held' or 'unreachable: "
                             "boundary').")
      .def("__repr__", [](const MapperOutput& o) {
        return std::string("MapperOutput(status='") + to_string(o.status) +
               "', robot_position=" + fmt(o.robot_position) + ", linear_scale=" + std::to_string(o.linear_scale) +
               ", angular_scale=" + std::to_string(o.angular_scale) + ")";
      });
}

void bind_teleop_mapper_steps(py::class_<TeleopMapper>& c) {
  c.def(py::init([](double v, double w, double scale, const std::string& mode) {
          ROBOSSIS_THROW_UNLESS(!std::isnan(v), "max_linear_velocity = nan m/s; expected > 0 (inf: no cap)");
          ROBOSSIS_THROW_UNLESS(!std::isnan(w), "max_angular_velocity = nan rad/s; expected > 0 (inf: no cap)");
          return TeleopMapper(v, w, scale, mode);
        }),
        "max_linear_velocity"_a, "max_angular_velocity"_a, "scale"_a = 1.0, "mode"_a = "so3",
        "TeleopMapper(max_linear_velocity [m/s] > 0, max_angular_velocity [rad/s] > 0 (inf: no cap), scale > 0, "
        "mode 'so3' | 'paper').")
      .def(
          "reset",
          [](TeleopMapper& t, const py::object& dp, const py::object& dr, const py::object& rp, const py::object& rr) {
            t.reset(vec3(dp, "device_position"), rotation3(dr, "device_rotation"), vec3(rp, "robot_position"),
                    rotation3(rr, "robot_rotation"));
          },
          "device_position"_a, "device_rotation"_a, "robot_position"_a, "robot_rotation"_a,
          "Anchor the mapping: the robot target becomes (robot_position [m], robot_rotation) and the next device "
          "increments are measured from (device_position [m], device_rotation).")
      .def(
          "step_detailed",
          [](TeleopMapper& t, const py::object& p, const py::object& R, double dt, const py::object& v,
             const py::object& w) {
            ROBOSSIS_THROW_UNLESS(t.is_reset(),
                                  "TeleopMapper.step_detailed: the mapper has no anchor; expected reset() first");
            ROBOSSIS_THROW_UNLESS(std::isfinite(dt) && dt > 0, "dt = " << dt << " s; expected a finite value > 0");
            const Vector3d pd = vec3(p, "device_position");
            const Matrix3d Rd = rotation3(R, "device_rotation");
            if (v.is_none() && w.is_none()) return t.step(pd, Rd, dt);
            const Twist V{v.is_none() ? Vector3d::Zero() : vec3(v, "device_linear_velocity"),
                          w.is_none() ? Vector3d::Zero() : vec3(w, "device_angular_velocity")};
            return t.step(pd, Rd, V, dt);
          },
          "device_position"_a, "device_rotation"_a, "dt"_a, "device_linear_velocity"_a = py::none(),
          "device_angular_velocity"_a = py::none(),
          "One step from the device pose (position [m] (3,), rotation (3, 3)) after dt [s] > 0; returns "
          "MapperOutput. With a device twist (velocities in {D}) paper mode takes |v|, |w| from it. ValueError before "
          "reset().")
      .def(
          "step",
          [](TeleopMapper& t, const py::object& p, const py::object& R, double dt) {
            ROBOSSIS_THROW_UNLESS(t.is_reset(), "TeleopMapper.step: the mapper has no anchor; expected reset() first");
            ROBOSSIS_THROW_UNLESS(std::isfinite(dt) && dt > 0, "dt = " << dt << " s; expected a finite value > 0");
            const MapperOutput o = t.step(vec3(p, "device_position"), rotation3(R, "device_rotation"), dt);
            return py::make_tuple(to_numpy<3>(o.robot_position), to_numpy(o.robot_rotation));
          },
          "device_position"_a, "device_rotation"_a, "dt"_a,
          "One step; returns (robot_position [m] (3,), robot_rotation (3, 3)). See step_detailed for the status. "
          "ValueError before reset().");
}

void bind_teleop_mapper_settings(py::class_<TeleopMapper>& c) {
  c.def(
       "set_registration", [](TeleopMapper& t, const py::object& R) { t.set_registration(rotation3(R, "R_FD")); },
       "R_FD"_a, "Registration R_FD (3, 3): device directions in the robot frame (v_F = R_FD v_D).")
      .def(
          "set_locks",
          [](TeleopMapper& t, const IntArg& mask) { t.set_locks(int_value<std::uint8_t>(mask, "mask", 0, 63)); },
          "mask"_a, "Bit mask of locked components in {F}: 1 x, 2 y, 4 z, 8 rx, 16 ry, 32 rz (LOCK_* constants).")
      .def("set_clutch", &TeleopMapper::set_clutch, "engaged"_a,
           "Clutch: engaged -> the robot holds, the anchor follows.")
      .def(
          "set_workspace_guard",
          [](TeleopMapper& t, const RobossisModel& model, const std::string& mode) {
            t.set_workspace_guard(model, workspace_guard_mode_from_string(mode));
          },
          "model"_a, "mode"_a = "boundary",
          "Refuse unreachable targets using the robot's IK: 'hold' (last reachable), 'boundary' (farthest reachable "
          "along the increment) or 'off'.")
      .def("set_scale", &TeleopMapper::set_scale, "scale"_a, "Motion scale (> 0) of the translation.")
      .def("set_rotation_scale", &TeleopMapper::set_rotation_scale, "scale"_a, "Scale (> 0) of the rotation increment.")
      .def("set_max_velocities", &TeleopMapper::set_max_velocities, "max_linear_velocity"_a, "max_angular_velocity"_a,
           "Caps [m/s], [rad/s] (> 0; inf: no cap).")
      .def(
          "set_mode", [](TeleopMapper& t, const std::string& mode) { t.set_mode(mapper_mode_from_string(mode)); },
          "mode"_a, "'so3' or 'paper' (never moves the robot).")
      .def_property_readonly(
          "robot_position", [](const TeleopMapper& t) { return to_numpy<3>(t.robot_position()); },
          "Current robot target: position P of {M} in {F} [m], numpy (3,).")
      .def_property_readonly(
          "robot_rotation", [](const TeleopMapper& t) { return to_numpy(t.robot_rotation()); },
          "Current robot target rotation R_FM, numpy (3, 3).")
      .def_property_readonly(
          "registration", [](const TeleopMapper& t) { return to_numpy(t.registration()); },
          "Registration R_FD, numpy (3, 3): v_F = R_FD v_D (forces go back with R_FD^T).")
      .def_property_readonly("scale", &TeleopMapper::scale,
                             "Motion scale of the translation: robot increment = scale * registered device increment.")
      .def_property_readonly("rotation_scale", &TeleopMapper::rotation_scale,
                             "Scale of the rotation increment (1: rotations reproduced 1:1).")
      .def_property_readonly("max_linear_velocity", &TeleopMapper::max_linear_velocity,
                             "Cap on the robot target's linear speed [m/s] (inf: no cap).")
      .def_property_readonly("max_angular_velocity", &TeleopMapper::max_angular_velocity,
                             "Cap on the robot target's angular speed [rad/s] (inf: no cap).")
      .def_property_readonly(
          "mode", [](const TeleopMapper& t) { return std::string(to_string(t.mode())); }, "'so3' or 'paper'.")
      .def_property_readonly(
          "locks", [](const TeleopMapper& t) { return static_cast<int>(t.locks()); },
          "Bit mask of the locked components in {F} (LOCK_* constants).")
      .def_property_readonly(
          "workspace_guard", [](const TeleopMapper& t) { return std::string(to_string(t.workspace_guard())); },
          "'off', 'hold' or 'boundary' (see set_workspace_guard).")
      .def_property_readonly("clutched", &TeleopMapper::clutched, "True while the clutch is engaged (the robot holds).")
      .def_property_readonly("is_reset", &TeleopMapper::is_reset,
                             "True once reset() anchored the mapping (step() needs it).")
      .def("__repr__", [](const TeleopMapper& t) {
        std::ostringstream s;
        s << "TeleopMapper(max_linear_velocity=" << t.max_linear_velocity()
          << ", max_angular_velocity=" << t.max_angular_velocity() << ", scale=" << t.scale() << ", mode='"
          << to_string(t.mode()) << "')";
        return s.str();
      });
}

void bind_teleop_mapper(py::module_& m) {
  py::class_<TeleopMapper> c(m, "TeleopMapper",
                             "Scaled, velocity-capped incremental mapping from the device pose to the robot target "
                             "(paper eq. 1-2 in mode 'paper'; SO(3)-correct rotation increments in mode 'so3').");
  bind_teleop_mapper_steps(c);
  bind_teleop_mapper_settings(c);
}

}  // namespace

void bind_teleop(py::module_& m) {
  bind_mapper_output(m);

  bind_teleop_mapper(m);
  m.attr("LOCK_X") = int(kLockX);
  m.attr("LOCK_Y") = int(kLockY);
  m.attr("LOCK_Z") = int(kLockZ);
  m.attr("LOCK_RX") = int(kLockRotX);
  m.attr("LOCK_RY") = int(kLockRotY);
  m.attr("LOCK_RZ") = int(kLockRotZ);
  m.attr("LOCK_TRANSLATION") = int(kLockTranslation);
  m.attr("LOCK_ROTATION") = int(kLockRotation);
}

}  // namespace robossis::python
