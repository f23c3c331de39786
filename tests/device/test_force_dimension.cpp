// ForceDimensionDevice against the stand-in DHD API (fake_sdk/dhdc.h): call sequence, SI units passed
// unchanged, force enabling, the gripper sign by handedness, limits and watchdog, and SDK failures turning
// into a fault with the SDK's message and a zero force.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <dhdc.h>  // the stand-in in fake_sdk/

#include "fake_dhd.hpp"
#include "robossis/device/force_dimension.hpp"

namespace {

using robossis::DeviceCommand;
using robossis::DeviceReading;
using robossis::DeviceResult;
using robossis::DeviceState;
using robossis::FaultReason;
using robossis::ForceDimensionDevice;
using robossis::ForceDimensionOptions;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr const char* kSetForce = "dhdSetForceAndTorqueAndGripperForce";

class ForceDimension : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_dhd::reset();
    fake_dhd::device().id = 3;
  }
  static fake_dhd::Device& dev() { return fake_dhd::device(); }
  static std::vector<double> last_force() {
    const fake_dhd::Call* c = fake_dhd::last_call(kSetForce);
    return c != nullptr ? c->args : std::vector<double>{};
  }
  static bool last_force_is_zero() {
    const auto a = last_force();
    return a.size() == 8 && std::all_of(a.begin(), a.begin() + 7, [](double v) { return v == 0.0; });
  }
  static DeviceCommand command(double expiry = 1e9) {
    DeviceCommand c;
    c.force_D = {1.5, -2.0, 3.25};
    c.torque_D = {0.01, -0.02, 0.03};
    c.gripper_force = 0.8;
    c.expiry = expiry;
    return c;
  }
};

TEST_F(ForceDimension, OpenBySerialSetsLimitsAndWatchdogWithForcesOff) {
  ForceDimensionOptions o;
  o.serial_number = 1234;
  o.max_force = 10.0;
  o.max_torque = 0.15;
  o.max_gripper_force = 5.0;
  o.watchdog = 0.005;
  ForceDimensionDevice d(o);
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  EXPECT_EQ(d.state(), DeviceState::kDisabled);
  EXPECT_EQ(d.device_id(), 3);
  EXPECT_THAT(fake_dhd::call_names(),
              ElementsAre("dhdOpenSerial", "dhdGetSystemName", "dhdIsLeftHanded", "dhdHasWrist", "dhdHasActiveWrist",
                          "dhdHasGripper", "dhdHasActiveGripper", "dhdEnableForce", "dhdSetMaxForce", "dhdSetMaxTorque",
                          "dhdSetMaxGripperForce", "dhdSetWatchdog"));
  EXPECT_EQ(fake_dhd::last_call("dhdOpenSerial")->args, std::vector<double>({1234}));
  EXPECT_EQ(fake_dhd::last_call("dhdEnableForce")->args, std::vector<double>({DHD_OFF, 3}));
  EXPECT_EQ(fake_dhd::last_call("dhdSetMaxForce")->args, std::vector<double>({10.0, 3}));
  EXPECT_EQ(fake_dhd::last_call("dhdSetMaxTorque")->args, std::vector<double>({0.15, 3}));
  EXPECT_EQ(fake_dhd::last_call("dhdSetMaxGripperForce")->args, std::vector<double>({5.0, 3}));
  // 5 ms in the SDK's 125 us units.
  EXPECT_EQ(fake_dhd::last_call("dhdSetWatchdog")->args, std::vector<double>({40, 3}));
  EXPECT_EQ(d.capabilities().name, "sigma.7");
  EXPECT_EQ(d.capabilities().max_force, 10.0);
}

TEST_F(ForceDimension, OpenByIndexOrFirstDevice) {
  ForceDimensionOptions o;
  o.device_index = 2;
  ForceDimensionDevice a(o);
  ASSERT_EQ(a.open(), DeviceResult::kOk);
  EXPECT_EQ(fake_dhd::last_call("dhdOpenID")->args, std::vector<double>({2}));
  a.close();
  ForceDimensionDevice b;
  ASSERT_EQ(b.open(), DeviceResult::kOk);
  EXPECT_NE(fake_dhd::last_call("dhdOpen"), nullptr);
}

TEST_F(ForceDimension, OpenFailureReportsTheSdkMessageAndStaysClosed) {
  dev().fail_count["dhdOpen"] = 1;
  dev().error_text = "no device found";
  ForceDimensionDevice d;
  EXPECT_EQ(d.open(), DeviceResult::kFault);
  EXPECT_EQ(d.state(), DeviceState::kClosed);
  EXPECT_EQ(d.fault_reason(), FaultReason::kDisconnected);
  EXPECT_THAT(d.fault_message(), HasSubstr("no device found"));
  EXPECT_EQ(fake_dhd::last_call(kSetForce), nullptr);  // no device id: nothing to write to
  // A later open works.
  EXPECT_EQ(d.open(), DeviceResult::kOk);
}

