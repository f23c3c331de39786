/// @file
/// Replay of a recorded session CSV as a scripted hand motion for the simulated sigma.7 (the DeviceScript
/// interface of device/device_script.hpp). Construction reads the file, allocates and throws FileError /
/// InvalidArgument naming the file and line; sample() is noexcept and heap-free.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/tolerances.hpp"
#include "robossis/core/types.hpp"
#include "robossis/device/device_script.hpp"

namespace robossis {

/// Replay of a recorded CSV with a header row naming the columns `time`, `dev_x`, `dev_y`, `dev_z`,
/// `dev_qw`, `dev_qx`, `dev_qy`, `dev_qz` (unit quaternion of R_DH; normalised here) and optionally
/// `gripper` and `buttons` (the SessionRecorder writes all of them). Linear/geodesic interpolation between
/// rows; times must increase. Throws FileError / InvalidArgument naming the file and line.
class CsvReplayScript final : public DeviceScript {
 public:
  explicit CsvReplayScript(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw FileError("cannot open the replay CSV '" + path + "'");
    const Columns col = read_header(in, path);
    CsvRow row{path, 1, col, {}};
    std::string line;
    while (std::getline(in, line)) {
      ++row.line;
      if (trim(line).empty()) continue;
      row.cells.clear();
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) row.cells.push_back(trim(cell));
      rows_.push_back(parse_row(row));
    }
    ROBOSSIS_THROW_UNLESS(!rows_.empty(), "replay CSV '" << path << "' has no data rows");
    t0_ = rows_.front().time;
  }
  /// t = 0 is the first row's time.
  void sample(double t, ScriptSample& out) const noexcept override {
    out = ScriptSample{};
    t = (t > 0.0 ? t : 0.0) + t0_;  // a NaN t holds the first row
    const auto it =
        std::upper_bound(rows_.begin(), rows_.end(), t, [](double x, const Waypoint& w) { return x < w.time; });
    const Waypoint& b = it == rows_.end() ? rows_.back() : *it;
    const Waypoint& a = it == rows_.begin() ? rows_.front() : (it == rows_.end() ? rows_.back() : *(it - 1));
    const double s = b.time > a.time ? std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0) : 0.0;
    out.X_DH = interpolate_pose(a.pose, b.pose, s);
    out.buttons = a.buttons;
    out.gripper_angle = a.gripper_angle + s * (b.gripper_angle - a.gripper_angle);
  }
  [[nodiscard]] double duration() const noexcept override { return rows_.back().time - t0_; }
  [[nodiscard]] std::size_t size() const noexcept { return rows_.size(); }

 private:
  using Columns = std::map<std::string, int>;

  /// One data row of the file being read: its cells, and what an error message names.
  struct CsvRow {
    const std::string& path;
    int line;
    const Columns& columns;
    std::vector<std::string> cells;

    /// Index of column `name`, -1 when the header has none.
    [[nodiscard]] int column(const char* name) const {
      const auto it = columns.find(name);
      return it == columns.end() ? -1 : it->second;
    }
    [[nodiscard]] std::string where(const char* name) const {
      std::ostringstream o;
      o << "replay CSV '" << path << "' line " << line << " column '" << name << "'";
      return o.str();
    }
    /// A number the column needs: the whole cell must parse (no "1.5abc"); a missing or empty cell is NaN and
    /// is judged by the caller (required columns refuse it, optional ones keep their default).
    [[nodiscard]] double number(const char* name) const {
      const int k = column(name);
      if (k < 0 || k >= static_cast<int>(cells.size()) || cells[static_cast<std::size_t>(k)].empty())
        return std::nan("");
      const std::string& c = cells[static_cast<std::size_t>(k)];
      char* end = nullptr;
      const double d = std::strtod(c.c_str(), &end);
      ROBOSSIS_THROW_UNLESS(end == c.c_str() + c.size(), where(name) << ": '" << c << "' is not a number");
      return d;
    }
  };

  /// The header row's column indices; throws unless every required column is named.
  static Columns read_header(std::istream& in, const std::string& path) {
    std::string line;
    ROBOSSIS_THROW_UNLESS(static_cast<bool>(std::getline(in, line)), "replay CSV '" << path << "' is empty");
    Columns col;
    std::stringstream ss(line);
    std::string name;
    int i = 0;
    while (std::getline(ss, name, ',')) col[trim(name)] = i++;
    const char* required[] = {"time", "dev_x", "dev_y", "dev_z", "dev_qw", "dev_qx", "dev_qy", "dev_qz"};
    for (const char* r : required)
      ROBOSSIS_THROW_UNLESS(col.count(r) != 0, "replay CSV '" << path << "' has no column '" << r << "'");
    return col;
  }

  /// A buttons cell: a bit mask, decimal digits only, at most 2^32 - 1 (no sign, no fraction, no exponent).
  static std::uint32_t parse_buttons(const CsvRow& row, const std::string& c) {
    std::uint64_t mask = 0;
    bool digits = true;
    for (const char ch : c) {
      if (ch < '0' || ch > '9' || mask > 0xFFFFFFFFull) {
        digits = false;
        break;
      }
      mask = mask * 10 + static_cast<std::uint64_t>(ch - '0');
    }
    ROBOSSIS_THROW_UNLESS(digits && mask <= 0xFFFFFFFFull,
                          row.where("buttons")
                              << ": '" << c << "'; expected a bit mask, an integer in [0, 4294967295]");
    return static_cast<std::uint32_t>(mask);
  }

  /// The waypoint of one data row, checked on its own and against the previous row.
  [[nodiscard]] Waypoint parse_row(const CsvRow& row) const {
    const std::string& path = row.path;
    const int lineno = row.line;
    Waypoint w;
    w.time = row.number("time");
    const Vector3d p(row.number("dev_x"), row.number("dev_y"), row.number("dev_z"));
    const Eigen::Quaterniond q(row.number("dev_qw"), row.number("dev_qx"), row.number("dev_qy"), row.number("dev_qz"));
    ROBOSSIS_THROW_UNLESS(std::isfinite(w.time) && p.allFinite() && q.coeffs().allFinite() &&
                              q.norm() > kReplayQuaternionNormFloor,
                          "replay CSV '" << path << "' line " << lineno << ": non-finite time, position or quaternion");
    ROBOSSIS_THROW_UNLESS(rows_.empty() || w.time > rows_.back().time, "replay CSV '" << path << "' line " << lineno
                                                                                      << ": time " << w.time
                                                                                      << " s does not increase");
    ROBOSSIS_THROW_UNLESS(rows_.empty() || (p - rows_.back().pose.position).allFinite(),
                          "replay CSV '" << path << "' line " << lineno << ": position [" << p.transpose()
                                         << "] m is too far from the previous row's to interpolate (the "
                                            "difference overflows)");
    w.pose = {p, q.normalized().toRotationMatrix()};
    if (row.column("gripper") >= 0) {
      const double g = row.number("gripper");
      if (!std::isnan(g)) w.gripper_angle = g;
    }
    ROBOSSIS_THROW_UNLESS(std::abs(w.gripper_angle) <= kScriptMaxGripperAngle,
                          "replay CSV '" << path << "' line " << lineno << ": gripper " << w.gripper_angle
                                         << " rad; expected |angle| <= " << kScriptMaxGripperAngle);
    const int ib = row.column("buttons");
    if (ib >= 0 && ib < static_cast<int>(row.cells.size()) && !row.cells[static_cast<std::size_t>(ib)].empty())
      w.buttons = parse_buttons(row, row.cells[static_cast<std::size_t>(ib)]);
    return w;
  }

  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  std::vector<Waypoint> rows_;
  double t0_ = 0.0;
};

}  // namespace robossis
