// Shared helpers of the robossis Python bindings: numpy input validation with messages that name the
// argument and what was expected, conversions to Eigen fixed-size types, and repr formatting.
//
// Input policy (docs/python.md, "Errors"):
// - A numpy array must have dtype float64, be C-contiguous and have the expected shape; nothing is copied
//   or converted silently. A Python list/tuple is converted with numpy.asarray(dtype=float64).
// - Every value must be finite; rotations must be orthonormal with det +1 within 1e-9.
// - Violations raise robossis::InvalidArgument, which the module translates to ValueError.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/types.hpp"

namespace robossis::python {

namespace py = pybind11;
using namespace pybind11::literals;

/// "(5, 2)" for a numpy shape.
inline std::string shape_string(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s << (k ? ", " : "") << a.shape(k);
  if (a.ndim() == 1) s << ",";
  s << ")";
  return s.str();
}

inline std::string dtype_string(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

/// Shape pattern: -1 = any N (>= 0).
inline std::string pattern_string(const std::vector<py::ssize_t>& shape) {
  std::ostringstream s;
  s << "(";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    s << (k ? ", " : "");
    if (shape[k] < 0) s << "N";
    else s << shape[k];
  }
  if (shape.size() == 1) s << ",";
  s << ")";
  return s.str();
}

/// Validated float64 C-contiguous array of the given shape (entries -1 match any size).
/// `finite`: also require every entry finite.
inline py::array_t<double, py::array::c_style> as_array(const py::handle& obj, const char* name,
                                                        const std::vector<py::ssize_t>& shape, bool finite = true) {
  // Built only for an error message: the happy path must stay cheap (per-call overhead).
  const auto expected = [&shape] { return std::string("a float64 array of shape ") + pattern_string(shape); };
  py::array a;
  if (py::isinstance<py::array>(obj)) {
    a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().is(py::dtype::of<double>())) {
      ROBOSSIS_THROW_UNLESS(false, name << ": expected " << expected() << ", got " << dtype_string(a) << " "
                                        << shape_string(a));
    }
  } else {
    if (obj.is_none() || py::isinstance<py::str>(obj) ||
        !(py::isinstance<py::sequence>(obj) || py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj))) {
      ROBOSSIS_THROW_UNLESS(false, name << ": expected " << expected() << ", got "
                                        << py::str(py::type::of(obj)).cast<std::string>());
    }
    try {
      a = py::module_::import("numpy").attr("asarray")(obj, "dtype"_a = "float64");
    } catch (py::error_already_set& e) {
      ROBOSSIS_THROW_UNLESS(false, name << ": expected " << expected() << " (or a nested list of numbers), got "
                                        << py::str(py::type::of(obj)).cast<std::string>()
                                        << " that numpy cannot convert: " << e.what());
    }
  }
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t k = 0; ok && k < shape.size(); ++k)
    ok = shape[k] < 0 || a.shape(static_cast<py::ssize_t>(k)) == shape[k];
  ROBOSSIS_THROW_UNLESS(ok,
                        name << ": expected " << expected() << ", got " << dtype_string(a) << " " << shape_string(a));
  ROBOSSIS_THROW_UNLESS((a.flags() & py::array::c_style) != 0,
                        name << ": expected a C-contiguous float64 array of shape " << pattern_string(shape)
                             << ", got a non-contiguous array " << shape_string(a) << " (use numpy.ascontiguousarray)");
  auto out = py::array_t<double, py::array::c_style>::ensure(a);
  if (finite) {
    const double* p = out.data();
    const py::ssize_t n = out.size();
    for (py::ssize_t k = 0; k < n; ++k) {
      if (!std::isfinite(p[k])) {
        ROBOSSIS_THROW_UNLESS(false, name << ": entry " << k << " (flat index) is " << p[k]
                                          << "; expected finite values (no NaN/Inf)");
      }
    }
  }
  return out;
}

inline double finite_scalar(double x, const char* name, const char* unit) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(x), name << " = " << x << " " << unit << "; expected a finite value");
  return x;
}

inline Vector3d vec3(const py::handle& obj, const char* name) {
  const auto a = as_array(obj, name, {3});
  return Eigen::Map<const Vector3d>(a.data());
}

template <int N>
inline Eigen::Matrix<double, N, 1> vecn(const py::handle& obj, const char* name) {
  const auto a = as_array(obj, name, {N});
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data());
}

inline Matrix3d mat3(const py::handle& obj, const char* name) {
  const auto a = as_array(obj, name, {3, 3});
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
}

/// A 3x3 rotation matrix (orthonormal, det +1 within kRotationTolerance).
inline Matrix3d rotation3(const py::handle& obj, const char* name) {
  const Matrix3d R = mat3(obj, name);
  validate_rotation(R, name);
  return R;
}

/// Number of rows of a validated (N, ...) array.
inline py::ssize_t rows(const py::array& a) { return a.ndim() > 0 ? a.shape(0) : 0; }

