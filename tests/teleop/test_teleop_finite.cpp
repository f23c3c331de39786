/// Finite input never gives a non-finite output with a success status: the teleoperation mapper (scale
/// bounds, overflowing targets).
#include <limits>

#include <gtest/gtest.h>

#include "robossis/teleop/mapper.hpp"
#include "support/expect_invalid.hpp"

namespace {

using namespace robossis;
using robossis::test::expect_invalid;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(TeleopMapperFinite, RejectsScalesBeyondTheDocumentedMaximum) {
  expect_invalid([] { (void)TeleopMapper(kInf, kInf, 1e308); }, "scale = 1e+308");
  expect_invalid([] { (void)TeleopMapper(1.0, 1.0, kTeleopMaxScale * 2); }, "scale");
  TeleopMapper m(1.0, 1.0);
  expect_invalid([&] { m.set_rotation_scale(1e308); }, "rotation_scale = 1e+308");
  EXPECT_NO_THROW(m.set_scale(kTeleopMaxScale));
  EXPECT_NO_THROW(m.set_rotation_scale(kTeleopMaxScale));
  expect_invalid([] { (void)TeleopMapper(kNan, 1.0); }, "max_linear_velocity");
  expect_invalid([] { (void)TeleopMapper(1.0, -0.0); }, "max_angular_velocity");
}

TEST(TeleopMapperFinite, AnOverflowingTargetIsRefusedNotReturned) {
  // No caps (inf) and the largest scale: device steps of 1e305 m give a target of 1e308 m (finite, so it
  // is followed), then one whose sum overflows: refused, the last target held.
  for (MapperMode mode : {MapperMode::kSo3, MapperMode::kPaper}) {
    TeleopMapper m(kInf, kInf, kTeleopMaxScale, mode);
    m.reset(Vector3d::Zero(), Matrix3d::Identity(), Vector3d::Zero(), Matrix3d::Identity());
    const MapperOutput first = m.step(Vector3d(1e305, 0, 0), Matrix3d::Identity(), 1.0);
    ASSERT_EQ(first.status, MapperStatus::kOk);
    ASSERT_TRUE(first.robot_position.allFinite());
    const MapperOutput second = m.step(Vector3d(2e305, 0, 0), Matrix3d::Identity(), 1.0);
    EXPECT_EQ(second.status, MapperStatus::kInvalidInput);
    EXPECT_TRUE(second.robot_position.allFinite());
    EXPECT_EQ(second.robot_position, first.robot_position);
    EXPECT_TRUE(m.robot_position().allFinite());
  }
}

}  // namespace
