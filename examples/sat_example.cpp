// Smallest use of the contact solver: two boxes, their SAT contact and the penalty force of eq. 6.
#include <cstdio>

#include "robossis/robossis.hpp"

int main() {
  const robossis::Obb proximal{{0, 0, 0}, Eigen::Matrix3d::Identity(), {0.014, 0.014, 0.100}};
  const robossis::Obb distal{{0.004, 0, 0.198}, Eigen::Matrix3d::Identity(), {0.014, 0.014, 0.100}};
  const robossis::Contact c = robossis::sat_contact(proximal, distal);  // normal: proximal -> distal
  const Eigen::Vector3d force_on_distal = 1000.0 * c.depth * c.normal;  // k d n, k = 1000 N/m
  std::printf("colliding %d, depth %.1f mm, normal (%g, %g, %g), force %.1f N\n", c.colliding, 1e3 * c.depth,
              c.normal.x(), c.normal.y(), c.normal.z(), force_on_distal.norm());
  return c.colliding ? 0 : 1;
}