/// "[0.1, 0.2, 0.3]" for repr.
template <class Derived>
inline std::string fmt(const Eigen::MatrixBase<Derived>& v) {
  std::ostringstream s;
  s.precision(6);
  s << "[";
  for (Eigen::Index k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v.derived().data()[k];
  s << "]";
  return s.str();
}

inline std::string fmt_rot(const Matrix3d& R) {
  std::ostringstream s;
  s.precision(6);
  s << "[";
  for (int i = 0; i < 3; ++i) s << (i ? ", " : "") << fmt(R.row(i).eval());
  s << "]";
  return s.str();
}

/// Row-major numpy (3, 3) copy of a matrix.
inline py::array_t<double> to_numpy(const Matrix3d& R) {
  py::array_t<double> out({3, 3});
  auto m = out.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return out;
}

template <int N>
inline py::array_t<double> to_numpy(const Eigen::Matrix<double, N, 1>& v) {
  py::array_t<double> out(N);
  std::copy(v.data(), v.data() + N, out.mutable_data());
  return out;
}

}  // namespace robossis::python

namespace robossis::python {

/// A filesystem path argument (str or os.PathLike) as a string; anything else raises ValueError, and so does
/// an embedded NUL (the C++ loaders would silently open the path cut at the NUL).
inline std::string path_string(const py::handle& obj, const char* name) {
  const auto checked = [name](std::string s) {
    ROBOSSIS_THROW_UNLESS(s.find('\0') == std::string::npos, name << ": the path contains a NUL character at index "
                                                                  << s.find('\0') << "; expected a path without NUL");
    return s;
  };
  if (py::isinstance<py::str>(obj)) return checked(obj.cast<std::string>());
  py::object os = py::module_::import("os");
  if (py::isinstance(obj, os.attr("PathLike"))) {
    py::object s = os.attr("fspath")(obj);
    if (py::isinstance<py::str>(s)) return checked(s.cast<std::string>());
  }
  ROBOSSIS_THROW_UNLESS(false, name << ": expected a str or os.PathLike file path, got "
                                    << py::str(py::type::of(obj)).cast<std::string>());
  return {};
}

}  // namespace robossis::python

namespace robossis::python {

/// An integer argument checked by the binding instead of by pybind11's integer caster, which raises TypeError
/// for a negative value of an unsigned parameter or one that does not fit; the API promises ValueError naming
/// the argument and the valid range (int_value). Shown as `int` in signatures; accepts anything with
/// __index__ (int, numpy integers).
struct IntArg {
  py::object value;
};

/// The value of an integer argument in [lo, hi]; ValueError naming `name`, the value and the range otherwise.
template <class T>
T int_value(const py::handle& obj, const char* name, T lo = std::numeric_limits<T>::min(),
            T hi = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && sizeof(T) <= sizeof(long long), "an integer type of at most 64 bits");
  // +x: a one-byte type prints as a number, not a character.
  if (!obj || !PyIndex_Check(obj.ptr())) {
    ROBOSSIS_THROW_UNLESS(false,
                          name << ": expected an integer in [" << +lo << ", " << +hi << "], got "
                               << (obj ? py::str(py::type::of(obj)).cast<std::string>() : std::string("nothing")));
  }
  py::object v = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!v) throw py::error_already_set();
  int overflow = 0;
  const long long s = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (overflow == 0 && s == -1 && PyErr_Occurred()) throw py::error_already_set();
  bool ok = false;
  T out{};
  if constexpr (std::is_signed_v<T>) {
    ok = overflow == 0 && s >= static_cast<long long>(lo) && s <= static_cast<long long>(hi);
    out = static_cast<T>(s);
  } else {
    unsigned long long u = 0;
    if (overflow == 0 && s >= 0) {
      u = static_cast<unsigned long long>(s);
      ok = true;
    } else if (overflow > 0) {
      u = PyLong_AsUnsignedLongLong(v.ptr());
      ok = !(u == static_cast<unsigned long long>(-1) && PyErr_Occurred());
      if (!ok) PyErr_Clear();
    }
    ok = ok && u >= lo && u <= hi;
    out = static_cast<T>(u);
  }
  ROBOSSIS_THROW_UNLESS(ok, name << " = " << py::repr(v).cast<std::string>() << "; expected an integer in [" << +lo
                                 << ", " << +hi << "]");
  return out;
}

template <class T>
T int_value(const IntArg& a, const char* name, T lo = std::numeric_limits<T>::min(),
            T hi = std::numeric_limits<T>::max()) {
  return int_value<T>(a.value, name, lo, hi);
}

}  // namespace robossis::python

namespace robossis::python {

/// A robossis.Pose argument, or `fallback` for None; ValueError naming `name` for anything else.
inline Pose pose_arg(const py::object& obj, const char* name, const Pose& fallback) {
  if (obj.is_none()) return fallback;
  if (py::isinstance<Pose>(obj)) return obj.cast<Pose>();
  ROBOSSIS_THROW_UNLESS(false, name << ": expected a robossis.Pose or None, got "
                                    << py::str(py::type::of(obj)).cast<std::string>());
  return fallback;
}

inline double positive(double x, const char* name, const char* unit) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(x) && x > 0,
                        name << " = " << x << " " << unit << "; expected a finite value > 0");
  return x;
}

}  // namespace robossis::python

namespace pybind11::detail {

template <>
struct type_caster<robossis::python::IntArg> {
  PYBIND11_TYPE_CASTER(robossis::python::IntArg, const_name("int"));
  // Takes any object: the range (and type) check is the binding's, with a message naming the argument.
  bool load(handle src, bool) {
    if (!src) return false;
    value.value = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const robossis::python::IntArg& a, return_value_policy, handle) { return a.value.inc_ref(); }
};

}  // namespace pybind11::detail
