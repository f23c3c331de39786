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
#include "robossis/device/haptic_device.hpp"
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
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "enable_forces")) r = result_of(f(on));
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
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "state")) return f().cast<DeviceState>();
    } catch (const std::exception&) {  // not catch (...): see read()
    }
    return state_;
  }
  FaultReason fault_reason() const noexcept override {
    if (!python_alive()) return fault_;
    try {
      py::gil_scoped_acquire gil;
      if (py::function f = py::get_override(static_cast<const HapticDevice*>(this), "fault_reason")) return f().cast<FaultReason>();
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
  ROBOSSIS_THROW_UNLESS(std::isfinite(v) && v >= 0.0, name << " = " << v << " " << unit << "; expected a finite value >= 0");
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

void bind_device(py::module_& m) {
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
      .value("OTHER", FaultReason::kOther, "Anything else, e.g. an exception in a Python device (see fault_message()).");
  py::enum_<DeviceResult>(m, "DeviceResult", "Result of a device call.")
      .value("OK", DeviceResult::kOk, "The call succeeded.")
      .value("NOT_OPEN", DeviceResult::kNotOpen, "The call needs an open device.")
      .value("REJECTED", DeviceResult::kRejected, "The input was invalid (e.g. a non-finite command); nothing was applied.")
      .value("FAULT", DeviceResult::kFault, "The device is in fault; see fault_reason().");

  py::class_<DeviceCapabilities>(m, "DeviceCapabilities",
                                 "What a device can render. The defaults declare nothing (zero limits: a loop renders no "
                                 "force); sigma7_capabilities() gives the Sigma.7's.")
      .def(py::init<>(), "Declares nothing (zero force, torque, stiffness and damping limits); set the fields afterwards.")
      .def_readwrite("name", &DeviceCapabilities::name, "Device name, e.g. 'sigma.7'.")
      .def_property("max_force", [](const DeviceCapabilities& c) { return c.max_force; },
                    [](DeviceCapabilities& c, double v) { c.max_force = non_negative_limit(v, "max_force", "N"); },
                    "Largest force [N] the device renders (the loop saturates to it); finite and >= 0.")
      .def_property("max_torque", [](const DeviceCapabilities& c) { return c.max_torque; },
                    [](DeviceCapabilities& c, double v) { c.max_torque = non_negative_limit(v, "max_torque", "N m"); },
                    "Largest torque [N m] the device renders (the loop saturates to it); finite and >= 0.")
      .def_property("max_gripper_force", [](const DeviceCapabilities& c) { return c.max_gripper_force; },
                    [](DeviceCapabilities& c, double v) {
                      c.max_gripper_force = non_negative_limit(v, "max_gripper_force", "N");
                    },
                    "Largest gripper force [N]; finite and >= 0.")
      .def("validate", [](const DeviceCapabilities& c) { c.validate(); },
           "ValueError naming the field unless every limit is valid (the HapticLoop checks this too).")
      .def_readwrite("max_linear_stiffness", &DeviceCapabilities::max_linear_stiffness,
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
      .def_property("handedness", [](const DeviceCapabilities& c) { return std::string(to_string(c.handedness)); },
                    [](DeviceCapabilities& c, const std::string& h) {
                      ROBOSSIS_THROW_UNLESS(h == "right" || h == "left", "handedness = '" << h << "'; expected 'right' or 'left'");
                      c.handedness = h == "right" ? Handedness::kRight : Handedness::kLeft;
                    }, "'right' or 'left'.")
      .def_readwrite("has_wrist", &DeviceCapabilities::has_wrist, "The device measures the handle orientation (wrist).")
      .def_readwrite("has_active_wrist", &DeviceCapabilities::has_active_wrist, "The wrist renders torques.")
      .def_readwrite("has_gripper", &DeviceCapabilities::has_gripper, "The device has a gripper (DeviceReading.gripper_angle).")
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
      .def_property("sequence", [](const DeviceReading& r) { return r.sequence; },
                    [](DeviceReading& r, const IntArg& v) { r.sequence = int_value<std::uint64_t>(v, "sequence"); },
                    "Sample counter: advances by >= 1 for every new sample (the loop calls a sample stale if it does not).")
      .def_property("time", [](const DeviceReading& r) { return r.time; },
                    [](DeviceReading& r, double t) { r.time = finite_scalar(t, "time", "s"); },
                    "Device-clock time [s] of the sample (finite).")
      .def_property("position", [](const DeviceReading& r) { return to_numpy<3>(r.X_DH.position); },
                    [](DeviceReading& r, const py::object& p) { r.X_DH.position = vec3(p, "position"); },
                    "Handle position [m] in {D}, numpy (3,) (X_DH.position).")
      .def_property("rotation", [](const DeviceReading& r) { return to_numpy(r.X_DH.rotation); },
                    [](DeviceReading& r, const py::object& R) { r.X_DH.rotation = rotation3(R, "rotation"); },
                    "Handle rotation R_DH, numpy (3, 3).")
      .def_property("pose", [](const DeviceReading& r) { return r.X_DH; }, [](DeviceReading& r, const Pose& X) { r.X_DH = X; },
                    "Handle pose X_DH (handle {H} in {D}) as a Pose.")
      .def_property("linear_velocity", [](const DeviceReading& r) { return to_numpy<3>(r.V_D.linear); },
                    [](DeviceReading& r, const py::object& v) { r.V_D.linear = vec3(v, "linear_velocity"); },
                    "Handle linear velocity [m/s] (of the handle origin) in {D}, numpy (3,).")
      .def_property("angular_velocity", [](const DeviceReading& r) { return to_numpy<3>(r.V_D.angular); },
                    [](DeviceReading& r, const py::object& v) { r.V_D.angular = vec3(v, "angular_velocity"); },
                    "Handle angular velocity [rad/s] in {D}, numpy (3,).")
      .def_property("delta_joints", [](const DeviceReading& r) { return to_numpy<3>(r.delta_joints); },
                    [](DeviceReading& r, const py::object& v) { r.delta_joints = vec3(v, "delta_joints"); },
                    "Delta motor angles [rad] (SDK joints 0-2), numpy (3,).")
      .def_property("wrist_joints", [](const DeviceReading& r) { return to_numpy<3>(r.wrist_joints); },
                    [](DeviceReading& r, const py::object& v) { r.wrist_joints = vec3(v, "wrist_joints"); },
                    "Wrist joint angles [rad] (SDK joints 3-5), numpy (3,).")
      .def_readwrite("gripper_angle", &DeviceReading::gripper_angle, "Gripper angle [rad] (SDK joint 6), signed by handedness.")
      .def_property("buttons", [](const DeviceReading& r) { return r.buttons; },
                    [](DeviceReading& r, const IntArg& v) { r.buttons = int_value<std::uint32_t>(v, "buttons"); },
                    "Button bit mask: bit i set = button i pressed.")
      .def_readwrite("state", &DeviceReading::state, "DeviceState of the device at this sample.")
      .def_readwrite("fault", &DeviceReading::fault, "FaultReason of the device at this sample (NONE unless in fault).")
      .def("button", [](const DeviceReading& r, const IntArg& i) { return r.button(int_value<int>(i, "i", 0, 31)); }, "i"_a,
           "True when button i (0..31) is pressed.")
      .def("__repr__", &reading_repr);

  py::class_<DeviceCommand>(m, "DeviceCommand", "A force command in {D}; the device applies zero after `expiry`.")
      .def(py::init([](const py::object& force, const py::object& torque, double gripper_force, double expiry) {
             DeviceCommand c;
             if (!force.is_none()) c.force_D = vec3(force, "force");
             if (!torque.is_none()) c.torque_D = vec3(torque, "torque");
             c.gripper_force = finite_scalar(gripper_force, "gripper_force", "N");
             c.expiry = finite_scalar(expiry, "expiry", "s");
             return c;
           }),
           "force"_a = py::none(), "torque"_a = py::none(), "gripper_force"_a = 0.0, "expiry"_a = 0.0,
           "DeviceCommand(force [N] (3,), torque [N m] (3,), gripper_force [N], expiry [s] device clock).")
      .def_property("force", [](const DeviceCommand& c) { return to_numpy<3>(c.force_D); },
                    [](DeviceCommand& c, const py::object& f) { c.force_D = vec3(f, "force"); },
                    "Force [N] on the handle in {D}, numpy (3,).")
      .def_property("torque", [](const DeviceCommand& c) { return to_numpy<3>(c.torque_D); },
                    [](DeviceCommand& c, const py::object& t) { c.torque_D = vec3(t, "torque"); },
                    "Torque [N m] about the handle origin in {D}, numpy (3,).")
      .def_readwrite("gripper_force", &DeviceCommand::gripper_force, "Gripper force [N], positive closes.")
      .def_property("expiry", [](const DeviceCommand& c) { return c.expiry; },
                    [](DeviceCommand& c, double t) { c.expiry = finite_scalar(t, "expiry", "s"); },
                    "Device-clock time [s] after which the command is void and the device applies zero (finite).")
      .def("__repr__", [](const DeviceCommand& c) {
        std::ostringstream s;
        s << "DeviceCommand(force=" << fmt(c.force_D) << ", torque=" << fmt(c.torque_D) << ", gripper_force=" << c.gripper_force
          << ", expiry=" << c.expiry << ")";
        return s.str();
      });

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
      .def("write",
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
      .def("fault_message", [](const HapticDevice& d) { return std::string(d.fault_message()); },
           "Detail of the last fault (e.g. the Python exception); empty if none.")
      .def("__repr__", [](const HapticDevice& d) {
        return "<HapticDevice '" + d.capabilities().name + "' state=" + to_string(d.state()) + ">";
      });

  py::class_<NullDevice, HapticDevice, std::shared_ptr<NullDevice>>(m, "NullDevice",
                                                                    "A device that reports the origin and ignores commands.")
      .def(py::init<>(), "A closed NullDevice: after open(), reads give the identity pose with a rising sequence.");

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

}  // namespace robossis::python
