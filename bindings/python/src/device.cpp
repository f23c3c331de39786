// Device interface: enums, capabilities, readings, commands, HapticDevice (subclassable from Python through a
// trampoline), NullDevice, and poll_device (C++ drives any device, GIL released) for tests and tools.
//
// Python implementers of HapticDevice override read(self) -> DeviceReading (or a DeviceResult when there is
// no reading) and write(self, command) -> DeviceResult or None (None = ok). capabilities/open/close/
// enable_forces/state/fault_reason have working defaults. The C++ read/write are noexcept: any Python
// exception (or a wrong return type) turns into DeviceResult.FAULT with FaultReason.OTHER and the message in
// fault_message(); it never reaches std::terminate. A failed write() is a fault until enable_forces(True), and
// the following reads report it (as the C callback device does), so the loop sees it. KeyboardInterrupt and
// SystemExit are not device faults: the device keeps them, answers that read() with its previous sample (a
// stale tick for the loop) and the binding that drove it re-raises them.
// Once the interpreter is finalizing no call takes the GIL (see python_alive).
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/device/sigma7_capabilities.hpp"

namespace robossis::python {
namespace {

// Whether Python code may still run. A thread that asks a finalizing interpreter for the GIL is ended by
// pthread_exit, whose unwinding through the noexcept device calls aborts the process; so a device call from
// the C++ loop thread at exit must not try.
bool python_alive() noexcept {
#if PY_VERSION_HEX >= 0x030D0000
  return Py_IsInitialized() && !Py_IsFinalizing();
#else
  return Py_IsInitialized() && !_Py_IsFinalizing();
#endif
}

class PyHapticDevice : public HapticDevice {
 public:
  DeviceCapabilities capabilities() const override {
    py::gil_scoped_acquire gil;
    if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "capabilities")) {
      return f().cast<DeviceCapabilities>();
    }
    DeviceCapabilities c = sigma7_capabilities();
    c.name = "python";
    return c;
  }
  DeviceResult open() override {
    DeviceResult r = DeviceResult::kOk;
    {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "open")) r = result_of(f());
    }
    if (r == DeviceResult::kOk) {
      state_ = DeviceState::kDisabled;
      fault_ = FaultReason::kNone;
      write_fault_ = false;
    }
    return r;
  }
  void close() override {
    {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "close")) f();
    }
    state_ = DeviceState::kClosed;
  }
  DeviceResult enable_forces(bool on) override {
    DeviceResult r = state_ == DeviceState::kClosed ? DeviceResult::kNotOpen : DeviceResult::kOk;
    {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "enable_forces"))
        r = result_of(f(on));
    }
    if (r == DeviceResult::kOk) {
      state_ = on ? DeviceState::kEnabled : DeviceState::kDisabled;
      fault_ = FaultReason::kNone;
      write_fault_ = false;
      set_message("");
    }
    return r;
  }

  DeviceResult read(DeviceReading& out) noexcept override {
    if (!python_alive()) return fail("read(): the Python interpreter is shutting down");
    try {
      py::gil_scoped_acquire gil;
      try {
        py::function f = py::get_override(static_cast<const HapticDevice*>(this), "read");
        if (!f) return fail("HapticDevice subclass does not implement read()");
        py::object r = f();
        if (py::isinstance<DeviceReading>(r)) {
          // Non-finite values are reported as data, like a real device would deliver them: the loop's guards
          // handle NaN.
          out = r.cast<DeviceReading>();
          last_reading_ = out;
          has_last_reading_ = true;
          if (write_fault_) {
            // The write failed: report the fault with the data until enable_forces(True).
            out.state = DeviceState::kFault;
            out.fault = fault_;
            return DeviceResult::kFault;
          }
          return DeviceResult::kOk;
        }
        if (py::isinstance<DeviceResult>(r)) return r.cast<DeviceResult>();
        return fail("read() returned " + py::str(py::type::of(r)).cast<std::string>() +
                    "; expected a DeviceReading or a DeviceResult");
      } catch (py::error_already_set& e) {
        if (keep_interrupt(e)) {
          // The previous sample again: the loop sees one stale tick (zero force), not a device error.
          if (!has_last_reading_) return DeviceResult::kRejected;
          out = last_reading_;
          return DeviceResult::kOk;
        }
        return fail(std::string("read() raised ") + e.what());
      } catch (const std::exception& e) {
        return fail(std::string("read() failed: ") + e.what());
      }
    } catch (const std::exception&) {
      // Not catch (...): it would also catch the forced unwind that ends a cancelled thread, and swallowing
      // that aborts the process ("exception not rethrown").
      return fail_nogil("read() failed: the GIL could not be taken");
    }
  }

  DeviceResult write(const DeviceCommand& command) noexcept override {
    if (!python_alive()) return write_fail("write(): the Python interpreter is shutting down");
    try {
      py::gil_scoped_acquire gil;
      try {
        py::function f = py::get_override(static_cast<const HapticDevice*>(this), "write");
        if (!f) return state_ == DeviceState::kClosed ? DeviceResult::kNotOpen : DeviceResult::kOk;
        py::object r = f(command);
        if (r.is_none() || py::isinstance<DeviceResult>(r)) {
          const DeviceResult res = r.is_none() ? DeviceResult::kOk : r.cast<DeviceResult>();
          if (res == DeviceResult::kFault) return write_fail("write() returned DeviceResult.FAULT");
          return write_fault_ ? DeviceResult::kFault : res;  // still in the fault of an earlier write
        }
        return write_fail("write() returned " + py::str(py::type::of(r)).cast<std::string>() +
                          "; expected a DeviceResult or None");
      } catch (py::error_already_set& e) {
        if (keep_interrupt(e)) return DeviceResult::kRejected;
        return write_fail(std::string("write() raised ") + e.what());
      } catch (const std::exception& e) {
        return write_fail(std::string("write() failed: ") + e.what());
      }
    } catch (const std::exception&) {
      return write_fail("write() failed: the GIL could not be taken");  // not catch (...): see read()
    }
  }

  DeviceState state() const noexcept override {
    if (!python_alive()) return state_;
    try {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "state"))
        return f().cast<DeviceState>();
    } catch (const std::exception&) {  // not catch (...): see read()
    }
    return state_;
  }
  FaultReason fault_reason() const noexcept override {
    if (!python_alive()) return fault_;
    try {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "fault_reason"))
        return f().cast<FaultReason>();
    } catch (const std::exception&) {  // not catch (...): see read()
    }
    return fault_;
  }
  const char* fault_message() const noexcept override { return message_.c_str(); }

  // Base-class defaults callable from Python (super().open() etc.).
  DeviceState tracked_state() const noexcept { return state_; }
  FaultReason tracked_fault() const noexcept { return fault_; }

  /// An interrupt kept by read()/write() (readable without the GIL).
  bool interrupted() const noexcept { return interrupted_.load(std::memory_order_acquire); }
  /// Re-raise (GIL held) and forget the kept interrupt; no-op without one.
  void raise_interrupt() {
    if (!interrupted()) return;
    std::optional<py::error_already_set> e;
    e.swap(interrupt_);
    interrupted_.store(false, std::memory_order_release);
    if (e) {
      e->restore();
      throw py::error_already_set();
    }
  }

 private:
  static DeviceResult result_of(const py::object& r) {
    if (r.is_none()) return DeviceResult::kOk;
    return r.cast<DeviceResult>();
  }
  void set_message(const std::string& s) noexcept {
    try {
      message_ = s;
    } catch (...) {
    }
  }
  DeviceResult fail(const std::string& msg) noexcept {
    state_ = DeviceState::kFault;
    fault_ = FaultReason::kOther;
    set_message(msg);
    return DeviceResult::kFault;
  }
  DeviceResult fail_nogil(const char* msg) noexcept { return fail(msg); }
  DeviceResult write_fail(const std::string& msg) noexcept {
    write_fault_ = true;
    return fail(msg);
  }
  // KeyboardInterrupt, SystemExit (a BaseException that is not an Exception) mean the user stops the program:
  // kept for the binding to re-raise, the device state is untouched. GIL held.
  bool keep_interrupt(const py::error_already_set& e) noexcept {
    try {
      if (e.matches(PyExc_Exception)) return false;
      if (!interrupt_) interrupt_ = e;
      interrupted_.store(true, std::memory_order_release);
      return true;
    } catch (...) {
      return false;
    }
  }

  DeviceState state_ = DeviceState::kClosed;
  FaultReason fault_ = FaultReason::kNone;
  bool write_fault_ = false;  // a write failed: reads report the fault until open() or enable_forces(True)
  DeviceReading last_reading_;
  bool has_last_reading_ = false;
  std::string message_;
  std::atomic<bool> interrupted_{false};
  std::optional<py::error_already_set> interrupt_;  // GIL held to touch it
};

