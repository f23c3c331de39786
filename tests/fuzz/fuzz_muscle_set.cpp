// Fuzz target: the muscle-set JSON loader, then the tick's evaluation of what it loaded. Any input must
// either load or throw robossis::InvalidArgument / robossis::FileError; a set that loads must give a finite
// wrench for the poses and twists drawn from the input's tail (or say kInvalidInput), never crash, hang,
// leak or trip a sanitizer. The first byte splits the input: that many bytes of the tail are poses.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "fuzz_bytes.hpp"
#include "robossis/core/check.hpp"
#include "robossis/tissue/load_muscles.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t tail = std::min<std::size_t>(data[0], size - 1);
  const std::string json(reinterpret_cast<const char*>(data + 1), size - 1 - tail);
  robossis::MuscleSet set;
  try {
    set = robossis::parse_muscle_set(json, {}, "fuzz");
  } catch (const robossis::InvalidArgument&) {
    return 0;
  } catch (const robossis::FileError&) {
    return 0;
  }
  robossis::fuzz::ByteReader bytes{data + size - tail, tail};
  // Odd mode byte: the raw bits of a double (NaN, inf, huge); even: a value in [-range, range].
  const auto value = [&](double range) {
    const std::uint8_t mode = bytes.byte();
    if (mode & 1u) return bytes.raw();
    return range * (static_cast<double>(bytes.byte()) / 127.5 - 1.0);
  };
  const auto vector3 = [&](double range) {
    const double x = value(range), y = value(range), z = value(range);
    return robossis::Vector3d(x, y, z);
  };
  for (int k = 0; k < 4; ++k) {
    robossis::Pose X{robossis::Vector3d(0, 0, 0.25), robossis::Matrix3d::Identity()};
    X.position += vector3(0.5);
    const robossis::Vector3d v = vector3(1.0), w = vector3(5.0);
    const robossis::Twist V{v, w};
    const robossis::MuscleWrenchResult r = robossis::muscle_wrench(set, X, V);
    if (!r.wrench_F.is_finite()) std::abort();
    if (r.status == robossis::MuscleStatus::kOk && !(r.peak_tension >= 0.0)) std::abort();
  }
  return 0;
}
