/// Scene: the default scene is the documented robot holding the default femur, and validation names the
/// field that is wrong.
#include <string>

#include <gtest/gtest.h>

#include "robossis/scene/scene.hpp"

namespace {

using namespace robossis;

/// The message of the InvalidArgument that `scene.validate()` throws ("" when it does not throw).
std::string validation_error(const Scene& scene) {
  try {
    scene.validate();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, DefaultSceneIsTheDocumentedRobotHoldingTheDefaultFemur) {
  const Scene s = default_scene();
  EXPECT_NO_THROW(s.validate());
  const RobossisModel robot = make_robossis_model<double>();
  EXPECT_EQ(s.robot.name, robot.name);
  EXPECT_EQ(s.robot.home_position, robot.home_position);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(s.robot.legs[i].base_anchor, robot.legs[i].base_anchor);
  const BoneModel femur = BoneModel::default_femur();
  ASSERT_EQ(s.bones.proximal_F.size(), femur.proximal_F.size());
  ASSERT_EQ(s.bones.distal_M.size(), femur.distal_M.size());
  EXPECT_EQ(s.bones.distal_M[1].center, femur.distal_M[1].center);
  EXPECT_EQ(default_scene(LegAxisLayout::kTangent).robot.name, "robossis_tangent_axes");
  EXPECT_EQ(make_default_scene<float>().bones.pair_count(), 4u);
}

TEST(Scene, ValidationNamesTheRobotField) {
  Scene s = default_scene();
  s.robot.characteristic_length = 0.0;
  const std::string e = validation_error(s);
  EXPECT_EQ(e.rfind("robot: ", 0), 0u) << e;
  EXPECT_NE(e.find("characteristic_length"), std::string::npos) << e;
}

TEST(Scene, ValidationNamesTheBoneField) {
  Scene empty = default_scene();
  empty.bones.distal_M.clear();
  const std::string e = validation_error(empty);
  EXPECT_NE(e.find("bones.distal_M has 0 boxes"), std::string::npos) << e;

  Scene flat = default_scene();
  flat.bones.proximal_F[1].half_extents.y() = 0.0;
  const std::string f = validation_error(flat);
  EXPECT_NE(f.find("bones.proximal_F[1].half_extents"), std::string::npos) << f;

  Scene skew = default_scene();
  skew.bones.distal_M[0].rotation(0, 1) = 0.5;
  const std::string g = validation_error(skew);
  EXPECT_NE(g.find("bones.distal_M[0].rotation"), std::string::npos) << g;
}

}  // namespace
