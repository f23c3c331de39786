// Contact demo: the distal fragment of
// the femur model in the bundled urdf/robossis.urdf, carried by the moving ring, approaches the proximal fragment along a scripted
// path (axial push with a lateral drift and a small tilt). Every step prints the pairs in contact, the
// penetration depth [mm], the normal and the penalty force of eq. 6-7 [N]; the last line is a summary.
#include <cmath>
#include <cstdio>

#include "robossis/robossis.hpp"
#include "robossis/scene/load_robossis_scene.hpp"

int main() {
  using robossis::Vector3d;
  // The bundled URDF's robot and femur ($ROBOSSIS_DATA_DIR overrides).
  const robossis::Scene scene = robossis::load_robossis_scene();
  const robossis::RobossisModel& robot = scene.robot;
  const robossis::BoneModel& bones = scene.bones;
  const robossis::PenaltyParameters params;  // k = 1000 N/m, c = 10 N*s/m (paper)
  robossis::BoneContactData data(bones);

  const robossis::Pose home = robot.home();
  const int steps = 40;
  const double duration = 2.0, dt = duration / steps;  // [s]
  int contact_steps = 0;
  double max_depth = 0, peak_force = 0, first_contact = -1;
  robossis::Pose previous = home;
  std::printf("%4s %6s  %-36s %9s  %-26s %s\n", "step", "t[s]", "pair in contact", "depth[mm]", "normal",
              "force on distal [N]");
  for (int k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;  // path parameter 0..1
    robossis::Pose X = home;
    X.position += Vector3d(0.003 * s, -0.001 * s, -0.009 * s);  // 9 mm down: 5 mm gap, then 4 mm in
    X.rotation = Eigen::AngleAxisd(0.05 * s, Vector3d::UnitX()).toRotationMatrix();  // up to 2.9 deg
    robossis::Twist V;  // finite-difference twist of the ring
    if (k > 0) {
      V.linear = (X.position - previous.position) / dt;
      V.angular = robossis::so3_log(Eigen::Matrix3d(X.rotation * previous.rotation.transpose())) / dt;
    }
    previous = X;
    if (robossis::compute_bone_contact(bones, params, X, V, data) != robossis::BoneContactStatus::kOk) {
      std::fprintf(stderr, "contact computation failed at step %d\n", k);
      return 1;
    }
    const Vector3d& f = data.wrench_F.force;
    bool printed = false;
    for (const auto& pair : data.pairs) {
      if (!pair.contact.colliding) continue;
      char label[64];
      std::snprintf(label, sizeof label, "proximal box %d / distal box %d", pair.proximal, pair.distal);
      const Vector3d& n = pair.contact.normal;
      std::printf("%4d %6.3f  %-36s %9.3f  (%+.3f, %+.3f, %+.3f)  (%+.3f, %+.3f, %+.3f)\n", k, k * dt, label,
                  1e3 * pair.contact.depth, n.x(), n.y(), n.z(), f.x(), f.y(), f.z());
      printed = true;
    }
    if (!printed) std::printf("%4d %6.3f  %-36s %9s\n", k, k * dt, "-", "-");
    if (data.contact_count > 0) {
      ++contact_steps;
      if (first_contact < 0) first_contact = k * dt;
    }
    max_depth = std::max(max_depth, data.max_depth);
    peak_force = std::max(peak_force, f.norm());
  }
  std::printf("summary: %d steps, contact in %d, first contact at t = %.3f s, max depth %.3f mm, peak force %.3f N\n",
              steps + 1, contact_steps, first_contact, 1e3 * max_depth, peak_force);
  return contact_steps > 0 ? 0 : 1;
}
