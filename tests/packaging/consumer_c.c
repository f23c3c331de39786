/* Downstream C99 program against the installed robossis::c: finds the installed data directory by itself,
 * loads the bundled URDF, runs IK at home and one contact. Exit code 0 = pass. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "robossis/c_api.h"

int main(void) {
  char dir[4096];
  size_t len = 0;
  double P[3], R[9];
  robossis_robot* robot = NULL;
  robossis_ik_result ik;
  robossis_obb a = {{0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0.01, 0.01, 0.01}};
  robossis_obb b = {{0, 0, 0.019}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0.01, 0.01, 0.01}};
  robossis_contact c;
  int failures = 0;
  if (robossis_data_dir(dir, sizeof dir, &len) != ROBOSSIS_OK) return 1;
  printf("robossis_c %s, data dir %s (expected %s)\n", robossis_version(), dir, ROBOSSIS_EXPECTED_DATA_DIR);
  failures += strcmp(dir, ROBOSSIS_EXPECTED_DATA_DIR) != 0;
  if (robossis_robot_load(NULL, &robot) != ROBOSSIS_OK) {
    printf("load failed: %s\n", robossis_last_error_message());
    return 1;
  }
  failures += robossis_robot_home(robot, P, R) != ROBOSSIS_OK;
  failures += robossis_robot_ik(robot, P, R, &ik) != ROBOSSIS_OK;
  failures += robossis_obb_contact(&a, &b, &c) != ROBOSSIS_OK || !c.colliding || fabs(c.depth - 0.001) > 1e-12;
  robossis_robot_free(robot);
  printf("%s\n", failures == 0 ? "consumer_c: all checks passed" : "consumer_c: FAILED");
  return failures == 0 ? 0 : 1;
}
