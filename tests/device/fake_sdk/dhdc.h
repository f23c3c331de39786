// Stand-in for the Force Dimension SDK's dhdc.h (v3.x), written for the tests: the same names, constants
// and signatures as the real calls ForceDimensionDevice uses, implemented by fake_dhd.cpp, which records
// every call and plays back a scripted device (tests/device/fake_dhd.hpp). Not the SDK.
#pragma once

#define DHD_ON 1
#define DHD_OFF 0
#define DHD_TIMEGUARD 1
#define DHD_MOTOR_SATURATED 2

#define DHD_STATUS_POWER 0
#define DHD_STATUS_CONNECTED 1
#define DHD_STATUS_STARTED 2
#define DHD_STATUS_RESET 3
#define DHD_STATUS_IDLE 4
#define DHD_STATUS_FORCE 5
#define DHD_STATUS_BRAKE 6
#define DHD_STATUS_TORQUE 7
#define DHD_STATUS_WRIST_DETECTED 8
#define DHD_STATUS_ERROR 9
#define DHD_STATUS_GRAVITY 10
#define DHD_STATUS_TIMEGUARD 11
#define DHD_STATUS_WRIST_INIT 12
#define DHD_STATUS_REDUNDANCY 13
#define DHD_STATUS_FORCEOFFCAUSE 14
#define DHD_STATUS_LOCKS 15
#define DHD_STATUS_AXISCHECKED 16
#define DHD_MAX_STATUS 17

#define DHD_FORCEOFF_NONE 0
#define DHD_FORCEOFF_BUTTON 1
#define DHD_FORCEOFF_VELOCITY 2
#define DHD_FORCEOFF_WATCHDOG 3
#define DHD_FORCEOFF_SOFTWARE 4
#define DHD_FORCEOFF_USBDISCN 5
#define DHD_FORCEOFF_DEADMAN 6

int dhdOpen();
int dhdOpenID(char ID);
int dhdOpenSerial(int serial);
int dhdClose(char ID = -1);
const char* dhdGetSystemName(char ID = -1);
bool dhdIsLeftHanded(char ID = -1);
bool dhdHasWrist(char ID = -1);
bool dhdHasActiveWrist(char ID = -1);
bool dhdHasGripper(char ID = -1);
bool dhdHasActiveGripper(char ID = -1);
int dhdEnableForce(unsigned char val, char ID = -1);
int dhdSetMaxForce(double f, char ID = -1);
int dhdSetMaxTorque(double t, char ID = -1);
int dhdSetMaxGripperForce(double f, char ID = -1);
int dhdSetWatchdog(unsigned char val, char ID = -1);
int dhdGetPositionAndOrientationFrame(double* px, double* py, double* pz, double matrix[3][3], char ID = -1);
int dhdGetLinearVelocity(double* vx, double* vy, double* vz, char ID = -1);
int dhdGetAngularVelocityRad(double* wx, double* wy, double* wz, char ID = -1);
int dhdGetDeltaJointAngles(double* j0, double* j1, double* j2, char ID = -1);
int dhdGetWristJointAngles(double* j0, double* j1, double* j2, char ID = -1);
int dhdGetGripperAngleRad(double* a, char ID = -1);
unsigned int dhdGetButtonMask(char ID = -1);
double dhdGetTime();
int dhdGetStatus(int status[DHD_MAX_STATUS], char ID = -1);
int dhdSetForceAndTorqueAndGripperForce(double fx, double fy, double fz, double tx, double ty, double tz, double fg,
                                        char ID = -1);
int dhdErrorGetLast();
const char* dhdErrorGetLastStr();
