/// load_robossis_scene: the bundled URDF gives the robot load_robossis gives and the default femur; the
/// robot loader does not need the bone links, the scene loader names them when they are missing.
#include <string>

#include <gtest/gtest.h>

#include "robossis/robot/load_robossis.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "robossis/scene/scene.hpp"
#include "support/robossis_test_util.hpp"

namespace {

using namespace robossis;
using robossis::test::removed;

std::string bundled() { return robossis::test::read_text(robossis::test::bundled_urdf_path()); }

TEST(LoadRobossisScene, BundledSceneIsTheRobotAndTheDefaultFemur) {
  const Scene scene = load_robossis_scene(robossis::test::bundled_urdf_path());
  EXPECT_NO_THROW(scene.validate());
  const RobossisModel robot = load_robossis(robossis::test::bundled_urdf_path());
  EXPECT_EQ(scene.robot.name, robot.name);
  EXPECT_EQ(scene.robot.home_position, robot.home_position);
  EXPECT_EQ(scene.robot.home_rotation, robot.home_rotation);
  EXPECT_EQ(scene.robot.characteristic_length, robot.characteristic_length);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(scene.robot.legs[i].base_anchor, robot.legs[i].base_anchor);
    EXPECT_EQ(scene.robot.legs[i].platform_anchor, robot.legs[i].platform_anchor);
    EXPECT_EQ(scene.robot.legs[i].frame, robot.legs[i].frame);
  }
  const BoneModel femur = BoneModel::default_femur();
  ASSERT_EQ(scene.bones.pair_count(), femur.pair_count());
  for (std::size_t k = 0; k < femur.distal_M.size(); ++k)
    EXPECT_LT((scene.bones.distal_M[k].center - femur.distal_M[k].center).norm(), 1e-15);
  EXPECT_EQ(load_robossis_scene().bones.pair_count(), femur.pair_count());
}

TEST(LoadRobossisScene, RobotLoaderNeedsNoBonesTheSceneLoaderNamesThem) {
  std::string t = removed(bundled(), "<link name=\"distal_bone\">", "</link>");
  t = removed(t, "<joint name=\"distal_bone_mount\"", "</joint>");
  const RobossisModel robot = load_robossis_from_string(t, "no_bones.urdf");
  EXPECT_EQ(robot.home_position, load_robossis().home_position);
  try {
    (void)load_robossis_scene_from_string(t, "no_bones.urdf");
    ADD_FAILURE() << "a scene without the distal bone was accepted";
  } catch (const InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no_bones.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("distal_bone"), std::string::npos) << msg;
  }
}

}  // namespace
