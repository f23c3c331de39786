// CsvReplayScript on malformed files: every bad cell is an InvalidArgument naming the line, the column and
// the text, never a silently clamped or truncated value; good files keep their exact values.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/device_script.hpp"

namespace {

using robossis::CsvReplayScript;
using robossis::InvalidArgument;
using robossis::ScriptSample;
using ::testing::HasSubstr;

/// Writes a two-row replay whose second row's buttons and gripper cells are the given texts.
std::string write_replay(const std::string& name, const std::string& buttons, const std::string& gripper = "0") {
  const auto path = std::filesystem::temp_directory_path() / ("robossis_test_replay_" + name + ".csv");
  std::ofstream f(path);
  f << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz,gripper,buttons\n";
  f << "0,0,0,0,1,0,0,0,0,0\n";
  f << "0.5,0.01,0,0,1,0,0,0," << gripper << "," << buttons << "\n";
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    CsvReplayScript replay(path);
  } catch (const InvalidArgument& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  ADD_FAILURE() << "no InvalidArgument for " << path;
  return {};
}

TEST(CsvReplay, ButtonsMustBeAnUnsignedThirtyTwoBitMask) {
  for (const std::string bad :
       {"-5", "1.5", "123456789012345678901234567890", "4294967296", "1e3", "0x3", "+1", "3 4", "nan"}) {
    const std::string msg = error_of(write_replay("bad_buttons", bad));
    EXPECT_THAT(msg, HasSubstr("line 3")) << bad;
    EXPECT_THAT(msg, HasSubstr("'buttons'")) << bad;
    EXPECT_THAT(msg, HasSubstr("'" + bad + "'")) << bad;
  }
  // The largest mask and an ordinary one keep their exact value.
  for (const std::uint32_t good : {4294967295u, 5u}) {
    const std::string path = write_replay("good_buttons", std::to_string(good));
    const CsvReplayScript replay(path);
    ScriptSample s;
    replay.sample(0.5, s);
    EXPECT_EQ(s.buttons, good);
    replay.sample(0.0, s);
    EXPECT_EQ(s.buttons, 0u);
    std::filesystem::remove(path);
  }
}

TEST(CsvReplay, NumberCellsMustParseWhole) {
  const std::string msg = error_of(write_replay("bad_gripper", "0", "0.1abc"));
  EXPECT_THAT(msg, HasSubstr("'gripper'"));
  EXPECT_THAT(msg, HasSubstr("'0.1abc' is not a number"));
  // A position cell with trailing garbage is refused too (it used to be read as its numeric prefix).
  const auto path = std::filesystem::temp_directory_path() / "robossis_test_replay_bad_x.csv";
  {
    std::ofstream f(path);
    f << "time,dev_x,dev_y,dev_z,dev_qw,dev_qx,dev_qy,dev_qz\n0,0,0,0,1,0,0,0\n0.5,0.01m,0,0,1,0,0,0\n";
  }
  const std::string msg_x = error_of(path.string());
  EXPECT_THAT(msg_x, HasSubstr("line 3 column 'dev_x': '0.01m' is not a number"));
}

TEST(CsvReplay, EmptyOptionalCellsKeepTheirDefaults) {
  const std::string path = write_replay("empty_optional", "", "");
  const CsvReplayScript replay(path);
  ScriptSample s;
  replay.sample(0.5, s);
  EXPECT_EQ(s.buttons, 0u);
  EXPECT_EQ(s.gripper_angle, 0.0);
  EXPECT_NEAR(s.X_DH.position.x(), 0.01, 1e-15);
  std::filesystem::remove(path);
}

}  // namespace
