// Fuzz target: the replay CSV reader. The input bytes are written to a fresh temporary file and read with
// CsvReplayScript. Either the constructor refuses the file (InvalidArgument or FileError, nothing else may
// escape) or the script it gives samples, at its start, its end, between and outside, a finite pose with a
// rotation, a finite gripper angle within the scripts' bound, and a finite non-negative duration.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <system_error>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/device_script.hpp"

namespace {
// One file per process, rewritten for every input: libFuzzer may run several processes (-jobs) at once.
std::string scratch_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("robossis_fuzz_csv_replay_" + std::to_string(reinterpret_cast<std::uintptr_t>(&path)) + "_" +
        std::to_string(static_cast<unsigned long long>(std::random_device{}())) + ".csv"))
          .string();
  return path;
}

void check_sample(const robossis::CsvReplayScript& script, double t) {
  robossis::ScriptSample s;
  script.sample(t, s);
  if (!s.X_DH.position.allFinite() || !robossis::is_rotation(s.X_DH.rotation, 1e-6)) std::abort();
  if (!std::isfinite(s.gripper_angle) || std::abs(s.gripper_angle) > robossis::kScriptMaxGripperAngle) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  try {
    const robossis::CsvReplayScript script(path);
    const double d = script.duration();
    if (!std::isfinite(d) || d < 0 || script.size() == 0) std::abort();
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (const double t : {0.0, 0.25 * d, 0.5 * d, d, 2 * d + 1, -1.0, nan, inf, -inf}) check_sample(script, t);
  } catch (const robossis::InvalidArgument&) {
  } catch (const robossis::FileError&) {
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  return 0;
}
