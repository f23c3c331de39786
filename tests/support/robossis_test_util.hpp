/// @file
/// Shared helpers of the Robossis tests: seeded random reachable poses and the bundled URDF text.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/robot/ik.hpp"
#include "support/random.hpp"

namespace robossis::test {

/// A pose around home: translation within +-t (x, y) and +-tz (z), rotation vector within +-a per axis.
inline Pose random_pose_near_home(Rng& rng, const RobossisModel& m, double t = 0.12, double tz = 0.06,
                                  double a = 0.45) {
  const Eigen::Vector3d dp(uniform(rng, -t, t), uniform(rng, -t, t), uniform(rng, -tz, tz));
  return {m.home_position + dp, so3_exp(uniform_vector(rng, -a, a)) * m.home_rotation};
}

/// n poses that the IK reports within every joint limit (rejection sampling).
inline std::vector<Pose> reachable_poses(Rng& rng, const RobossisModel& m, std::size_t n) {
  std::vector<Pose> out;
  out.reserve(n);
  while (out.size() < n) {
    const Pose X = random_pose_near_home(rng, m);
    if (ik(m, X).ok()) out.push_back(X);
  }
  return out;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string bundled_urdf_path() { return std::string(ROBOSSIS_URDF_DIR) + "/robossis.urdf"; }

/// Replace the first occurrence of `from` (which must exist) by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not found in the URDF text");
  return text.replace(pos, from.size(), to);
}

/// Remove the XML element that starts at the first occurrence of `start` and ends with the first `end`
/// after it (inclusive).
inline std::string removed(std::string text, const std::string& start, const std::string& end) {
  const auto a = text.find(start);
  if (a == std::string::npos) throw std::runtime_error("test setup: '" + start + "' not found in the URDF text");
  const auto b = text.find(end, a);
  if (b == std::string::npos) throw std::runtime_error("test setup: '" + end + "' not found after '" + start + "'");
  return text.erase(a, b + end.size() - a);
}

}  // namespace robossis::test