double non_negative_limit(double v, const char* name, const char* unit) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(v) && v >= 0.0,
                        name << " = " << v << " " << unit << "; expected a finite value >= 0");
  return v;
}

py::object read_py(HapticDevice& d) {
  DeviceReading r;
  DeviceResult res;
  {
    py::gil_scoped_release release;
    res = d.read(r);
  }
  raise_device_interrupt(d);
  if (res == DeviceResult::kOk) return py::cast(r);
  return py::cast(res);
}

std::string reading_repr(const DeviceReading& r) {
  std::ostringstream s;
  s << "DeviceReading(sequence=" << r.sequence << ", time=" << r.time << ", position=" << fmt(r.X_DH.position)
    << ", buttons=" << r.buttons << ", state='" << to_string(r.state) << "')";
  return s.str();
}

py::tuple sample_tuple(const DeviceScript& s, double t) {
  ScriptSample out;
  s.sample(t, out);
  return py::make_tuple(to_numpy<3>(out.X_DH.position), to_numpy(out.X_DH.rotation), out.gripper_angle, out.buttons);
}

}  // namespace

bool device_interrupted(const HapticDevice& device) noexcept {
  const auto* d = dynamic_cast<const PyHapticDevice*>(&device);
  return d != nullptr && d->interrupted();
}

