// Fuzz target: a recorded session. The input bytes build a waypoint script for the simulated sigma.7
// (times, positions, rotations and gripper angles from raw doubles: NaN, inf, huge), its sample period and
// hand-model switch, the recorder's capacity and every tick's dt (mostly 1 ms, sometimes a raw value, so
// also zero, negative, NaN and too long); a HapticLoop with ideal drives runs a few hundred ticks and a
// SessionRecorder records each one. Configuration may refuse the bytes (InvalidArgument); once running,
// checks: an ok tick has a finite commanded and achieved pose, joints, wrench and device force; the
// recorder keeps or counts every tick; summary(), tracking_error() and device_deviation() are finite and
// non-negative; write_csv writes a header plus one line per kept row.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/session/session_recorder.hpp"
#include "fuzz_bytes.hpp"

namespace {

using namespace robossis;

struct Bytes : robossis::fuzz::ByteReader {
  // Mostly small numbers around the device workspace (a few cm), sometimes the IEEE specials and raw bits.
  double value(double unit) {
    const std::uint8_t k = byte();
    switch (k % 16) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return (k & 16 ? -1 : 1) * std::numeric_limits<double>::infinity();
      case 2: return raw();
      case 3: return (k & 16 ? -1 : 1) * 1e300;
      default: return unit * (static_cast<double>(byte()) - 128.0) / 128.0;
    }
  }
};

bool finite_pose(const Pose& X) { return X.position.allFinite() && X.rotation.allFinite(); }

void check_summary(const TrackingErrorSummary& e) {
  for (const double x : {e.max_translation_mm, e.rms_translation_mm, e.max_rotation_deg, e.rms_rotation_deg})
    if (!std::isfinite(x) || x < 0) std::abort();
  if (e.rms_translation_mm > e.max_translation_mm * (1 + 1e-12) + 1e-300) std::abort();
}

std::string scratch_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("robossis_fuzz_session_" + std::to_string(static_cast<unsigned long long>(std::random_device{}())) + ".csv"))
          .string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scene scene = default_scene();
  const RobossisModel& robot = scene.robot;
  static const Sigma7Model sigma7;
  Bytes in{{data, size}};

  std::vector<Waypoint> wps(1 + in.byte() % 6);
  double time = 0.0;
  for (Waypoint& w : wps) {
    const std::uint8_t k = in.byte();
    time += k % 8 == 0 ? in.value(1.0) : 0.02 + 0.3 * (k / 256.0);
    w.time = time;
    w.pose.position = Vector3d(in.value(0.05), in.value(0.05), in.value(0.05));
    const Eigen::Quaterniond q(1.0, in.value(0.3), in.value(0.3), in.value(0.3));
    const double n = q.norm();
    if (std::isfinite(n) && n < 1e100) w.pose.rotation = q.normalized().toRotationMatrix();
    else w.pose.rotation << q.w(), q.x(), 0, 0, 1, 0, 0, 0, q.y();  // not a rotation: the script must refuse it
    w.gripper_angle = k & 8 ? in.value(1.0) : 0.0;
    w.buttons = in.byte() & 3;  // button 0 is the loop's clutch
  }
  SimulatedSigma7Options opt;
  const std::uint8_t flags = in.byte();
  if (flags & 1) opt.sample_period = in.value(0.002);
  opt.hand_model = (flags & 2) != 0;
  HapticLoopConfig config;
  config.drive.mode = DriveMode::kIdeal;
  const std::size_t capacity = 16 + in.byte() * 2;
  std::unique_ptr<SimulatedSigma7> device;
  try {
    device = std::make_unique<SimulatedSigma7>(sigma7, std::make_shared<WaypointScript>(std::move(wps)), opt);
  } catch (const InvalidArgument&) {
    return 0;
  }
  const TeleopMapper mapper(0.025, 0.3, 1.0, flags & 4 ? MapperMode::kPaper : MapperMode::kSo3);
  HapticLoop loop(scene, *device, mapper, config);
  try {
    loop.start();
  } catch (const InvalidArgument&) {
    return 0;  // e.g. the first sample was not valid
  }
  SessionRecorder recorder(capacity, mapper);

  const int ticks = 50 + in.byte();
  for (int n = 0; n < ticks; ++n) {
    const std::uint8_t k = in.byte();
    const double dt = k % 32 == 0 ? in.value(0.01) : 1e-3;
    const HapticSnapshot& s = loop.tick(dt);
    if (s.status == LoopStatus::kOk) {
      if (!finite_pose(s.X_FM_command) || !finite_pose(s.X_FM) || !s.q.allFinite()) std::abort();
      if (!is_rotation(s.X_FM.rotation, 1e-6) || !is_rotation(s.X_FM_command.rotation, 1e-6)) std::abort();
      if (!s.wrench_F.force.allFinite() || !s.wrench_F.torque.allFinite() || !s.command.force_D.allFinite() ||
          !s.command.torque_D.allFinite())
        std::abort();
    }
    recorder.record(s);
  }
  if (recorder.rows().size() + recorder.dropped() != static_cast<std::size_t>(ticks)) std::abort();

  const SessionSummary sum = recorder.summary();
  if (sum.ticks != recorder.rows().size()) std::abort();
  for (const double x : {sum.duration, sum.peak_force, sum.peak_device_force, sum.contact_time, sum.max_penetration})
    if (!std::isfinite(x) || x < 0) std::abort();
  if (!std::isfinite(sum.first_contact) || (sum.first_contact < 0 && sum.first_contact != -1.0)) std::abort();
  check_summary(recorder.tracking_error());
  check_summary(recorder.device_deviation());
  check_summary(recorder.device_deviation(0.05));

  const std::string path = scratch_path();
  recorder.write_csv(path);
  {
    std::ifstream csv(path);
    std::string line;
    std::size_t lines = 0;
    while (std::getline(csv, line)) ++lines;
    if (lines != recorder.rows().size() + 1) std::abort();
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  return 0;
}
