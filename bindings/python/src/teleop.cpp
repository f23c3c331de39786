// Teleoperation and simulation: TeleopMapper, device scripts, SimulatedSigma7 (scripts, hand model, fault
// injection), HapticLoop (tick by tick, or run N ticks in C++ with the GIL released) and the session
// recorder (numpy arrays with the CSV's column names, CSV, summary, Fig. 5C tracking error).
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/session/loop_runner.hpp"
#include "robossis/session/session_recorder.hpp"
#include "robossis/teleop/mapper.hpp"

namespace robossis::python {
namespace {

WorkspaceGuardMode guard_mode(const std::string& s) {
  if (s == "off") return WorkspaceGuardMode::kOff;
  if (s == "hold") return WorkspaceGuardMode::kHold;
  if (s == "boundary") return WorkspaceGuardMode::kBoundary;
  ROBOSSIS_THROW_UNLESS(false, "guard mode = '" << s << "'; expected 'off', 'hold' or 'boundary'");
  return WorkspaceGuardMode::kOff;
}

const char* to_string(WorkspaceGuardMode g) {
  switch (g) {
    case WorkspaceGuardMode::kOff: return "off";
    case WorkspaceGuardMode::kHold: return "hold";
    case WorkspaceGuardMode::kBoundary: return "boundary";
  }
  return "?";
}

SimulatedFault fault_from(const std::string& s) {
  if (s == "none") return SimulatedFault::kNone;
  if (s == "freeze") return SimulatedFault::kFreeze;
  if (s == "disconnect") return SimulatedFault::kDisconnect;
  if (s == "nan" || s == "non_finite") return SimulatedFault::kNonFinite;
  ROBOSSIS_THROW_UNLESS(false, "fault = '" << s << "'; expected 'none', 'freeze', 'disconnect' or 'nan'");
  return SimulatedFault::kNone;
}

const char* to_string(SimulatedFault f) {
  switch (f) {
    case SimulatedFault::kNone: return "none";
    case SimulatedFault::kFreeze: return "freeze";
    case SimulatedFault::kDisconnect: return "disconnect";
    case SimulatedFault::kNonFinite: return "nan";
  }
  return "?";
}

Pose pose_arg(const py::object& obj, const char* name, const Pose& fallback) {
  if (obj.is_none()) return fallback;
  if (py::isinstance<Pose>(obj)) return obj.cast<Pose>();
  ROBOSSIS_THROW_UNLESS(false, name << ": expected a robossis.Pose or None, got "
                                    << py::str(py::type::of(obj)).cast<std::string>());
  return fallback;
}

double positive(double x, const char* name, const char* unit) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(x) && x > 0, name << " = " << x << " " << unit << "; expected a finite value > 0");
  return x;
}

py::tuple sample_tuple(const DeviceScript& s, double t) {
  ScriptSample out;
  s.sample(t, out);
  return py::make_tuple(to_numpy<3>(out.X_DH.position), to_numpy(out.X_DH.rotation), out.gripper_angle, out.buttons);
}

py::dict counters_dict(const LoopCounters& c) {
  py::dict d;
  d["ticks"] = c.ticks;
  d["linear_capped"] = c.linear_capped;
  d["angular_capped"] = c.angular_capped;
  d["capped"] = c.capped;
  d["guard"] = c.guard;
  d["ik_refusals"] = c.ik_refusals;
  d["clutched"] = c.clutched;
  d["stale"] = c.stale;
  d["non_finite"] = c.non_finite;
  d["device_errors"] = c.device_errors;
  d["fk_failures"] = c.fk_failures;
  d["force_saturated"] = c.force_saturated;
  d["torque_saturated"] = c.torque_saturated;
  d["contact"] = c.contact;
  d["jumps"] = c.jumps;
  d["force_slew_limited"] = c.force_slew_limited;
  d["torque_slew_limited"] = c.torque_slew_limited;
  d["coherence_kept"] = c.coherence_kept;
  d["pop_through_guarded"] = c.pop_through_guarded;
  d["passivity_damped"] = c.passivity_damped;
  d["stability_checks"] = c.stability_checks;
  d["stability_warnings"] = c.stability_warnings;
  d["fault_latches"] = c.fault_latches;
  d["latched_ticks"] = c.latched_ticks;
  d["reenables"] = c.reenables;
  d["force_wait_ticks"] = c.force_wait_ticks;
  return d;
}

// The loop's last stability-guard run (HapticSnapshot::stability, tunnelling, penalty in use).
py::dict stability_dict(const HapticSnapshot& s) {
  const StabilityGuardResult& r = s.stability;
  py::dict d;
  d["status"] = std::string(to_string(r.status));
  d["passivity_ok"] = r.passivity_ok;
  d["device_limits_ok"] = r.device_limits_ok;
  d["physical_damping"] = r.physical_damping;
  d["hand_stiffness"] = r.hand_stiffness;
  d["hand_damping"] = r.hand_damping;
  d["passivity_margin"] = r.passivity_margin;
  d["stiffness_limit"] = r.stiffness_limit;
  d["damping_limit"] = r.damping_limit;
  d["clamp_stiffness"] = r.stiffness;
  d["clamp_damping"] = r.damping;
  d["scale"] = s.stability_scale;
  d["clamped"] = s.stability_clamped;
  d["stiffness_in_use"] = s.penalty.stiffness;
  d["damping_in_use"] = s.penalty.damping;
  d["tunnelling_ok"] = s.tunnelling.ok;
  d["tunnelling_step"] = s.tunnelling.step;
  d["tunnelling_ratio"] = s.tunnelling.ratio;
  return d;
}

StabilityAction stability_action(const std::string& a) {
  if (a == "warn") return StabilityAction::kWarn;
  if (a == "clamp") return StabilityAction::kClamp;
  if (a == "refuse") return StabilityAction::kRefuse;
  ROBOSSIS_THROW_UNLESS(false, "stability = '" << a << "'; expected 'warn', 'clamp' or 'refuse'");
  return StabilityAction::kWarn;
}

// The CSV columns of SessionRecorder::write_csv, in order; arrays() uses the same names.
const char* const kColumns[] = {
    "time", "sequence", "dev_x", "dev_y", "dev_z", "dev_qw", "dev_qx", "dev_qy", "dev_qz", "dev_rx", "dev_ry",
    "dev_rz", "gripper", "buttons", "cmd_x", "cmd_y", "cmd_z", "cmd_rx", "cmd_ry", "cmd_rz", "rob_x", "rob_y",
    "rob_z", "rob_rx", "rob_ry", "rob_rz", "d1", "theta1", "d2", "theta2", "d3", "theta3", "contacts",
    "max_depth", "fx", "fy", "fz", "tx", "ty", "tz", "cpx", "cpy", "cpz", "dev_fx", "dev_fy", "dev_fz",
    "err_trans", "err_rot", "loop_status", "mapper_status", "lin_capped", "ang_capped", "clutched",
    "force_saturated", "ref_x", "ref_y", "ref_z", "ref_rx", "ref_ry", "ref_rz", "deviation_trans", "deviation_rot"};
constexpr std::size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

