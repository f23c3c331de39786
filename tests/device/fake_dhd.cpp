#include "fake_dhd.hpp"

#include <dhdc.h>

namespace fake_dhd {

Device& device() {
  static Device d;
  return d;
}

void reset() {
  device() = Device{};
  device().status[DHD_STATUS_POWER] = 1;
  device().status[DHD_STATUS_CONNECTED] = 1;
}

std::vector<std::string> call_names() {
  std::vector<std::string> names;
  for (const Call& c : device().calls) names.push_back(c.name);
  return names;
}

const Call* last_call(const std::string& name) {
  const auto& calls = device().calls;
  for (auto it = calls.rbegin(); it != calls.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

}  // namespace fake_dhd

namespace {

using fake_dhd::device;

/// Record the call; true if it must fail (and set the SDK's last error).
bool record(const char* name, std::vector<double> args) {
  auto& d = device();
  d.calls.push_back({name, std::move(args)});
  auto it = d.fail_count.find(name);
  if (it != d.fail_count.end() && it->second > 0) {
    --it->second;
    d.last_error = d.error_text;
    return true;
  }
  return false;
}

int get3(const char* name, const double (&v)[3], double* a, double* b, double* c, char id) {
  if (record(name, {static_cast<double>(id)})) return -1;
  *a = v[0];
  *b = v[1];
  *c = v[2];
  return 0;
}

}  // namespace

int dhdOpen() { return record("dhdOpen", {}) ? -1 : device().id; }
int dhdOpenID(char ID) { return record("dhdOpenID", {static_cast<double>(ID)}) ? -1 : device().id; }
int dhdOpenSerial(int serial) { return record("dhdOpenSerial", {static_cast<double>(serial)}) ? -1 : device().id; }
int dhdClose(char ID) { return record("dhdClose", {static_cast<double>(ID)}) ? -1 : 0; }
const char* dhdGetSystemName(char ID) {
  record("dhdGetSystemName", {static_cast<double>(ID)});
  return device().name.c_str();
}
bool dhdIsLeftHanded(char ID) {
  record("dhdIsLeftHanded", {static_cast<double>(ID)});
  return device().left_handed;
}
bool dhdHasWrist(char ID) {
  record("dhdHasWrist", {static_cast<double>(ID)});
  return device().wrist;
}
bool dhdHasActiveWrist(char ID) {
  record("dhdHasActiveWrist", {static_cast<double>(ID)});
  return device().active_wrist;
}
bool dhdHasGripper(char ID) {
  record("dhdHasGripper", {static_cast<double>(ID)});
  return device().gripper;
}
bool dhdHasActiveGripper(char ID) {
  record("dhdHasActiveGripper", {static_cast<double>(ID)});
  return device().active_gripper;
}
int dhdEnableForce(unsigned char val, char ID) {
  if (record("dhdEnableForce", {static_cast<double>(val), static_cast<double>(ID)})) return -1;
  device().forces_on = val == DHD_ON;
  device().status[DHD_STATUS_FORCE] = device().forces_on ? 1 : 0;
  return 0;
}
int dhdSetMaxForce(double f, char ID) { return record("dhdSetMaxForce", {f, static_cast<double>(ID)}) ? -1 : 0; }
int dhdSetMaxTorque(double t, char ID) { return record("dhdSetMaxTorque", {t, static_cast<double>(ID)}) ? -1 : 0; }
int dhdSetMaxGripperForce(double f, char ID) {
  return record("dhdSetMaxGripperForce", {f, static_cast<double>(ID)}) ? -1 : 0;
}
int dhdSetWatchdog(unsigned char val, char ID) {
  return record("dhdSetWatchdog", {static_cast<double>(val), static_cast<double>(ID)}) ? -1 : 0;
}
int dhdGetPositionAndOrientationFrame(double* px, double* py, double* pz, double matrix[3][3], char ID) {
  if (record("dhdGetPositionAndOrientationFrame", {static_cast<double>(ID)})) return -1;
  const auto& d = device();
  *px = d.position[0];
  *py = d.position[1];
  *pz = d.position[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) matrix[i][j] = d.rotation[i][j];
  return d.position_return;
}
int dhdGetLinearVelocity(double* vx, double* vy, double* vz, char ID) {
  return get3("dhdGetLinearVelocity", device().linear_velocity, vx, vy, vz, ID);
}
int dhdGetAngularVelocityRad(double* wx, double* wy, double* wz, char ID) {
  return get3("dhdGetAngularVelocityRad", device().angular_velocity, wx, wy, wz, ID);
}
int dhdGetDeltaJointAngles(double* j0, double* j1, double* j2, char ID) {
  return get3("dhdGetDeltaJointAngles", device().delta_joints, j0, j1, j2, ID);
}
int dhdGetWristJointAngles(double* j0, double* j1, double* j2, char ID) {
  return get3("dhdGetWristJointAngles", device().wrist_joints, j0, j1, j2, ID);
}
int dhdGetGripperAngleRad(double* a, char ID) {
  if (record("dhdGetGripperAngleRad", {static_cast<double>(ID)})) return -1;
  *a = device().gripper_angle;
  return 0;
}
unsigned int dhdGetButtonMask(char ID) {
  record("dhdGetButtonMask", {static_cast<double>(ID)});
  return device().buttons;
}
double dhdGetTime() {
  record("dhdGetTime", {});
  return device().time;
}
int dhdGetStatus(int status[DHD_MAX_STATUS], char ID) {
  if (record("dhdGetStatus", {static_cast<double>(ID)})) return -1;
  for (int i = 0; i < DHD_MAX_STATUS; ++i) status[i] = device().status[static_cast<std::size_t>(i)];
  return 0;
}
int dhdSetForceAndTorqueAndGripperForce(double fx, double fy, double fz, double tx, double ty, double tz, double fg,
                                        char ID) {
  if (record("dhdSetForceAndTorqueAndGripperForce", {fx, fy, fz, tx, ty, tz, fg, static_cast<double>(ID)})) return -1;
  return device().force_return;
}
int dhdErrorGetLast() { return device().last_error == "no error" ? 0 : 1; }
const char* dhdErrorGetLastStr() { return device().last_error.c_str(); }