TEST_F(ForceDimension, EnableForcesStartsFromZero) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  dev().calls.clear();
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  EXPECT_THAT(fake_dhd::call_names(), ElementsAre(kSetForce, "dhdEnableForce"));
  EXPECT_TRUE(last_force_is_zero());
  EXPECT_EQ(fake_dhd::last_call("dhdEnableForce")->args, std::vector<double>({DHD_ON, 3}));
  EXPECT_TRUE(dev().forces_on);
  EXPECT_EQ(d.state(), DeviceState::kEnabled);
}

TEST_F(ForceDimension, ReadPassesSiValuesAndTheFrameThrough) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  dev().position[0] = 0.012;
  dev().position[1] = -0.034;
  dev().position[2] = 0.056;
  // A rotation of 90 deg about z: handle x axis along device y.
  const double R[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  std::copy(&R[0][0], &R[0][0] + 9, &dev().rotation[0][0]);
  dev().linear_velocity[0] = 0.1;
  dev().linear_velocity[2] = -0.2;
  dev().angular_velocity[1] = 1.5;
  dev().delta_joints[0] = 0.3;
  dev().delta_joints[2] = -0.1;
  dev().wrist_joints[1] = 0.7;
  dev().gripper_angle = 0.25;
  dev().buttons = 0b101;
  dev().time = 12.5;
  DeviceReading r;
  ASSERT_EQ(d.read(r), DeviceResult::kOk);
  EXPECT_EQ(r.X_DH.position, robossis::Vector3d(0.012, -0.034, 0.056));
  EXPECT_EQ(r.X_DH.rotation(0, 1), -1.0);
  EXPECT_EQ(r.X_DH.rotation(1, 0), 1.0);
  EXPECT_EQ(r.X_DH.rotation.col(0), robossis::Vector3d(0, 1, 0));  // handle x in {D}
  EXPECT_EQ(r.V_D.linear, robossis::Vector3d(0.1, 0, -0.2));
  EXPECT_EQ(r.V_D.angular, robossis::Vector3d(0, 1.5, 0));
  EXPECT_EQ(r.delta_joints, robossis::Vector3d(0.3, 0, -0.1));
  EXPECT_EQ(r.wrist_joints, robossis::Vector3d(0, 0.7, 0));
  EXPECT_EQ(r.gripper_angle, 0.25);
  EXPECT_TRUE(r.button(0));
  EXPECT_FALSE(r.button(1));
  EXPECT_TRUE(r.button(2));
  EXPECT_EQ(r.time, 12.5);
  EXPECT_EQ(r.sequence, 1u);
  // Every read call went to the opened device.
  EXPECT_EQ(fake_dhd::last_call("dhdGetWristJointAngles")->args.back(), 3.0);
  ASSERT_EQ(d.read(r), DeviceResult::kOk);
  EXPECT_EQ(r.sequence, 2u);
  // TimeGuard: the SDK's cached sample, not new data: the sequence does not advance.
  dev().position_return = DHD_TIMEGUARD;
  ASSERT_EQ(d.read(r), DeviceResult::kOk);
  EXPECT_EQ(r.sequence, 2u);
}

TEST_F(ForceDimension, WriteSendsNewtonsInTheDeviceFrame) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  ASSERT_EQ(d.write(command()), DeviceResult::kOk);
  // Right-handed: a closing (positive) gripper force is negative in the SDK.
  EXPECT_EQ(last_force(), std::vector<double>({1.5, -2.0, 3.25, 0.01, -0.02, 0.03, -0.8, 3}));
  EXPECT_EQ(d.gripper_sign(), -1.0);
}

TEST_F(ForceDimension, LeftHandedDeviceFlipsTheGripperSign) {
  dev().left_handed = true;
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  EXPECT_EQ(d.capabilities().handedness, robossis::Handedness::kLeft);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  ASSERT_EQ(d.write(command()), DeviceResult::kOk);
  EXPECT_EQ(last_force()[6], 0.8);
}

TEST_F(ForceDimension, DisabledOrExpiredWritesZero) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.write(command()), DeviceResult::kOk);  // forces not enabled yet
  EXPECT_TRUE(last_force_is_zero());
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  dev().time = 2.0;
  ASSERT_EQ(d.write(command(/*expiry=*/1.999)), DeviceResult::kOk);
  EXPECT_TRUE(last_force_is_zero());
  EXPECT_EQ(d.expired_commands(), 1u);
  ASSERT_EQ(d.write(command(/*expiry=*/2.001)), DeviceResult::kOk);
  EXPECT_EQ(last_force()[0], 1.5);
}