void row_values(const SessionRow& r, double* v) {
  const auto& q = r.device_quaternion;
  const double vals[kColumnCount] = {
      r.time, static_cast<double>(r.sequence), r.device_position.x(), r.device_position.y(), r.device_position.z(),
      q.w(), q.x(), q.y(), q.z(), r.device_rotvec.x(), r.device_rotvec.y(), r.device_rotvec.z(), r.gripper,
      static_cast<double>(r.buttons), r.command_position.x(), r.command_position.y(), r.command_position.z(),
      r.command_rotvec.x(), r.command_rotvec.y(), r.command_rotvec.z(), r.robot_position.x(), r.robot_position.y(),
      r.robot_position.z(), r.robot_rotvec.x(), r.robot_rotvec.y(), r.robot_rotvec.z(), r.q[0], r.q[1], r.q[2], r.q[3],
      r.q[4], r.q[5], static_cast<double>(r.contact_count), r.max_depth, r.force_F.x(), r.force_F.y(), r.force_F.z(),
      r.torque_F.x(), r.torque_F.y(), r.torque_F.z(), r.contact_point_F.x(), r.contact_point_F.y(),
      r.contact_point_F.z(), r.force_D.x(), r.force_D.y(), r.force_D.z(), r.tracking_translation,
      r.tracking_rotation, static_cast<double>(r.loop_status), static_cast<double>(r.mapper_status),
      r.linear_capped ? 1.0 : 0.0, r.angular_capped ? 1.0 : 0.0, r.clutched ? 1.0 : 0.0, r.force_saturated ? 1.0 : 0.0,
      r.reference_position.x(), r.reference_position.y(), r.reference_position.z(), r.reference_rotvec.x(),
      r.reference_rotvec.y(), r.reference_rotvec.z(), r.deviation_translation, r.deviation_rotation};
  std::copy(vals, vals + kColumnCount, v);
}

// The loop plus what Python needs to keep alive (scene copy, device, recorder).
struct PyHapticLoop {
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<HapticDevice> device;
  std::unique_ptr<HapticLoop> loop;
  int running_runners = 0;  // LoopRunners ticking the loop now; read and changed with the GIL held
};

// The loop is not thread-safe: while a runner thread ticks it, Python must not.
void check_no_runner(const PyHapticLoop& l, const char* what) {
  ROBOSSIS_THROW_UNLESS(l.running_runners == 0,
                        what << ": a LoopRunner is running this loop; expected LoopRunner.stop() first");
}

// Every live LoopRunner, so that the module's atexit hook stops them while the interpreter still runs: a
// runner thread that calls a Python device once the interpreter is finalizing would be ended in mid-call.
// Runners are started and stopped only under the mutex, with the GIL released (the runner thread may be
// waiting for the GIL inside a tick while the mutex holder joins it).
struct RunnerRegistry {
  std::mutex mutex;
  std::set<LoopRunner*> runners;
};

RunnerRegistry& runner_registry() {
  static auto* r = new RunnerRegistry;  // never destroyed: no order of destruction at process exit matters
  return *r;
}

void stop_all_runners() {
  py::gil_scoped_release release;
  RunnerRegistry& reg = runner_registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  for (LoopRunner* r : reg.runners) r->stop();
}

// The fixed-rate runner; stopped (thread joined) with the GIL released, so a Python device called from the
// runner thread can finish its tick.
struct PyLoopRunner {
  std::unique_ptr<LoopRunner> runner;
  PyHapticLoop* owner = nullptr;  // kept alive by the runner (keep_alive)
  bool counted = false;           // counted in owner->running_runners
  PyLoopRunner(std::unique_ptr<LoopRunner> r, PyHapticLoop& loop) : runner(std::move(r)), owner(&loop) {
    RunnerRegistry& reg = runner_registry();
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(reg.mutex);
    reg.runners.insert(runner.get());
  }
  PyLoopRunner(PyLoopRunner&&) = default;
  PyLoopRunner& operator=(PyLoopRunner&&) = delete;
  ~PyLoopRunner() {
    if (!runner) return;
    RunnerRegistry& reg = runner_registry();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(reg.mutex);
      reg.runners.erase(runner.get());
      runner->stop();
    }
    uncount();
  }
  void start() {
    ROBOSSIS_THROW_UNLESS(!counted, "LoopRunner.start: the runner is already running; expected stop() first");
    check_no_runner(*owner, "LoopRunner.start");
    RunnerRegistry& reg = runner_registry();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(reg.mutex);
      runner->start();
    }
    counted = true;
    ++owner->running_runners;
  }
  void stop() {
    RunnerRegistry& reg = runner_registry();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(reg.mutex);
      runner->stop();
    }
    uncount();
  }
  void uncount() noexcept {
    if (counted) --owner->running_runners;
    counted = false;
  }
};

// How often HapticLoop.run looks for a pending signal (Ctrl-C): often enough to feel immediate, rarely enough
// to cost nothing (the check takes the GIL).
constexpr auto kSignalCheckPeriod = std::chrono::milliseconds(50);

/// Runs start() or reenable() (which read a first sample from the device) with the GIL released, then
/// raises a KeyboardInterrupt / SystemExit the Python device held; when the call failed for want of that
/// sample, the interrupt, not the missing sample it caused, is the error.
template <class Call>
void run_reading_a_sample(PyHapticLoop& l, Call&& call) {
  try {
    py::gil_scoped_release release;
    call(*l.loop);
  } catch (const InvalidArgument&) {
    raise_device_interrupt(*l.device);
    throw;
  }
  raise_device_interrupt(*l.device);
}

/// The recorder's TrackingErrorSummary (tracking error or device deviation) as a Python dict.
py::dict tracking_summary_dict(const TrackingErrorSummary& e) {
  py::dict d;
  d["samples"] = e.samples;
  d["max_translation_mm"] = e.max_translation_mm;
  d["rms_translation_mm"] = e.rms_translation_mm;
  d["max_rotation_deg"] = e.max_rotation_deg;
  d["rms_rotation_deg"] = e.rms_rotation_deg;
  return d;
}

}  // namespace

