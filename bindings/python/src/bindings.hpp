// One bind_<area>() per source file of the Python module.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

namespace robossis {
class HapticDevice;
}

namespace robossis::python {

void bind_core(pybind11::module_& m);
void bind_contact(pybind11::module_& m);
void bind_robot(pybind11::module_& m);
void bind_scene(pybind11::module_& m);
void bind_sigma7(pybind11::module_& m);
void bind_device(pybind11::module_& m);
/// Optional areas (teleop, sim, imaging): each is compiled only when its header is present
/// (__has_include), see extra.cpp.
void bind_extra(pybind11::module_& m);
void bind_teleop(pybind11::module_& m);
void bind_imaging(pybind11::module_& m);

/// Loader bindings record the path they were given, so the FileError translator can tell a missing file
/// (FileNotFoundError) from a malformed one (ValueError).
void set_last_path(const std::string& path);

/// A KeyboardInterrupt or SystemExit raised inside a Python HapticDevice while C++ drives it is kept by the
/// device, not turned into a device fault (device.cpp). device_interrupted: one is kept (false for C++
/// devices; no GIL needed). raise_device_interrupt: re-raise it and forget it (GIL held); no-op without one.
bool device_interrupted(const HapticDevice& device) noexcept;
/// A HapticDevice implemented in Python (only those keep interrupts).
bool is_python_device(const HapticDevice& device) noexcept;
void raise_device_interrupt(HapticDevice& device);

}  // namespace robossis::python
