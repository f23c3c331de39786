/// @file
/// The library's error style.
/// - At API boundaries (constructors, factories, loaders, bindings) invalid input throws
///   robossis::InvalidArgument (a std::invalid_argument, so Python sees ValueError) with a message that
///   names the value and what was expected. ROBOSSIS_THROW_UNLESS builds that message.
/// - On the haptic-rate path nothing throws: functions are noexcept and return status values.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace robossis {

/// Invalid input at an API boundary. The message names the offending value and what was expected.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A file that cannot be read or parsed (loaders). Python sees FileNotFoundError / ValueError.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace robossis

/// Throw robossis::InvalidArgument unless `cond` holds. `message` is a stream expression, e.g.
/// `ROBOSSIS_THROW_UNLESS(k > 0, "stiffness k = " << k << " N/m, expected > 0")`.
#define ROBOSSIS_THROW_UNLESS(cond, message)                           \
  do {                                                                 \
    if (!(cond)) {                                                     \
      std::ostringstream robossis_throw_stream_;                       \
      robossis_throw_stream_ << message;                               \
      throw ::robossis::InvalidArgument(robossis_throw_stream_.str()); \
    }                                                                  \
  } while (false)