void bind_teleop(py::module_& m) {
  py::class_<MapperOutput>(m, "MapperOutput",
                           "One mapper step: the robot target and how it was obtained (returned by "
                           "TeleopMapper.step_detailed; HapticSnapshot.mapper).")
      .def_property_readonly("robot_position", [](const MapperOutput& o) { return to_numpy<3>(o.robot_position); },
                             "Target P of {M} in {F} [m], numpy (3,).")
      .def_property_readonly("robot_rotation", [](const MapperOutput& o) { return to_numpy(o.robot_rotation); },
                             "Target rotation R_FM, numpy (3, 3).")
      .def_property_readonly("linear_increment", [](const MapperOutput& o) { return to_numpy<3>(o.linear_increment); },
                             "Applied translation increment [m] in {F}, numpy (3,).")
      .def_property_readonly("angular_increment", [](const MapperOutput& o) { return to_numpy<3>(o.angular_increment); },
                             "so3: applied axis-angle [rad] in {F}; paper: roll/pitch/yaw increment [rad]; numpy (3,).")
      .def_readonly("linear_scale", &MapperOutput::linear_scale, "S_v of eq. 2 (1 below the cap).")
      .def_readonly("angular_scale", &MapperOutput::angular_scale, "S_w of eq. 2.")
      .def_readonly("linear_capped", &MapperOutput::linear_capped, "S_v < 1: the translation was slowed to the linear cap.")
      .def_readonly("angular_capped", &MapperOutput::angular_capped, "S_w < 1: the rotation was slowed to the angular cap.")
      .def_readonly("guard_fraction", &MapperOutput::guard_fraction, "Fraction of the increment the guard let through.")
      .def_property_readonly("status", [](const MapperOutput& o) { return to_string(o.status); },
                             "'ok', 'clutched', 'not reset', 'invalid dt', 'invalid device input', 'unreachable: held', "
                             "'unreachable: boundary' or 'device jump rejected'.")
      .def_property_readonly("ok", &MapperOutput::ok, "True when status is 'ok'.")
      .def_property_readonly("refused", &MapperOutput::refused,
                             "The step was refused ('not reset', 'invalid dt' or 'invalid device input'): the target did "
                             "not move.")
      .def_property_readonly("guarded", &MapperOutput::guarded,
                             "The workspace guard held or shortened the target ('unreachable: held' or 'unreachable: "
                             "boundary').")
      .def("__repr__", [](const MapperOutput& o) {
        return std::string("MapperOutput(status='") + to_string(o.status) + "', robot_position=" + fmt(o.robot_position) +
               ", linear_scale=" + std::to_string(o.linear_scale) + ", angular_scale=" + std::to_string(o.angular_scale) + ")";
      });

  py::class_<TeleopMapper>(m, "TeleopMapper",
                           "Scaled, velocity-capped incremental mapping from the device pose to the robot target "
                           "(paper eq. 1-2 in mode 'paper'; SO(3)-correct rotation increments in mode 'so3').")
      .def(py::init([](double v, double w, double scale, const std::string& mode) {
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
          [](TeleopMapper& t, const py::object& p, const py::object& R, double dt, const py::object& v, const py::object& w) {
            ROBOSSIS_THROW_UNLESS(t.is_reset(), "TeleopMapper.step_detailed: the mapper has no anchor; expected reset() first");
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
          "ValueError before reset().")
      .def("set_registration", [](TeleopMapper& t, const py::object& R) { t.set_registration(rotation3(R, "R_FD")); }, "R_FD"_a,
           "Registration R_FD (3, 3): device directions in the robot frame (v_F = R_FD v_D).")
      .def("set_locks", [](TeleopMapper& t, const IntArg& mask) {
             t.set_locks(int_value<std::uint8_t>(mask, "mask", 0, 63));
           }, "mask"_a, "Bit mask of locked components in {F}: 1 x, 2 y, 4 z, 8 rx, 16 ry, 32 rz (LOCK_* constants).")
      .def("set_clutch", &TeleopMapper::set_clutch, "engaged"_a, "Clutch: engaged -> the robot holds, the anchor follows.")
      .def("set_workspace_guard",
           [](TeleopMapper& t, const RobossisModel& model, const std::string& mode) { t.set_workspace_guard(model, guard_mode(mode)); },
           "model"_a, "mode"_a = "boundary",
           "Refuse unreachable targets using the robot's IK: 'hold' (last reachable), 'boundary' (farthest reachable "
           "along the increment) or 'off'.")
      .def("set_scale", &TeleopMapper::set_scale, "scale"_a, "Motion scale (> 0) of the translation.")
      .def("set_rotation_scale", &TeleopMapper::set_rotation_scale, "scale"_a, "Scale (> 0) of the rotation increment.")
      .def("set_max_velocities", &TeleopMapper::set_max_velocities, "max_linear_velocity"_a, "max_angular_velocity"_a,
           "Caps [m/s], [rad/s] (> 0; inf: no cap).")
      .def("set_mode", [](TeleopMapper& t, const std::string& mode) { t.set_mode(mapper_mode_from_string(mode)); }, "mode"_a,
           "'so3' or 'paper' (never moves the robot).")
      .def_property_readonly("robot_position", [](const TeleopMapper& t) { return to_numpy<3>(t.robot_position()); },
                             "Current robot target: position P of {M} in {F} [m], numpy (3,).")
      .def_property_readonly("robot_rotation", [](const TeleopMapper& t) { return to_numpy(t.robot_rotation()); },
                             "Current robot target rotation R_FM, numpy (3, 3).")
      .def_property_readonly("registration", [](const TeleopMapper& t) { return to_numpy(t.registration()); },
                             "Registration R_FD, numpy (3, 3): v_F = R_FD v_D (forces go back with R_FD^T).")
      .def_property_readonly("scale", &TeleopMapper::scale,
                             "Motion scale of the translation: robot increment = scale * registered device increment.")
      .def_property_readonly("rotation_scale", &TeleopMapper::rotation_scale,
                             "Scale of the rotation increment (1: rotations reproduced 1:1).")
      .def_property_readonly("max_linear_velocity", &TeleopMapper::max_linear_velocity,
                             "Cap on the robot target's linear speed [m/s] (inf: no cap).")
      .def_property_readonly("max_angular_velocity", &TeleopMapper::max_angular_velocity,
                             "Cap on the robot target's angular speed [rad/s] (inf: no cap).")
      .def_property_readonly("mode", [](const TeleopMapper& t) { return std::string(to_string(t.mode())); },
                             "'so3' or 'paper'.")
      .def_property_readonly("locks", [](const TeleopMapper& t) { return static_cast<int>(t.locks()); },
                             "Bit mask of the locked components in {F} (LOCK_* constants).")
      .def_property_readonly("workspace_guard", [](const TeleopMapper& t) { return std::string(to_string(t.workspace_guard())); },
                             "'off', 'hold' or 'boundary' (see set_workspace_guard).")
      .def_property_readonly("clutched", &TeleopMapper::clutched, "True while the clutch is engaged (the robot holds).")
      .def_property_readonly("is_reset", &TeleopMapper::is_reset, "True once reset() anchored the mapping (step() needs it).")
      .def("__repr__", [](const TeleopMapper& t) {
        std::ostringstream s;
        s << "TeleopMapper(max_linear_velocity=" << t.max_linear_velocity() << ", max_angular_velocity="
          << t.max_angular_velocity() << ", scale=" << t.scale() << ", mode='" << to_string(t.mode()) << "')";
        return s.str();
      });
  m.attr("LOCK_X") = int(kLockX);
  m.attr("LOCK_Y") = int(kLockY);
  m.attr("LOCK_Z") = int(kLockZ);
  m.attr("LOCK_RX") = int(kLockRotX);
  m.attr("LOCK_RY") = int(kLockRotY);
  m.attr("LOCK_RZ") = int(kLockRotZ);
  m.attr("LOCK_TRANSLATION") = int(kLockTranslation);
  m.attr("LOCK_ROTATION") = int(kLockRotation);

  // ---- scripts ------------------------------------------------------------------------------------------------
  py::class_<DeviceScript, std::shared_ptr<DeviceScript>>(m, "DeviceScript",
                                                          "A scripted hand motion in the device frame {D}: the base "
                                                          "of LineScript, SineScript, WaypointScript and "
                                                          "CsvReplayScript.")
      .def("sample", &sample_tuple, "t"_a,
           "Desired hand state at time t [s]: (position [m] (3,), rotation (3, 3), gripper_angle [rad], buttons).")
      .def_property_readonly("duration", &DeviceScript::duration, "Script length [s]; later times hold the last sample.");
  py::class_<LineScript, DeviceScript, std::shared_ptr<LineScript>>(m, "LineScript",
                                                                    "Minimum-jerk motion from start to end (Pose).")
      .def(py::init([](const Pose& start, const Pose& end, double duration) { return std::make_shared<LineScript>(start, end, duration); }),
           "start"_a, "end"_a, "duration"_a, "LineScript(start: Pose, end: Pose, duration [s] > 0).");
  py::class_<SineScript, DeviceScript, std::shared_ptr<SineScript>>(
      m, "SineScript", "6-DOF sine about a centre pose: x_i = a_i sin(2 pi f_i t + phase_i) (x, y, z [m]; rx, ry, rz [rad]).")
      .def(py::init([](const py::object& centre, const py::object& amplitude, const py::object& frequency, const py::object& phase,
                       double duration) {
             return std::make_shared<SineScript>(pose_arg(centre, "centre", Pose{}), vecn<6>(amplitude, "amplitude"),
                                                 vecn<6>(frequency, "frequency_hz"),
                                                 phase.is_none() ? Vector6d::Zero() : vecn<6>(phase, "phase"), duration);
           }),
           "centre"_a, "amplitude"_a, "frequency_hz"_a, "phase"_a = py::none(), "duration"_a = 10.0,
           "SineScript(centre: Pose or None, amplitude (6,) [m, rad], frequency_hz (6,), phase (6,) [rad], duration [s]).");
  py::class_<WaypointScript, DeviceScript, std::shared_ptr<WaypointScript>>(
      m, "WaypointScript", "Piecewise minimum-jerk path through waypoints (strictly increasing times).")
      .def(py::init([](const py::object& times, const py::object& positions, const py::object& rotations,
                       const py::object& buttons, const py::object& gripper) {
             const auto T = as_array(times, "times", {-1});
             const auto P = as_array(positions, "positions", {-1, 3});
             const auto R = as_array(rotations, "rotations", {-1, 3, 3});
             const py::ssize_t n = rows(T);
             ROBOSSIS_THROW_UNLESS(rows(P) == n && rows(R) == n, "times, positions, rotations: expected the same N, got "
                                                                     << n << ", " << rows(P) << ", " << rows(R));
             std::vector<std::uint32_t> b(static_cast<std::size_t>(n), 0u);
             if (!buttons.is_none()) {
               ROBOSSIS_THROW_UNLESS(py::isinstance<py::sequence>(buttons) && !py::isinstance<py::str>(buttons),
                                     "buttons: expected a sequence of N = " << n << " integers, got "
                                                                            << py::str(py::type::of(buttons)).cast<std::string>());
               const auto seq = py::reinterpret_borrow<py::sequence>(buttons);
               ROBOSSIS_THROW_UNLESS(static_cast<py::ssize_t>(seq.size()) == n, "buttons: expected N = " << n << " values, got " << seq.size());
               for (py::ssize_t k = 0; k < n; ++k) {
                 const std::string name = "buttons[" + std::to_string(k) + "]";
                 b[static_cast<std::size_t>(k)] = int_value<std::uint32_t>(seq[static_cast<std::size_t>(k)], name.c_str());
               }
             }
             py::array_t<double, py::array::c_style> G;
             if (!gripper.is_none()) {
               G = as_array(gripper, "gripper", {n});
             }
             std::vector<Waypoint> w(static_cast<std::size_t>(n));
             for (py::ssize_t k = 0; k < n; ++k) {
               Waypoint& x = w[static_cast<std::size_t>(k)];
               x.time = T.data()[k];
               x.pose.position = Eigen::Map<const Vector3d>(P.data() + 3 * k);
               x.pose.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data() + 9 * k);
               validate_rotation(x.pose.rotation, "rotations[" + std::to_string(k) + "]");
               x.buttons = b[static_cast<std::size_t>(k)];
               x.gripper_angle = gripper.is_none() ? 0.0 : G.data()[k];
             }
             return std::make_shared<WaypointScript>(std::move(w));
           }),
           "times"_a, "positions"_a, "rotations"_a, "buttons"_a = py::none(), "gripper"_a = py::none(),
           "WaypointScript(times (N,) [s], positions (N, 3) [m], rotations (N, 3, 3), buttons (N,) ints, gripper (N,) [rad]).");
  py::class_<CsvReplayScript, DeviceScript, std::shared_ptr<CsvReplayScript>>(
      m, "CsvReplayScript", "Replay of a recorded session CSV (columns time, dev_x..dev_z, dev_qw..dev_qz, gripper, buttons).")
      .def(py::init([](const py::object& path) {
             const std::string p = path_string(path, "path");
             set_last_path(p);
             auto s = std::make_shared<CsvReplayScript>(p);
             set_last_path("");
             return s;
           }),
           "path"_a, "CsvReplayScript(path). FileNotFoundError if missing, ValueError naming the line if malformed.")
      .def("__len__", &CsvReplayScript::size, "Number of recorded samples (CSV rows).");
  m.def(
      "fracture_reduction_script",
      [](const py::object& femur_axis, const py::object& lateral_direction, double traction, double derotation,
         double lateral, double push, double back_off, const py::object& start) {
        FractureReductionParameters p;
        p.femur_axis_D = vec3(femur_axis, "femur_axis");
        p.lateral_D = vec3(lateral_direction, "lateral_direction");
        ROBOSSIS_THROW_UNLESS(std::abs(p.femur_axis_D.norm() - 1.0) < kUnitVectorTolerance, "femur_axis = " << fmt(p.femur_axis_D) << "; expected a unit vector");
        ROBOSSIS_THROW_UNLESS(std::abs(p.lateral_D.norm() - 1.0) < kUnitVectorTolerance, "lateral_direction = " << fmt(p.lateral_D) << "; expected a unit vector");
        p.traction = finite_scalar(traction, "traction", "m");
        p.derotation = finite_scalar(derotation, "derotation", "rad");
        p.lateral = finite_scalar(lateral, "lateral", "m");
        p.push = finite_scalar(push, "push", "m");
        p.back_off = finite_scalar(back_off, "back_off", "m");
        p.start = pose_arg(start, "start", Pose{});
        return std::static_pointer_cast<WaypointScript>(fracture_reduction_script(p));
      },
      "femur_axis"_a = py::make_tuple(0.0, 0.0, 1.0), "lateral_direction"_a = py::make_tuple(1.0, 0.0, 0.0),
      "traction"_a = 0.024, "derotation"_a = 0.14, "lateral"_a = -0.004, "push"_a = 0.060, "back_off"_a = 0.030,
      "start"_a = py::none(),
      "The fracture-reduction hand motion in {D}: hold, traction along femur_axis [m], derotation about it [rad], "
      "lateral correction [m], push the fragments together and press, back off. Returns a WaypointScript.");

  // ---- simulated device -----------------------------------------------------------------------------------------
  py::class_<SimulatedSigma7, HapticDevice, std::shared_ptr<SimulatedSigma7>>(
      m, "SimulatedSigma7",
      "A simulated Sigma.7 (HapticDevice): the hand follows a DeviceScript through a mass-spring-damper hand model "
      "so rendered forces change the motion; readings are kinematically consistent (joints <-> pose). Fault "
      "injection: 'freeze' (stale data), 'disconnect', 'nan', and timing jitter.")
      .def(py::init([](const Sigma7Model& model, std::shared_ptr<DeviceScript> script, double sample_period, bool auto_advance,
                       bool hand_model, const IntArg& seed, const py::object& capabilities) {
             ROBOSSIS_THROW_UNLESS(script != nullptr, "script: expected a DeviceScript, got None");
             SimulatedSigma7Options o;
             o.sample_period = positive(sample_period, "sample_period", "s");
             o.auto_advance = auto_advance;
             o.hand_model = hand_model;
             o.seed = int_value<std::uint64_t>(seed, "seed");
             if (!capabilities.is_none()) o.capabilities = capabilities.cast<DeviceCapabilities>();
             return std::make_shared<SimulatedSigma7>(model, std::shared_ptr<const DeviceScript>(script), o);
           }),
           "model"_a, "script"_a, "sample_period"_a = 0.001, "auto_advance"_a = true, "hand_model"_a = true,
           "seed"_a = 0x5eed, "capabilities"_a = py::none(),
           "SimulatedSigma7(model: Sigma7Model, script: DeviceScript, sample_period [s], auto_advance (each read "
           "advances one period), hand_model, seed (timing jitter), capabilities).")
      .def("advance", [](SimulatedSigma7& d, double dt) { d.advance(positive(dt, "dt", "s")); }, "dt"_a,
           "Advance the device clock and the hand by dt [s] under the current output.")
      .def("inject_fault", [](SimulatedSigma7& d, const std::string& f) { d.inject_fault(fault_from(f)); }, "fault"_a,
           "'freeze', 'disconnect', 'nan' or 'none'.")
      .def("clear_fault", &SimulatedSigma7::clear_fault, "The link is back (after a disconnect: enable_forces(True) too).")
      .def_property_readonly("injected_fault", [](const SimulatedSigma7& d) { return std::string(to_string(d.injected_fault())); },
                             "The injected fault: 'none', 'freeze', 'disconnect' or 'nan'.")
      .def("set_timing_jitter", [](SimulatedSigma7& d, double f) {
             ROBOSSIS_THROW_UNLESS(std::isfinite(f) && f >= 0 && f <= 0.9, "timing jitter = " << f << "; expected in [0, 0.9]");
             d.set_timing_jitter(f);
           }, "fraction"_a, "Sample intervals vary by +-fraction of the period (uniform), fraction in [0, 0.9].")
      .def_property_readonly("time", &SimulatedSigma7::time, "Device clock [s].")
      .def_property_readonly("hand_position", [](const SimulatedSigma7& d) { return to_numpy<3>(d.hand().X_DH.position); },
                             "Simulated hand (handle) position [m] in {D}, numpy (3,).")
      .def_property_readonly("hand_rotation", [](const SimulatedSigma7& d) { return to_numpy(d.hand().X_DH.rotation); },
                             "Simulated hand rotation R_DH, numpy (3, 3).")
      .def_property_readonly("applied_force", [](const SimulatedSigma7& d) { return to_numpy<3>(d.applied_force()); },
                             "Force [N] on the handle in {D} (saturated), numpy (3,).")
      .def_property_readonly("applied_torque", [](const SimulatedSigma7& d) { return to_numpy<3>(d.applied_torque()); },
                             "Torque [N m] on the handle in {D} (saturated), numpy (3,).")
      .def_property_readonly("force_saturated", &SimulatedSigma7::force_saturated,
                             "The last applied force was saturated to the capabilities' max_force.")
      .def_property_readonly("expired_ticks", &SimulatedSigma7::expired_ticks,
                             "Device periods (advance steps) in which the last command had expired (zero force).")
      .def_property_readonly("rejected_commands", &SimulatedSigma7::rejected_commands,
                             "Commands write() rejected (non-finite values; nothing applied).")
      .def_property_readonly("joints", [](const SimulatedSigma7& d) { return to_numpy<7>(d.joints()); },
                             "The 7 joint angles [rad] (SDK order).")
      .def_property_readonly("model", [](const SimulatedSigma7& d) { return d.model(); }, "The Sigma7Model (a copy).");

  // ---- loop ---------------------------------------------------------------------------------------------------
  py::class_<HapticSnapshot>(m, "HapticSnapshot",
                             "Everything one haptic tick computed (a copy; returned by HapticLoop.tick, run and "
                             "snapshot and by LoopRunner.latest).")
      .def_readonly("tick", &HapticSnapshot::tick, "Number of valid ticks so far (a tick with an invalid dt does not count).")
      .def_readonly("time", &HapticSnapshot::time, "Loop time [s]: the sum of the valid dt.")
      .def_readonly("dt", &HapticSnapshot::dt, "Time step [s] of this tick.")
      .def_property_readonly("status", [](const HapticSnapshot& s) { return std::string(to_string(s.status)); },
                             "'ok', 'not started', 'invalid dt', 'device error', 'stale data', 'non-finite data', 'IK "
                             "refused', 'FK failed', 'stability refused', 'fault latched' or 'runner active'.")
      .def_readonly("read_result", &HapticSnapshot::read_result, "DeviceResult of this tick's device read.")
      .def_readonly("write_result", &HapticSnapshot::write_result, "DeviceResult of this tick's device write.")
      .def_readonly("reading", &HapticSnapshot::reading, "DeviceReading of this tick.")
      .def_readonly("mapper", &HapticSnapshot::mapper, "MapperOutput of this tick.")
      .def_readonly("clutched", &HapticSnapshot::clutched, "The clutch was engaged this tick (the robot held).")
      .def_readonly("command_pose", &HapticSnapshot::X_FM_command, "Mapper target X_FM (Pose).")
      .def_readonly("pose", &HapticSnapshot::X_FM, "Achieved X_FM (FK of the driven joints).")
      .def_property_readonly("ik_status", [](const HapticSnapshot& s) { return std::string(to_string(s.ik_status)); },
                             "IK status of the mapper target (as IkResult.status).")
      .def_property_readonly("fk_status", [](const HapticSnapshot& s) { return std::string(to_string(s.fk_status)); },
                             "FK status of the driven joints (as FkResult.status).")
      .def_property_readonly("q_target", [](const HapticSnapshot& s) { return to_numpy<6>(s.q_target); },
                             "IK joint target (d1 [m], theta1 [rad], d2, theta2, d3, theta3), numpy (6,).")
      .def_property_readonly("q", [](const HapticSnapshot& s) { return to_numpy<6>(s.q); },
                             "Driven joint positions (d_i [m], theta_i [rad], in q_target order), numpy (6,).")
      .def_property_readonly("qd", [](const HapticSnapshot& s) { return to_numpy<6>(s.qd); },
                             "Driven joint velocities ([m/s], [rad/s], in q order), numpy (6,).")
      .def_property_readonly("effort", [](const HapticSnapshot& s) { return to_numpy<6>(s.effort); },
                             "Drive efforts (f_i [N], tau_i [N m], in q order), numpy (6,).")
      .def_readonly("tracking_translation", &HapticSnapshot::tracking_translation, "|P_cmd - P| [m].")
      .def_readonly("tracking_rotation", &HapticSnapshot::tracking_rotation, "Angle of R_cmd^T R [rad].")
      .def_readonly("contact_count", &HapticSnapshot::contact_count, "Number of bone box pairs in contact.")
      .def_readonly("max_depth", &HapticSnapshot::max_depth, "Deepest penetration [m] (0 without contact).")
      .def_readonly("wrench", &HapticSnapshot::wrench_F,
                    "Eq. 7 wrench on the distal fragment in {F}, torque about the ring centre (Wrench).")
      .def_readonly("spring_wrench", &HapticSnapshot::spring_F, "Eq. 6 spring part alone, in {F} (Wrench).")
      .def_readonly("command", &HapticSnapshot::command, "DeviceCommand written (saturated).")
      .def_property_readonly("force_request", [](const HapticSnapshot& s) { return to_numpy<3>(s.force_D_request); },
                             "Device force [N] in {D} before saturation, numpy (3,).")
      .def_readonly("force_saturated", &HapticSnapshot::force_saturated, "The device force was saturated to max_force.")
      .def_readonly("torque_saturated", &HapticSnapshot::torque_saturated, "The device torque was saturated to max_torque.")
      .def_readonly("force_slew_limited", &HapticSnapshot::force_slew_limited, "The force-rate limit changed the output.")
      .def_readonly("torque_slew_limited", &HapticSnapshot::torque_slew_limited, "The torque-rate limit changed the output.")
      .def_readonly("force_ramp", &HapticSnapshot::force_ramp, "Factor of the force rise (1 once risen).")
      .def_readonly("force_waiting", &HapticSnapshot::force_waiting,
                    "The force enable wait held the force at zero (request above force_enable_threshold).")
      .def_readonly("fault_latched", &HapticSnapshot::fault_latched, "A loop fault is latched: zero force until reenable().")
      .def_property_readonly("latched_fault", [](const HapticSnapshot& s) { return std::string(to_string(s.latched_fault)); },
                             "Why it latched: 'none', 'stale', 'device error', 'device fault' or 'disconnected'.")
      .def_readonly("latched_device_reason", &HapticSnapshot::latched_device_reason, "The device's FaultReason when it latched.")
      .def_readonly("stale_time", &HapticSnapshot::stale_time, "Loop time [s] since the last sample with a new sequence number.")
      .def_readonly("passivity_energy", &HapticSnapshot::passivity_energy,
                    "Passivity observer E [J] (energy into the environment; 0 with the controller off).")
      .def_readonly("passivity_dissipated", &HapticSnapshot::passivity_dissipated, "Energy the controller's damping took out [J].")
      .def_readonly("passivity_alpha", &HapticSnapshot::passivity_alpha, "Damping the controller added this tick [N s/m].")
      .def_property_readonly("stability", [](const HapticSnapshot& s) { return stability_dict(s); },
                             "Last stability-guard run (dict): status, margins, limits, clamp values, k/c in use, tunnelling.")
      .def_property_readonly("counters", [](const HapticSnapshot& s) { return counters_dict(s.counters); }, "Running totals (dict).")
      .def("__repr__", [](const HapticSnapshot& s) {
        std::ostringstream o;
        o << "HapticSnapshot(tick=" << s.tick << ", time=" << s.time << ", status='" << to_string(s.status)
          << "', contact_count=" << s.contact_count << ", force=" << fmt(s.command.force_D) << ")";
        return o.str();
      });

  py::class_<SessionRecorder, std::shared_ptr<SessionRecorder>>(
      m, "SessionRecorder",
      "One row per tick (preallocated); arrays(), write_csv(), summary(), tracking_error(), device_deviation(). The "
      "class attribute `columns` (list of str) names the columns, as in the CSV.")
      .def(py::init([](const IntArg& capacity, const py::object& mapper) {
             const std::size_t max_rows = std::vector<SessionRow>().max_size();
             const std::size_t rows = int_value<std::size_t>(capacity, "capacity", 0, max_rows);
             if (mapper.is_none()) return std::make_shared<SessionRecorder>(rows);
             ROBOSSIS_THROW_UNLESS(py::isinstance<TeleopMapper>(mapper),
                                   "mapper: expected a TeleopMapper or None, got " << py::str(mapper.get_type()).cast<std::string>());
             return std::make_shared<SessionRecorder>(rows, mapper.cast<const TeleopMapper&>());
           }),
           "capacity"_a, "mapper"_a = py::none(),
           "Reserve `capacity` rows; later rows are dropped and counted (MemoryError if they do not fit). `mapper` "
           "(the loop's TeleopMapper, e.g. loop.mapper) gives the registration and rotation scale of the device "
           "deviation's reference; None: identity registration, rotation scale 1.")
      .def("record", &SessionRecorder::record, "snapshot"_a, "Append one HapticSnapshot.")
      .def("__len__", [](const SessionRecorder& r) { return r.rows().size(); }, "Number of recorded rows.")
      .def_property_readonly("dropped", &SessionRecorder::dropped, "Rows dropped because the capacity was full.")
      .def("clear", &SessionRecorder::clear, "Forget the rows and the device deviation's reference; dropped goes back to 0.")
      .def_property_readonly_static("columns", [](const py::object&) {
        py::list l;
        for (const char* c : kColumns) l.append(c);
        return l;
      }, "Column names (as in the CSV).")
      .def("array",
           [](const SessionRecorder& r) {
             const auto n = static_cast<py::ssize_t>(r.rows().size());
             py::array_t<double> out({n, static_cast<py::ssize_t>(kColumnCount)});
             double* p = out.mutable_data();
             for (py::ssize_t k = 0; k < n; ++k) row_values(r.rows()[static_cast<std::size_t>(k)], p + k * static_cast<py::ssize_t>(kColumnCount));
             return out;
           },
           "All rows as one float64 array (N, len(columns)).")
      .def("arrays",
           [](const SessionRecorder& r) {
             const std::size_t n = r.rows().size();
             std::vector<double> v(kColumnCount);
             std::vector<py::array_t<double>> cols;
             for (std::size_t c = 0; c < kColumnCount; ++c) cols.emplace_back(static_cast<py::ssize_t>(n));
             for (std::size_t k = 0; k < n; ++k) {
               row_values(r.rows()[k], v.data());
               for (std::size_t c = 0; c < kColumnCount; ++c) cols[c].mutable_data()[k] = v[c];
             }
             py::dict d;
             for (std::size_t c = 0; c < kColumnCount; ++c) d[kColumns[c]] = cols[c];
             return d;
           },
           "dict column name -> numpy (N,) float64 (same names and values as the CSV; positions [m], angles [rad], forces [N]).")
      .def("write_csv", [](const SessionRecorder& r, const py::object& path) {
             const std::string p = path_string(path, "path");
             r.write_csv(p);
           }, "path"_a, "Write the CSV (header + one row per tick).")
      .def("summary", [](const SessionRecorder& r) {
             const SessionSummary s = r.summary();
             py::dict d;
             d["ticks"] = s.ticks;
             d["duration"] = s.duration;
             d["peak_force"] = s.peak_force;
             d["peak_device_force"] = s.peak_device_force;
             d["contact_time"] = s.contact_time;
             d["max_penetration"] = s.max_penetration;
             d["first_contact"] = s.first_contact;
             d["capped_ticks"] = s.capped_ticks;
             d["saturated_ticks"] = s.saturated_ticks;
             d["clutched_ticks"] = s.clutched_ticks;
             d["guard_ticks"] = s.guard_ticks;
             d["ik_refusals"] = s.ik_refusals;
             d["faulty_ticks"] = s.faulty_ticks;
             return d;
           }, "Session summary (dict): ticks, duration [s], peak_force [N], contact_time [s], max_penetration [m], ...")
      .def("tracking_error", [](const SessionRecorder& r, double from_time) {
             return tracking_summary_dict(r.tracking_error(finite_scalar(from_time, "from_time", "s")));
           }, "from_time"_a = 0.0,
           "Max/RMS deviation of the robot from the mapper's target, after the velocity caps (mm, deg): the drives' lag.")
      .def("device_deviation", [](const SessionRecorder& r, double from_time) {
             return tracking_summary_dict(r.device_deviation(finite_scalar(from_time, "from_time", "s")));
           }, "from_time"_a = 0.0,
           "Fig. 5C: max/RMS deviation of the robot from the scaled device motion before the velocity caps (mm, deg).");

  py::class_<PyHapticLoop>(m, "HapticLoop",
                           "The haptic cycle: read device -> mapper -> IK -> drives -> FK -> contact (eq. 6-7) -> "
                           "force back to the device. tick(dt) runs one cycle; run(ticks, dt) runs many in C++ with "
                           "the GIL released (a Python HapticDevice is called back with the GIL re-acquired).")
      .def(py::init([](const Scene& scene, std::shared_ptr<HapticDevice> device, const TeleopMapper& mapper,
                       double stiffness, double damping, const std::string& drive, double force_gain, double torque_gain,
                       double command_lifetime, const IntArg& clutch_button, const py::object& start_pose, double force_rate_limit,
                       double torque_rate_limit, bool coherence, bool passivity, const std::string& stability,
                       double loop_rate_hz, double force_rise_time, double force_enable_threshold, double stale_timeout,
                       bool latch_device_faults) {
             ROBOSSIS_THROW_UNLESS(device != nullptr, "device: expected a HapticDevice, got None");
             ROBOSSIS_THROW_UNLESS(drive == "dynamic" || drive == "ideal", "drive = '" << drive << "'; expected 'dynamic' or 'ideal'");
             HapticLoopConfig c;
             c.penalty = PenaltyParameters::checked(stiffness, damping);
             c.drive = JointDriveParameters::for_model(scene.robot);
             c.drive.mode = drive == "ideal" ? DriveMode::kIdeal : DriveMode::kDynamic;
             c.force_gain = force_gain;
             c.torque_gain = torque_gain;
             c.command_lifetime = command_lifetime;
             c.clutch_button = int_value<int>(clutch_button, "clutch_button", -1, 31);
             c.force_rate_limit = force_rate_limit;
             c.torque_rate_limit = torque_rate_limit;
             c.contact_quality.coherence = c.contact_quality.pop_through_guard = coherence;
             c.passivity_control = passivity;
             c.stability.action = stability_action(stability);
             c.stability.rate_hz = loop_rate_hz;
             c.force_rise_time = force_rise_time;
             c.force_enable_threshold = force_enable_threshold;
             c.stale_timeout = stale_timeout;
             c.latch_device_faults = latch_device_faults;
             if (!start_pose.is_none()) {
               c.start_pose_is_home = false;
               c.start_pose = pose_arg(start_pose, "start_pose", Pose{});
             }
             PyHapticLoop l;
             l.scene = std::make_shared<const Scene>(scene);
             l.device = std::move(device);
             l.loop = std::make_unique<HapticLoop>(*l.scene, *l.device, mapper, c);
             return l;
           }),
           "scene"_a, "device"_a, "mapper"_a, "stiffness"_a = 1000.0, "damping"_a = 10.0, "drive"_a = "dynamic",
           "force_gain"_a = 1.0, "torque_gain"_a = 0.0, "command_lifetime"_a = 0.005, "clutch_button"_a = 0,
           "start_pose"_a = py::none(), "force_rate_limit"_a = HapticLoopConfig{}.force_rate_limit,
           "torque_rate_limit"_a = HapticLoopConfig{}.torque_rate_limit, "coherence"_a = true, "passivity"_a = false,
           "stability"_a = "warn", "loop_rate_hz"_a = HapticLoopConfig{}.stability.rate_hz,
           "force_rise_time"_a = HapticLoopConfig{}.force_rise_time,
           "force_enable_threshold"_a = HapticLoopConfig{}.force_enable_threshold,
           "stale_timeout"_a = HapticLoopConfig{}.stale_timeout, "latch_device_faults"_a = HapticLoopConfig{}.latch_device_faults,
           py::keep_alive<1, 3>(),  // the device's Python object (a Python subclass's overrides live there)
           "HapticLoop(scene: Scene (robot and bones, copied), device: HapticDevice (kept alive), mapper: TeleopMapper (copied), "
           "stiffness k [N/m], damping c [N s/m], drive 'dynamic' | 'ideal', force_gain, torque_gain, command_lifetime "
           "[s], clutch_button (-1 none), start_pose: Pose (default: home), force_rate_limit [N/s] and torque_rate_limit "
           "[N m/s] (0: off), coherence: SAT axis coherence + pop-through guard, passivity: passivity controller on the "
           "device port, stability: 'warn' | 'clamp' | 'refuse' (what the stability guard does), loop_rate_hz: rate "
           "the guard checks against), force_rise_time [s] (0: off), force_enable_threshold [N] (the rise waits until the "
           "requested force is at most this; 0: no wait), stale_timeout [s] (a sequence number not advancing for longer "
           "latches the loop fault; inf: never), latch_device_faults (a device error/fault/disconnect latches).")
      .def("start", [](PyHapticLoop& l) {
             check_no_runner(l, "HapticLoop.start");
             ROBOSSIS_THROW_UNLESS(!l.loop->started(), "HapticLoop.start: the loop is already started; expected one start() "
                                                       "per loop (reenable() clears a latched fault)");
             run_reading_a_sample(l, [](HapticLoop& loop) { loop.start(); });
           }, "Open/enable the device, read a first sample, anchor the mapper (ValueError if no valid sample, or if "
              "the loop was already started).")
      .def("tick", [](PyHapticLoop& l, double dt) {
             ROBOSSIS_THROW_UNLESS(l.loop->started(), "HapticLoop.tick: call start() first");
             check_no_runner(l, "HapticLoop.tick");
             HapticSnapshot s;
             {
               py::gil_scoped_release release;
               s = l.loop->tick(dt);
             }
             raise_device_interrupt(*l.device);
             return s;
           }, "dt"_a, "One cycle of dt [s]; returns a copy of the HapticSnapshot (dt <= 0 or > 0.1 s: status 'invalid dt', zero "
                  "force, nothing moves). ValueError while a LoopRunner runs the loop.")
      .def("run", [](PyHapticLoop& l, const IntArg& ticks_arg, double dt, std::shared_ptr<SessionRecorder> recorder) {
             const auto ticks = int_value<std::uint64_t>(ticks_arg, "ticks");
             ROBOSSIS_THROW_UNLESS(l.loop->started(), "HapticLoop.run: call start() first");
             check_no_runner(l, "HapticLoop.run");
             positive(dt, "dt", "s");
             ROBOSSIS_THROW_UNLESS(dt <= kMaxTickDt, "dt = " << dt << " s; expected at most " << kMaxTickDt << " s");
             SessionRecorder* rec = recorder.get();
             const bool python_device = is_python_device(*l.device);
             bool signalled = false;
             {
               py::gil_scoped_release release;
               using Clock = std::chrono::steady_clock;
               auto next_check = Clock::now() + kSignalCheckPeriod;
               for (std::uint64_t k = 0; k < ticks; ++k) {
                 const HapticSnapshot& s = l.loop->tick(dt);
                 if (rec) rec->record(s);
                 if (python_device && device_interrupted(*l.device)) break;
                 // The clock is read every 16 ticks only: a tick of a C++ device takes about a microsecond.
                 if ((k & 15u) == 15u && Clock::now() >= next_check) {
                   next_check = Clock::now() + kSignalCheckPeriod;
                   py::gil_scoped_acquire gil;
                   if (PyErr_CheckSignals() != 0) {
                     signalled = true;  // the exception stays set on this thread until the GIL is back
                     break;
                   }
                 }
               }
             }
             raise_device_interrupt(*l.device);  // first: it replaces (clears) a pending signal's exception
             if (signalled) throw py::error_already_set();
             return l.loop->snapshot();
           }, "ticks"_a, "dt"_a = 0.001, "recorder"_a = nullptr,
           "Run `ticks` cycles of dt [s] in C++ with the GIL released, recording each into `recorder` if given; "
           "returns the last HapticSnapshot. A signal (Ctrl-C: KeyboardInterrupt) ends the run within about 50 ms; "
           "the ticks run so far stay recorded.")
      .def_property_readonly("snapshot", [](const PyHapticLoop& l) {
             check_no_runner(l, "HapticLoop.snapshot (read LoopRunner.latest() while it runs)");
             return l.loop->snapshot();
           },
           "Last HapticSnapshot (copy). ValueError while a LoopRunner runs the loop (the thread is writing it): read "
           "LoopRunner.latest() then.")
      .def("reenable", [](PyHapticLoop& l) {
             ROBOSSIS_THROW_UNLESS(l.loop->started(), "HapticLoop.reenable: call start() first");
             check_no_runner(l, "HapticLoop.reenable");
             run_reading_a_sample(l, [](HapticLoop& loop) { loop.reenable(); });
           },
           "Clear a latched loop fault: enable the device forces if needed, read a fresh valid sample, re-anchor the "
           "mapper there (the robot does not move), restart the force enable wait and rise. ValueError naming the "
           "latched reason and what is still wrong if the device gives no valid fresh sample (the latch stays). Not "
           "while a LoopRunner runs the loop.")
      .def_property_readonly("fault_latched", [](const PyHapticLoop& l) {
             check_no_runner(l, "HapticLoop.fault_latched (read LoopRunner.latest().status while it runs)");
             return l.loop->fault_latched();
           },
           "True while a loop fault is latched (reenable() clears it). ValueError while a LoopRunner runs the loop.")
      .def("set_motion_scale", [](PyHapticLoop& l, double scale) {
             check_no_runner(l, "HapticLoop.set_motion_scale");
             (void)l.loop->set_motion_scale(scale);
             return stability_dict(l.loop->snapshot());
           }, "scale"_a,
           "Change the mapper's motion scale and re-run the stability guard; returns its result (dict). ValueError for a "
           "bad scale or (stability='refuse') a refused one; then the scale is unchanged.")
      .def_property_readonly("mapper", [](const PyHapticLoop& l) {
             check_no_runner(l, "HapticLoop.mapper");
             return l.loop->mapper();
           },
           "The loop's TeleopMapper (copy). ValueError while a LoopRunner runs the loop (the thread is updating it).")
      .def_property_readonly("started", [](const PyHapticLoop& l) { return l.loop->started(); }, "True once start() succeeded.")
      .def_property_readonly("device", [](const PyHapticLoop& l) { return l.device; },
                             "The HapticDevice the loop drives (the object passed in).")
      .def_property_readonly("model", [](const PyHapticLoop& l) { return l.scene->robot; }, "The loop's RobossisModel (a copy).")
      .def_property_readonly("scene", [](const PyHapticLoop& l) { return *l.scene; }, "The loop's Scene (a copy).")
      .def("__repr__", [](const PyHapticLoop& l) {
        if (l.running_runners != 0) return std::string("HapticLoop(started=True, run by a LoopRunner)");
        const HapticSnapshot& s = l.loop->snapshot();
        std::ostringstream o;
        o << "HapticLoop(started=" << (l.loop->started() ? "True" : "False") << ", ticks=" << s.counters.ticks
          << ", time=" << s.time << ")";
        return o.str();
      });

  py::class_<PyLoopRunner>(m, "LoopRunner",
                           "Runs a started HapticLoop on its own C++ thread at a fixed rate (1 kHz default, 10 Hz to 4 kHz), "
                           "with statistics; latest() reads the newest snapshot without blocking the loop. One runner per "
                           "loop; while it runs, the loop's tick/run/start/reenable/set_motion_scale raise ValueError.")
      .def(py::init([](PyHapticLoop& loop, double rate_hz) {
             return PyLoopRunner(std::make_unique<LoopRunner>(*loop.loop, rate_hz), loop);
           }),
           "loop"_a, "rate_hz"_a = kDefaultLoopRateHz, py::keep_alive<1, 2>(),
           "LoopRunner(loop: HapticLoop (started), rate_hz in [10, 4000] (the period is the loop's dt, at most 0.1 s)).")
      .def("start", &PyLoopRunner::start,
           "Start the thread (ValueError if the loop was not started or the runner is already running).")
      .def("stop", &PyLoopRunner::stop, "Stop and join the thread (GIL released while joining).")
      .def_property_readonly("running", [](const PyLoopRunner& r) { return r.runner->running(); },
                             "True while the runner thread ticks the loop.")
      .def("latest", [](const PyLoopRunner& r) -> py::object {
             HapticSnapshot s;
             if (!r.runner->latest(s)) return py::none();
             return py::cast(s);
           }, "Newest HapticSnapshot published by the thread, or None before the first tick.")
      .def("statistics", [](const PyLoopRunner& r) {
             const RunnerStatistics st = r.runner->statistics();
             py::dict d;
             d["ticks"] = st.ticks;
             d["elapsed"] = st.elapsed;
             d["achieved_rate"] = st.achieved_rate;
             d["latency_p50"] = st.latency_p50;
             d["latency_p99"] = st.latency_p99;
             d["latency_max"] = st.latency_max;
             d["latency_mean"] = st.latency_mean;
             d["latency_range"] = st.latency_range;
             d["latency_overflows"] = st.latency_overflows;
             d["overruns"] = st.overruns;
             d["period"] = st.period;
             return d;
           }, "dict: ticks, elapsed [s], achieved_rate [Hz], latency_p50/p99/max/mean [s] of tick(), latency_range [s] (a "
                  "quantile among ticks longer than this is reported as latency_max), latency_overflows (ticks longer "
                  "than latency_range), overruns, period [s].");
  // Runs before the interpreter finalizes (a script that ends without stop(), or with an uncaught exception).
  py::module_::import("atexit").attr("register")(py::cpp_function(&stop_all_runners));
}

}  // namespace robossis::python