TEST_F(ForceDimension, NonFiniteCommandIsRejectedWithoutAnSdkCall) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  dev().calls.clear();
  DeviceCommand c = command();
  c.force_D.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(d.write(c), DeviceResult::kRejected);
  EXPECT_EQ(fake_dhd::last_call(kSetForce), nullptr);
  EXPECT_EQ(d.state(), DeviceState::kEnabled);
}

TEST_F(ForceDimension, SaturationIsCountedNotAFault) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  dev().force_return = DHD_MOTOR_SATURATED;
  EXPECT_EQ(d.write(command()), DeviceResult::kOk);
  EXPECT_EQ(d.saturated_writes(), 1u);
  EXPECT_EQ(d.state(), DeviceState::kEnabled);
}

TEST_F(ForceDimension, WriteFailureIsAFaultWithTheSdkMessageAndZeroForce) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  dev().fail_count[kSetForce] = 1;
  dev().error_text = "USB communication timeout";
  dev().calls.clear();
  EXPECT_EQ(d.write(command()), DeviceResult::kFault);
  EXPECT_EQ(d.state(), DeviceState::kFault);
  EXPECT_EQ(d.fault_reason(), FaultReason::kSdkError);
  EXPECT_THAT(d.fault_message(), HasSubstr("USB communication timeout"));
  EXPECT_THAT(d.fault_message(), HasSubstr(kSetForce));
  // The failed command, then a zero force at once.
  EXPECT_EQ(dev().calls.size(), 3u);  // dhdGetTime, the failed write, the zero write
  EXPECT_TRUE(last_force_is_zero());
  // While in fault every write is a zero force.
  EXPECT_EQ(d.write(command()), DeviceResult::kFault);
  EXPECT_TRUE(last_force_is_zero());
  // An explicit re-enable clears the fault.
  EXPECT_EQ(d.enable_forces(true), DeviceResult::kOk);
  EXPECT_EQ(d.fault_reason(), FaultReason::kNone);
  EXPECT_EQ(d.write(command()), DeviceResult::kOk);
  EXPECT_EQ(last_force()[0], 1.5);
}

TEST_F(ForceDimension, ReadFailureIsAFaultWithZeroForce) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  ASSERT_EQ(d.write(command()), DeviceResult::kOk);
  dev().fail_count["dhdGetLinearVelocity"] = 1;
  dev().error_text = "device disconnected";
  DeviceReading r;
  EXPECT_EQ(d.read(r), DeviceResult::kFault);
  EXPECT_EQ(d.fault_reason(), FaultReason::kSdkError);
  EXPECT_THAT(d.fault_message(), HasSubstr("dhdGetLinearVelocity"));
  EXPECT_THAT(d.fault_message(), HasSubstr("device disconnected"));
  EXPECT_TRUE(last_force_is_zero());
}

TEST_F(ForceDimension, WatchdogForceOffBecomesAWatchdogFault) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  DeviceReading r;
  ASSERT_EQ(d.read(r), DeviceResult::kOk);
  dev().status[DHD_STATUS_FORCE] = 0;
  dev().status[DHD_STATUS_FORCEOFFCAUSE] = DHD_FORCEOFF_WATCHDOG;
  EXPECT_EQ(d.read(r), DeviceResult::kFault);
  EXPECT_EQ(d.fault_reason(), FaultReason::kWatchdog);
  EXPECT_TRUE(last_force_is_zero());
}

TEST_F(ForceDimension, CloseZeroesDisablesAndCloses) {
  ForceDimensionDevice d;
  ASSERT_EQ(d.open(), DeviceResult::kOk);
  ASSERT_EQ(d.enable_forces(true), DeviceResult::kOk);
  ASSERT_EQ(d.write(command()), DeviceResult::kOk);
  dev().calls.clear();
  d.close();
  EXPECT_THAT(fake_dhd::call_names(), ElementsAre(kSetForce, "dhdEnableForce", "dhdClose"));
  EXPECT_TRUE(last_force_is_zero());
  EXPECT_EQ(fake_dhd::last_call("dhdEnableForce")->args, std::vector<double>({DHD_OFF, 3}));
  EXPECT_EQ(d.state(), DeviceState::kClosed);
  DeviceReading r;
  EXPECT_EQ(d.read(r), DeviceResult::kNotOpen);
}

TEST_F(ForceDimension, OptionsAreValidated) {
  ForceDimensionOptions o;
  o.max_force = -1;
  EXPECT_THROW(ForceDimensionDevice{o}, robossis::InvalidArgument);
  o = {};
  o.watchdog = 0.1;  // beyond the SDK's 8-bit count of 125 us
  EXPECT_THROW(ForceDimensionDevice{o}, robossis::InvalidArgument);
  o = {};
  o.right_hand_gripper_close_sign = 0.5;
  EXPECT_THROW(ForceDimensionDevice{o}, robossis::InvalidArgument);
}

}  // namespace
