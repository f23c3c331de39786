/// Robossis workspace report: per-axis reachable range from home (joint limits only) and the reachable
/// fraction of the box they span, the table of docs/robossis_kinematics.md §8. Usage: robossis_workspace [file.urdf]
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot.hpp"

int main(int argc, char** argv) {
  try {
    const std::string path = argc > 1 ? argv[1] : robossis::default_robossis_urdf_path();
    const robossis::RobossisModel model = robossis::load_robossis(path);
    robossis::WorkspaceOptions opt;
    opt.samples = 50000;
    const robossis::WorkspaceReport w = robossis::workspace_report(model, opt);
    if (!w.home_reachable) {
      std::fprintf(stderr, "home pose is outside the joint limits\n");
      return 1;
    }
    const robossis::Conditioning c = robossis::conditioning(model, model.home_position, model.home_rotation);
    std::printf("Robossis joint-limit workspace around home (%s)\n", path.c_str());
    std::printf("home P0 = (%.3f, %.3f, %.3f) m, cond(J_h) at home = %.3f (sigma_min %.3f)\n\n",
                model.home_position.x(), model.home_position.y(), model.home_position.z(), c.condition, c.sigma_min);
    std::printf("| axis | lower      | upper      |\n|------|------------|------------|\n");
    const double rad2deg = 180.0 / 3.14159265358979323846;
    for (int k = 0; k < 6; ++k) {
      const bool rot = k >= 3;
      const double f = rot ? rad2deg : 1000.0;
      std::printf("| %-4s | %+7.1f %-3s| %+7.1f %-3s|\n", robossis::to_string(static_cast<robossis::WorkspaceAxis>(k)),
                  w.lower[static_cast<std::size_t>(k)] * f, rot ? "deg" : "mm",
                  w.upper[static_cast<std::size_t>(k)] * f, rot ? "deg" : "mm");
    }
    std::printf("\nreachable fraction of that 6-D box: %.4f (%zu of %zu seeded samples)\n", w.reachable_fraction,
                w.reachable, w.samples);
    std::printf("Joint limits only (theta, psi, stroke, spherical cone); link and bone collisions not included.\n");
    // Sanity for CI: the ranges must be non-trivial.
    for (int k = 0; k < 6; ++k)
      if (!(w.upper[static_cast<std::size_t>(k)] > 0.0 && w.lower[static_cast<std::size_t>(k)] < 0.0)) return 1;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robossis_workspace: %s\n", e.what());
    return 2;
  }
}
