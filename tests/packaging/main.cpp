// Downstream program used by both packaging checks (installed find_package tree and add_subdirectory):
// loads the bundled URDFs from wherever the library finds them by default, runs IK then FK at a pose off
// home and one SAT contact, and checks the results against independent values. Exit code 0 = pass.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "robossis/robossis.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot.hpp"
#include "robossis/sigma7/load_sigma7.hpp"
#include "robossis/version.hpp"

namespace {
int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}
}  // namespace

int main() {
  std::printf("robossis %s\n", ROBOSSIS_VERSION);
  // The default lookup must find the expected data directory by itself.
  const std::filesystem::path expected = std::filesystem::weakly_canonical(ROBOSSIS_EXPECTED_DATA_DIR);
  const std::filesystem::path found =
      std::filesystem::weakly_canonical(std::filesystem::path(robossis::default_robossis_urdf_path()).parent_path());
  std::printf("data dir: %s (expected %s)\n", found.c_str(), expected.c_str());
  check(found == expected, "default URDF directory is the expected one");

  const robossis::RobossisModel robot = robossis::load_robossis();
  const robossis::Sigma7Model sigma7 = robossis::load_sigma7();
  (void)sigma7;

  // IK at a pose 1 cm and 3 degrees off home, then FK from the joints: the pose must come back.
  const Eigen::Vector3d P = robot.home_position + Eigen::Vector3d(0.01, -0.005, 0.008);
  const Eigen::Matrix3d R = robot.home_rotation * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const robossis::IkResult ik = robossis::ik(robot, P, R);
  check(ik.ok(), "IK within limits");
  const robossis::FkResult fk = robossis::fk(robot, ik.lengths, ik.angles, ik.passive_angles);
  check(fk.ok(), "FK converged");
  check((fk.position - P).norm() < 1e-9 && (fk.rotation - R).norm() < 1e-9, "FK(IK(X)) == X within 1e-9");

  // Two axis-aligned boxes overlapping by 2 mm along x: depth 2 mm, normal +x.
  const robossis::Obb a{{0, 0, 0}, Eigen::Matrix3d::Identity(), {0.01, 0.01, 0.05}};
  const robossis::Obb b{{0.018, 0.001, 0.0}, Eigen::Matrix3d::Identity(), {0.01, 0.01, 0.05}};
  const robossis::Contact c = robossis::sat_contact(a, b);
  check(c.colliding && std::abs(c.depth - 0.002) < 1e-12 && (c.normal - Eigen::Vector3d::UnitX()).norm() < 1e-12,
        "SAT depth 2 mm along +x");

  std::printf("%s\n", failures == 0 ? "consumer: all checks passed" : "consumer: FAILED");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