bool is_python_device(const HapticDevice& device) noexcept {
  return dynamic_cast<const PyHapticDevice*>(&device) != nullptr;
}

void raise_device_interrupt(HapticDevice& device) {
  if (auto* d = dynamic_cast<PyHapticDevice*>(&device)) d->raise_interrupt();
}

namespace {

void bind_device_enums(py::module_& m) {
  py::enum_<DeviceState>(m, "DeviceState", "State of a haptic device.")
      .value("CLOSED", DeviceState::kClosed, "Not opened (or closed).")
      .value("DISABLED", DeviceState::kDisabled, "Open, forces off: commands give zero force.")
      .value("ENABLED", DeviceState::kEnabled, "Open, forces on.")
      .value("FAULT", DeviceState::kFault,
             "A fault happened; forces stay off until close/open or enable_forces(True).");
  py::enum_<FaultReason>(m, "FaultReason", "Why a device is in fault.")
      .value("NONE", FaultReason::kNone, "No fault.")
      .value("DISCONNECTED", FaultReason::kDisconnected, "The device (or its link) went away.")
      .value("STALE_DATA", FaultReason::kStaleData, "The sequence number stopped advancing.")
      .value("NON_FINITE_DATA", FaultReason::kNonFiniteData, "NaN/Inf in the device's data or in a command.")
      .value("COMMAND_EXPIRED", FaultReason::kCommandExpired, "A command outlived its expiry; the output went to zero.")
      .value("SDK_ERROR", FaultReason::kSdkError, "The vendor SDK reported an error (see fault_message()).")
      .value("WATCHDOG", FaultReason::kWatchdog, "The device's own watchdog fired.")
      .value("TIMING", FaultReason::kTiming, "The loop missed its deadline beyond tolerance.")
      .value("OTHER", FaultReason::kOther,
             "Anything else, e.g. an exception in a Python device (see fault_message()).");
  py::enum_<DeviceResult>(m, "DeviceResult", "Result of a device call.")
      .value("OK", DeviceResult::kOk, "The call succeeded.")
      .value("NOT_OPEN", DeviceResult::kNotOpen, "The call needs an open device.")
      .value("REJECTED", DeviceResult::kRejected,
             "The input was invalid (e.g. a non-finite command); nothing was applied.")
      .value("FAULT", DeviceResult::kFault, "The device is in fault; see fault_reason().");
}

void bind_device_capabilities(py::module_& m) {
  py::class_<DeviceCapabilities>(
      m, "DeviceCapabilities",
      "What a device can render. The defaults declare nothing (zero limits: a loop renders no "
      "force); sigma7_capabilities() gives the Sigma.7's.")
      .def(py::init<>(),
           "Declares nothing (zero force, torque, stiffness and damping limits); set the fields afterwards.")
      .def_readwrite("name", &DeviceCapabilities::name, "Device name, e.g. 'sigma.7'.")
      .def_property(
          "max_force", [](const DeviceCapabilities& c) { return c.max_force; },
          [](DeviceCapabilities& c, double v) { c.max_force = non_negative_limit(v, "max_force", "N"); },
          "Largest force [N] the device renders (the loop saturates to it); finite and >= 0.")
      .def_property(
          "max_torque", [](const DeviceCapabilities& c) { return c.max_torque; },
          [](DeviceCapabilities& c, double v) { c.max_torque = non_negative_limit(v, "max_torque", "N m"); },
          "Largest torque [N m] the device renders (the loop saturates to it); finite and >= 0.")
      .def_property(
          "max_gripper_force", [](const DeviceCapabilities& c) { return c.max_gripper_force; },
          [](DeviceCapabilities& c, double v) {
            c.max_gripper_force = non_negative_limit(v, "max_gripper_force", "N");
          },
          "Largest gripper force [N]; finite and >= 0.")
      .def(
          "validate", [](const DeviceCapabilities& c) { c.validate(); },
          "ValueError naming the field unless every limit is valid (the HapticLoop checks this too).")
      .def_readwrite(
          "max_linear_stiffness", &DeviceCapabilities::max_linear_stiffness,
          "Largest linear stiffness [N/m] the device renders stably at rated_rate_hz (>= 0; inf: unlimited).")
      .def_readwrite("max_angular_stiffness", &DeviceCapabilities::max_angular_stiffness,
                     "Largest angular stiffness [N m/rad] at rated_rate_hz (>= 0; inf: unlimited).")
      .def_readwrite("max_linear_damping", &DeviceCapabilities::max_linear_damping,
                     "Largest linear damping [N s/m] at rated_rate_hz (>= 0; inf: unlimited).")
      .def_readwrite("max_angular_damping", &DeviceCapabilities::max_angular_damping,
                     "Largest angular damping [N m s/rad] at rated_rate_hz (>= 0; inf: unlimited).")
      .def_readwrite("rated_rate_hz", &DeviceCapabilities::rated_rate_hz,
                     "Loop rate [Hz] at which the stiffness and damping limits hold (> 0).")
      .def_readwrite("workspace_radius", &DeviceCapabilities::workspace_radius,
                     "Radius [m] of the usable workspace around the origin of {D} (>= 0).")
      .def_property(
          "handedness", [](const DeviceCapabilities& c) { return std::string(to_string(c.handedness)); },
          [](DeviceCapabilities& c, const std::string& h) { c.handedness = handedness_from_string(h); },
          "'right' or 'left'.")
      .def_readwrite("has_wrist", &DeviceCapabilities::has_wrist, "The device measures the handle orientation (wrist).")
      .def_readwrite("has_active_wrist", &DeviceCapabilities::has_active_wrist, "The wrist renders torques.")
      .def_readwrite("has_gripper", &DeviceCapabilities::has_gripper,
                     "The device has a gripper (DeviceReading.gripper_angle).")
      .def_readwrite("has_active_gripper", &DeviceCapabilities::has_active_gripper, "The gripper renders a force.")
      .def_readwrite("button_count", &DeviceCapabilities::button_count, "Number of buttons, 0..32.")
      .def("__repr__", [](const DeviceCapabilities& c) {
        std::ostringstream s;
        s << "DeviceCapabilities(name='" << c.name << "', max_force=" << c.max_force << ", max_torque=" << c.max_torque
          << ", workspace_radius=" << c.workspace_radius << ")";
        return s.str();
      });
  m.def("sigma7_capabilities", &sigma7_capabilities,
        "The Sigma.7's rendering limits as CHAI3D configures it: 12 N, 0.2 N m, 8 N grasp, 4000 N/m and 30 N s/m at "
        "4 kHz, workspace radius 0.075 m.");
}

void bind_device_reading(py::module_& m) {
  py::class_<DeviceReading>(m, "DeviceReading",
                            "One timestamped device reading, in the device frame {D} (x toward the operator, y right, "
                            "z up). Set the fields from Python when implementing a HapticDevice.")
      .def(py::init([](const IntArg& sequence, double time, const py::object& position, const py::object& rotation,
                       const py::object& linear_velocity, const py::object& angular_velocity, const IntArg& buttons,
                       DeviceState state) {
             DeviceReading r;
             r.sequence = int_value<std::uint64_t>(sequence, "sequence");
             r.time = finite_scalar(time, "time", "s");
             if (!position.is_none()) r.X_DH.position = vec3(position, "position");
             if (!rotation.is_none()) r.X_DH.rotation = rotation3(rotation, "rotation");
             if (!linear_velocity.is_none()) r.V_D.linear = vec3(linear_velocity, "linear_velocity");
             if (!angular_velocity.is_none()) r.V_D.angular = vec3(angular_velocity, "angular_velocity");
             r.buttons = int_value<std::uint32_t>(buttons, "buttons");
             r.state = state;
             return r;
           }),
           "sequence"_a = 0, "time"_a = 0.0, "position"_a = py::none(), "rotation"_a = py::none(),
           "linear_velocity"_a = py::none(), "angular_velocity"_a = py::none(), "buttons"_a = 0,
           "state"_a = DeviceState::kEnabled,
           "DeviceReading(sequence, time [s], position [m] (3,), rotation (3, 3), linear_velocity [m/s] (3,), "
           "angular_velocity [rad/s] (3,), buttons (bit mask), state).")
      .def_property(
          "sequence", [](const DeviceReading& r) { return r.sequence; },
          [](DeviceReading& r, const IntArg& v) { r.sequence = int_value<std::uint64_t>(v, "sequence"); },
          "Sample counter: advances by >= 1 for every new sample (the loop calls a sample stale if it does not).")
      .def_property(
          "time", [](const DeviceReading& r) { return r.time; },
          [](DeviceReading& r, double t) { r.time = finite_scalar(t, "time", "s"); },
          "Device-clock time [s] of the sample (finite).")
      .def_property(
          "position", [](const DeviceReading& r) { return to_numpy<3>(r.X_DH.position); },
          [](DeviceReading& r, const py::object& p) { r.X_DH.position = vec3(p, "position"); },
          "Handle position [m] in {D}, numpy (3,) (X_DH.position).")
      .def_property(
          "rotation", [](const DeviceReading& r) { return to_numpy(r.X_DH.rotation); },
          [](DeviceReading& r, const py::object& R) { r.X_DH.rotation = rotation3(R, "rotation"); },
          "Handle rotation R_DH, numpy (3, 3).")
      .def_property(
          "pose", [](const DeviceReading& r) { return r.X_DH; }, [](DeviceReading& r, const Pose& X) { r.X_DH = X; },
          "Handle pose X_DH (handle {H} in {D}) as a Pose.")
      .def_property(
          "linear_velocity", [](const DeviceReading& r) { return to_numpy<3>(r.V_D.linear); },
          [](DeviceReading& r, const py::object& v) { r.V_D.linear = vec3(v, "linear_velocity"); },
          "Handle linear velocity [m/s] (of the handle origin) in {D}, numpy (3,).")
      .def_property(
          "angular_velocity", [](const DeviceReading& r) { return to_numpy<3>(r.V_D.angular); },
          [](DeviceReading& r, const py::object& v) { r.V_D.angular = vec3(v, "angular_velocity"); },
          "Handle angular velocity [rad/s] in {D}, numpy (3,).")
      .def_property(
          "delta_joints", [](const DeviceReading& r) { return to_numpy<3>(r.delta_joints); },
          [](DeviceReading& r, const py::object& v) { r.delta_joints = vec3(v, "delta_joints"); },
          "Delta motor angles [rad] (SDK joints 0-2), numpy (3,).")
      .def_property(
          "wrist_joints", [](const DeviceReading& r) { return to_numpy<3>(r.wrist_joints); },
          [](DeviceReading& r, const py::object& v) { r.wrist_joints = vec3(v, "wrist_joints"); },
          "Wrist joint angles [rad] (SDK joints 3-5), numpy (3,).")
      .def_readwrite("gripper_angle", &DeviceReading::gripper_angle,
                     "Gripper angle [rad] (SDK joint 6), signed by handedness.")
      .def_property(
          "buttons", [](const DeviceReading& r) { return r.buttons; },
          [](DeviceReading& r, const IntArg& v) { r.buttons = int_value<std::uint32_t>(v, "buttons"); },
          "Button bit mask: bit i set = button i pressed.")
      .def_readwrite("state", &DeviceReading::state, "DeviceState of the device at this sample.")
      .def_readwrite("fault", &DeviceReading::fault, "FaultReason of the device at this sample (NONE unless in fault).")
      .def(
          "button", [](const DeviceReading& r, const IntArg& i) { return r.button(int_value<int>(i, "i", 0, 31)); },
          "i"_a, "True when button i (0..31) is pressed.")
      .def("__repr__", &reading_repr);
}

void bind_device_command(py::module_& m) {
  py::class_<DeviceCommand>(m, "DeviceCommand", "A force command in {D}; the device applies zero after `expiry`.")
      .def(py::init([](const py::object& force, const py::object& torque, double gripper_force, double expiry) {
             DeviceCommand c;
             if (!force.is_none()) c.force_D = vec3(force, "force_D");
             if (!torque.is_none()) c.torque_D = vec3(torque, "torque_D");
             c.gripper_force = finite_scalar(gripper_force, "gripper_force", "N");
             c.expiry = finite_scalar(expiry, "expiry", "s");
             return c;
           }),
           "force_D"_a = py::none(), "torque_D"_a = py::none(), "gripper_force"_a = 0.0, "expiry"_a = 0.0,
           "DeviceCommand(force_D [N] (3,), torque_D [N m] (3,), gripper_force [N], expiry [s] device clock).")
      .def_property(
          "force_D", [](const DeviceCommand& c) { return to_numpy<3>(c.force_D); },
          [](DeviceCommand& c, const py::object& f) { c.force_D = vec3(f, "force_D"); },
          "Force [N] on the handle in {D}, numpy (3,).")
      .def_property(
          "torque_D", [](const DeviceCommand& c) { return to_numpy<3>(c.torque_D); },
          [](DeviceCommand& c, const py::object& t) { c.torque_D = vec3(t, "torque_D"); },
          "Torque [N m] about the handle origin in {D}, numpy (3,).")
      .def_readwrite("gripper_force", &DeviceCommand::gripper_force, "Gripper force [N], positive closes.")
      .def_property(
          "expiry", [](const DeviceCommand& c) { return c.expiry; },
          [](DeviceCommand& c, double t) { c.expiry = finite_scalar(t, "expiry", "s"); },
          "Device-clock time [s] after which the command is void and the device applies zero (finite).")
      .def("__repr__", [](const DeviceCommand& c) {
        std::ostringstream s;
        s << "DeviceCommand(force_D=" << fmt(c.force_D) << ", torque_D=" << fmt(c.torque_D)
          << ", gripper_force=" << c.gripper_force << ", expiry=" << c.expiry << ")";
        return s.str();
      });
}

void bind_haptic_device(py::module_& m) {
  py::class_<HapticDevice, PyHapticDevice, std::shared_ptr<HapticDevice>>(
      m, "HapticDevice",
      "Abstract haptic device. Subclass it in Python (call super().__init__()) and override read(self) -> "
      "DeviceReading (or a DeviceResult when there is no reading) and write(self, command) -> DeviceResult or None. "
      "Optional overrides: capabilities, open, close, enable_forces, state, fault_reason. A Python exception in "
      "read/write becomes DeviceResult.FAULT with FaultReason.OTHER and the message in fault_message(); C++ "
      "callers (the haptic loop) never see an exception. A failed write stays a fault (reads return FAULT) until "
      "enable_forces(True). KeyboardInterrupt/SystemExit are re-raised by the call that drove the device, not faults.")
      .def(py::init<>(), "Base initialiser: a Python subclass must call super().__init__() (state CLOSED).")
      .def("capabilities", &HapticDevice::capabilities, "DeviceCapabilities of this device.")
      .def("open", &HapticDevice::open, "Open the device (state DISABLED on success).")
      .def("close", &HapticDevice::close, "Close the device.")
      .def("enable_forces", &HapticDevice::enable_forces, "on"_a, "Forces on/off; enabling also clears a fault.")
      .def("read", &read_py,
           "Read one sample: a DeviceReading, or the DeviceResult (NOT_OPEN, FAULT, ...) when there is none.")
      .def(
          "write",
          [](HapticDevice& d, const DeviceCommand& c) {
            DeviceResult r;
            {
              py::gil_scoped_release release;
              r = d.write(c);
            }
            raise_device_interrupt(d);
            return r;
          },
          "command"_a, "Send a DeviceCommand; returns a DeviceResult.")
      .def("state", &HapticDevice::state, "Current DeviceState.")
      .def("fault_reason", &HapticDevice::fault_reason, "FaultReason (NONE unless in fault).")
      .def(
          "fault_message", [](const HapticDevice& d) { return std::string(d.fault_message()); },
          "Detail of the last fault (e.g. the Python exception); empty if none.")
      .def("__repr__", [](const HapticDevice& d) {
        return "<HapticDevice '" + d.capabilities().name + "' state=" + to_string(d.state()) + ">";
      });

  py::class_<NullDevice, HapticDevice, std::shared_ptr<NullDevice>>(
      m, "NullDevice", "A device that reports the origin and ignores commands.")
      .def(py::init<>(), "A closed NullDevice: after open(), reads give the identity pose with a rising sequence.");
}

void bind_poll_device(py::module_& m) {
  m.def(
      "poll_device",
      [](HapticDevice& device, const IntArg& ticks, const py::object& command) {
        const auto n = int_value<py::ssize_t>(ticks, "ticks", 0, std::numeric_limits<std::int32_t>::max());
        const DeviceCommand cmd = command.is_none() ? DeviceCommand{} : command.cast<DeviceCommand>();
        py::array_t<std::uint8_t> read_results(n), write_results(n);
        py::array_t<std::uint64_t> sequences(n);
        py::array_t<double> times(n), positions({n, py::ssize_t(3)});
        std::uint8_t* rr = read_results.mutable_data();
        std::uint8_t* wr = write_results.mutable_data();
        std::uint64_t* seq = sequences.mutable_data();
        double* t = times.mutable_data();
        double* p = positions.mutable_data();
        {
          py::gil_scoped_release release;
          DeviceReading r;
          for (py::ssize_t k = 0; k < n; ++k) {
            r = DeviceReading{};
            const DeviceResult res = device.read(r);
            rr[k] = static_cast<std::uint8_t>(res);
            seq[k] = r.sequence;
            t[k] = r.time;
            for (int i = 0; i < 3; ++i) p[3 * k + i] = r.X_DH.position[i];
            wr[k] = static_cast<std::uint8_t>(device.write(cmd));
            if (device_interrupted(device)) break;
          }
        }
        raise_device_interrupt(device);
        py::dict out;
        out["read_results"] = read_results;
        out["write_results"] = write_results;
        out["sequences"] = sequences;
        out["times"] = times;
        out["positions"] = positions;
        return out;
      },
      "device"_a, "ticks"_a, "command"_a = py::none(),
      "Drive a device from C++ for `ticks` cycles (read, then write `command`) with the GIL released, as a "
      "haptic loop does. Returns a dict of numpy arrays: read_results/write_results (N,) uint8 (DeviceResult "
      "values), sequences (N,) uint64, times (N,) [s], positions (N, 3) [m].");
}

void bind_line_and_sine_scripts(py::module_& m) {
  py::class_<DeviceScript, std::shared_ptr<DeviceScript>>(m, "DeviceScript",
                                                          "A scripted hand motion in the device frame {D}: the base "
                                                          "of LineScript, SineScript, WaypointScript and "
                                                          "CsvReplayScript.")
      .def("sample", &sample_tuple, "t"_a,
           "Desired hand state at time t [s]: (position [m] (3,), rotation (3, 3), gripper_angle [rad], buttons).")
      .def_property_readonly("duration", &DeviceScript::duration,
                             "Script length [s]; later times hold the last sample.");
  py::class_<LineScript, DeviceScript, std::shared_ptr<LineScript>>(m, "LineScript",
                                                                    "Minimum-jerk motion from start to end (Pose).")
      .def(py::init([](const Pose& start, const Pose& end, double duration) {
             return std::make_shared<LineScript>(start, end, duration);
           }),
           "start"_a, "end"_a, "duration"_a, "LineScript(start: Pose, end: Pose, duration [s] > 0).");
  py::class_<SineScript, DeviceScript, std::shared_ptr<SineScript>>(
      m, "SineScript",
      "6-DOF sine about a centre pose: x_i = a_i sin(2 pi f_i t + phase_i) (x, y, z [m]; rx, ry, rz [rad]).")
      .def(py::init([](const py::object& centre, const py::object& amplitude, const py::object& frequency,
                       const py::object& phase, double duration) {
             return std::make_shared<SineScript>(pose_arg(centre, "centre", Pose{}), vecn<6>(amplitude, "amplitude"),
                                                 vecn<6>(frequency, "frequency_hz"),
                                                 phase.is_none() ? Vector6d::Zero() : vecn<6>(phase, "phase"),
                                                 duration);
           }),
           "centre"_a, "amplitude"_a, "frequency_hz"_a, "phase"_a = py::none(), "duration"_a = 10.0,
           "SineScript(centre: Pose or None, amplitude (6,) [m, rad], frequency_hz (6,), phase (6,) [rad], duration "
           "[s]).");
}

void bind_waypoint_and_csv_scripts(py::module_& m) {
  py::class_<WaypointScript, DeviceScript, std::shared_ptr<WaypointScript>>(
      m, "WaypointScript", "Piecewise minimum-jerk path through waypoints (strictly increasing times).")
      .def(py::init([](const py::object& times, const py::object& positions, const py::object& rotations,
                       const py::object& buttons, const py::object& gripper) {
             const auto T = as_array(times, "times", {-1});
             const auto P = as_array(positions, "positions", {-1, 3});
             const auto R = as_array(rotations, "rotations", {-1, 3, 3});
             const py::ssize_t n = rows(T);
             ROBOSSIS_THROW_UNLESS(rows(P) == n && rows(R) == n,
                                   "times, positions, rotations: expected the same N, got " << n << ", " << rows(P)
                                                                                            << ", " << rows(R));
             std::vector<std::uint32_t> b(static_cast<std::size_t>(n), 0u);
             if (!buttons.is_none()) {
               ROBOSSIS_THROW_UNLESS(py::isinstance<py::sequence>(buttons) && !py::isinstance<py::str>(buttons),
                                     "buttons: expected a sequence of N = "
                                         << n << " integers, got "
                                         << py::str(py::type::of(buttons)).cast<std::string>());
               const auto seq = py::reinterpret_borrow<py::sequence>(buttons);
               ROBOSSIS_THROW_UNLESS(static_cast<py::ssize_t>(seq.size()) == n,
                                     "buttons: expected N = " << n << " values, got " << seq.size());
               for (py::ssize_t k = 0; k < n; ++k) {
                 const std::string name = "buttons[" + std::to_string(k) + "]";
                 b[static_cast<std::size_t>(k)] =
                     int_value<std::uint32_t>(seq[static_cast<std::size_t>(k)], name.c_str());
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
           "WaypointScript(times (N,) [s], positions (N, 3) [m], rotations (N, 3, 3), buttons (N,) ints, gripper (N,) "
           "[rad]).");
  py::class_<CsvReplayScript, DeviceScript, std::shared_ptr<CsvReplayScript>>(
      m, "CsvReplayScript",
      "Replay of a recorded session CSV (columns time, dev_x..dev_z, dev_qw..dev_qz, gripper, buttons).")
      .def(py::init([](const py::object& path) {
             const std::string p = path_string(path, "path");
             set_last_path(p);
             auto s = std::make_shared<CsvReplayScript>(p);
             set_last_path("");
             return s;
           }),
           "path"_a, "CsvReplayScript(path). FileNotFoundError if missing, ValueError naming the line if malformed.")
      .def("__len__", &CsvReplayScript::size, "Number of recorded samples (CSV rows).");
}

void bind_fracture_reduction_script(py::module_& m) {
  m.def(
      "fracture_reduction_script",
      [](const py::object& femur_axis, const py::object& lateral_direction, double traction, double derotation,
         double lateral, double push, double back_off, const py::object& start) {
        FractureReductionParameters p;
        p.femur_axis_D = vec3(femur_axis, "femur_axis");
        p.lateral_D = vec3(lateral_direction, "lateral_direction");
        ROBOSSIS_THROW_UNLESS(std::abs(p.femur_axis_D.norm() - 1.0) < kUnitVectorTolerance,
                              "femur_axis = " << fmt(p.femur_axis_D) << "; expected a unit vector");
        ROBOSSIS_THROW_UNLESS(std::abs(p.lateral_D.norm() - 1.0) < kUnitVectorTolerance,
                              "lateral_direction = " << fmt(p.lateral_D) << "; expected a unit vector");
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
}

void bind_simulated_sigma7(py::module_& m) {
  py::class_<SimulatedSigma7, HapticDevice, std::shared_ptr<SimulatedSigma7>>(
      m, "SimulatedSigma7",
      "A simulated Sigma.7 (HapticDevice): the hand follows a DeviceScript through a mass-spring-damper hand model "
      "so rendered forces change the motion; readings are kinematically consistent (joints <-> pose). Fault "
      "injection: 'freeze' (stale data), 'disconnect', 'nan', and timing jitter.")
      .def(py::init([](const Sigma7Model& model, std::shared_ptr<DeviceScript> script, double sample_period,
                       bool auto_advance, bool hand_model, const IntArg& seed, const py::object& capabilities) {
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
      .def(
          "advance", [](SimulatedSigma7& d, double dt) { d.advance(positive(dt, "dt", "s")); }, "dt"_a,
          "Advance the device clock and the hand by dt [s] under the current output.")
      .def(
          "inject_fault",
          [](SimulatedSigma7& d, const std::string& f) { d.inject_fault(simulated_fault_from_string(f)); }, "fault"_a,
          "'freeze', 'disconnect', 'nan' or 'none'.")
      .def("clear_fault", &SimulatedSigma7::clear_fault,
           "The link is back (after a disconnect: enable_forces(True) too).")
      .def_property_readonly(
          "injected_fault", [](const SimulatedSigma7& d) { return std::string(to_string(d.injected_fault())); },
          "The injected fault: 'none', 'freeze', 'disconnect' or 'nan'.")
      .def(
          "set_timing_jitter",
          [](SimulatedSigma7& d, double f) {
            ROBOSSIS_THROW_UNLESS(std::isfinite(f) && f >= 0 && f <= 0.9,
                                  "timing jitter = " << f << "; expected in [0, 0.9]");
            d.set_timing_jitter(f);
          },
          "fraction"_a, "Sample intervals vary by +-fraction of the period (uniform), fraction in [0, 0.9].")
      .def_property_readonly("time", &SimulatedSigma7::time, "Device clock [s].")
      .def_property_readonly(
          "hand_position", [](const SimulatedSigma7& d) { return to_numpy<3>(d.hand().X_DH.position); },
          "Simulated hand (handle) position [m] in {D}, numpy (3,).")
      .def_property_readonly(
          "hand_rotation", [](const SimulatedSigma7& d) { return to_numpy(d.hand().X_DH.rotation); },
          "Simulated hand rotation R_DH, numpy (3, 3).")
      .def_property_readonly(
          "applied_force", [](const SimulatedSigma7& d) { return to_numpy<3>(d.applied_force()); },
          "Force [N] on the handle in {D} (saturated), numpy (3,).")
      .def_property_readonly(
          "applied_torque", [](const SimulatedSigma7& d) { return to_numpy<3>(d.applied_torque()); },
          "Torque [N m] on the handle in {D} (saturated), numpy (3,).")
      .def_property_readonly("force_saturated", &SimulatedSigma7::force_saturated,
                             "The last applied force was saturated to the capabilities' max_force.")
      .def_property_readonly("expired_ticks", &SimulatedSigma7::expired_ticks,
                             "Device periods (advance steps) in which the last command had expired (zero force).")
      .def_property_readonly("rejected_commands", &SimulatedSigma7::rejected_commands,
                             "Commands write() rejected (non-finite values; nothing applied).")
      .def_property_readonly(
          "joints", [](const SimulatedSigma7& d) { return to_numpy<7>(d.joints()); },
          "The 7 joint angles [rad] (SDK order).")
      .def_property_readonly(
          "model", [](const SimulatedSigma7& d) { return d.model(); }, "The Sigma7Model (a copy).");
}

}  // namespace

void bind_device(py::module_& m) {
  bind_device_enums(m);
  bind_device_capabilities(m);
  bind_device_reading(m);
  bind_device_command(m);
  bind_haptic_device(m);
  bind_poll_device(m);
  bind_line_and_sine_scripts(m);
  bind_waypoint_and_csv_scripts(m);
  bind_fracture_reduction_script(m);

  bind_simulated_sigma7(m);
}

}  // namespace robossis::python
