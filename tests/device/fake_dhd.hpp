// The scripted device behind fake_sdk/dhdc.h: tests set the state, read the call log and make any call
// fail (return -1 with an SDK error string) a given number of times.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fake_dhd {

struct Call {
  std::string name;
  std::vector<double> args;  ///< numeric arguments in order (the device id last, when the call takes one)
};

struct Device {
  // identity
  int id = 0;  ///< what dhdOpen* returns
  std::string name = "sigma.7";
  bool left_handed = false, wrist = true, active_wrist = true, gripper = true, active_gripper = true;
  // state
  double position[3] = {0, 0, 0};
  double rotation[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double linear_velocity[3] = {0, 0, 0}, angular_velocity[3] = {0, 0, 0};
  double delta_joints[3] = {0, 0, 0}, wrist_joints[3] = {0, 0, 0};
  double gripper_angle = 0.0;
  unsigned buttons = 0;
  double time = 0.0;
  int position_return = 0;       ///< return of dhdGetPositionAndOrientationFrame (e.g. DHD_TIMEGUARD)
  int force_return = 0;          ///< return of dhdSetForceAndTorqueAndGripperForce (e.g. DHD_MOTOR_SATURATED)
  std::array<int, 17> status{};  ///< dhdGetStatus; reset() sets power, connected and force on
  bool forces_on = false;
  // scripting
  std::map<std::string, int> fail_count;  ///< call name -> how many more calls fail
  std::string error_text = "simulated SDK error";
  std::string last_error = "no error";
  std::vector<Call> calls;
};

/// The one fake device (the SDK keeps global state too).
Device& device();
/// A fresh device: connected, powered, no calls recorded.
void reset();
/// Names of the recorded calls, in order.
std::vector<std::string> call_names();
/// The last recorded call called `name` (nullptr if none).
const Call* last_call(const std::string& name);

}  // namespace fake_dhd
