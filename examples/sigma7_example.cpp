// A simulated sigma.7: load the bundled URDF, move the handle on a circle in the device frame, and print
// what the SDK would report (joint angles consistent with the pose) plus the motor torques for a force.
#include <cmath>
#include <cstdio>

#include "robossis/sigma7/load_sigma7.hpp"
#include "robossis/sigma7.hpp"

constexpr double kPi = 3.14159265358979323846;

int main() {
  const robossis::Sigma7Model model = robossis::load_sigma7();  // urdf/sigma7.urdf
  const robossis::Vector3d force(0.0, 0.0, -5.0);               // 5 N pushing down on the handle
  std::printf("   t     x [mm]   y [mm]   z [mm] | q0..q2 [deg]            | tau0..tau2 [N m]\n");
  for (int k = 0; k <= 8; ++k) {
    const double t = k / 8.0;
    robossis::Pose X_DH;
    X_DH.position = robossis::Vector3d(0.0, 0.04 * std::cos(2 * kPi * t), 0.04 * std::sin(2 * kPi * t));
    X_DH.rotation = model.wrist_fk(robossis::Vector3d(0.3 * std::sin(2 * kPi * t), 0.2, 0.0));
    const auto joints = robossis::joints_from_state(model, X_DH, model.grasp_angle(0.01));
    if (!joints.ok()) {
      std::printf("unreachable: delta %s (arm %d), wrist %s\n", to_string(joints.delta_status), joints.arm,
                  to_string(joints.wrist_status));
      return 1;
    }
    const auto state = robossis::state_from_joints(model, joints.joints);  // what the device reports back
    const auto tau = model.delta_joint_torques(joints.joints.head<3>(), force);
    const robossis::Vector3d p = state.state.pose.position * 1e3;
    const robossis::Vector3d q = joints.joints.head<3>() * 180.0 / kPi;
    std::printf("%5.3f %8.2f %8.2f %8.2f | %6.2f %6.2f %6.2f | %7.4f %7.4f %7.4f\n", t, p.x(), p.y(), p.z(), q[0], q[1],
                q[2], tau.torques[0], tau.torques[1], tau.torques[2]);
    if ((state.state.pose.position - X_DH.position).norm() > 1e-12) return 2;
  }
  const auto radius = robossis::reachable_workspace_radius(model, 4.0, 500);
  std::printf("reachable workspace radius (cond(J) <= 4): %.1f mm\n", radius.radius * 1e3);
  return 0;
}
