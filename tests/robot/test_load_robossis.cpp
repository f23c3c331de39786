/// load_robossis and load_robossis_scene: the bundled URDF equals the documented defaults (docs/robossis_kinematics.md),
/// edits propagate, and malformed files are rejected with the right exception naming the element.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "robossis/robot/ik.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "support/robossis_test_util.hpp"
#include "support/eigen_matchers.hpp"

namespace {

using namespace robossis;
using robossis::test::removed;
using robossis::test::replaced;

std::string bundled() { return robossis::test::read_text(robossis::test::bundled_urdf_path()); }

/// A fresh temp directory for this test.
std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("robossis_test_" + name + "_" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& dir, const std::string& file, const std::string& text) {
  const auto p = dir / file;
  std::ofstream(p) << text;
  return p.string();
}

TEST(LoadRobossis, BundledUrdfHoldsTheDocumentedDefaults) {
  const Scene scene = load_robossis_scene();
  const RobossisModel& u = scene.robot;
  const RobossisModel c = make_robossis_model<double>();
  EXPECT_EQ(u.name, "robossis");
  EXPECT_EIGEN_NEAR(u.home_position, Eigen::Vector3d(0, 0, 0.25), 1e-15);
  EXPECT_EIGEN_NEAR(u.home_rotation, Eigen::Matrix3d::Identity(), 1e-15);
  EXPECT_NEAR(u.characteristic_length, 0.15, 1e-15);
  for (std::size_t i = 0; i < 3; ++i) {
    const Leg &a = u.legs[i], &b = c.legs[i];
    EXPECT_EIGEN_NEAR(a.base_anchor, b.base_anchor, 1e-15) << "leg " << i + 1;
    EXPECT_EIGEN_NEAR(a.platform_anchor, b.platform_anchor, 1e-15) << "leg " << i + 1;
    EXPECT_EIGEN_NEAR(a.frame, b.frame, 1e-14) << "leg " << i + 1;
    EXPECT_EIGEN_NEAR(a.socket_rotation, b.socket_rotation, 1e-14) << "leg " << i + 1;
    EXPECT_DOUBLE_EQ(a.length.lower, 0.18);
    EXPECT_DOUBLE_EQ(a.length.upper, 0.33);
    EXPECT_NEAR(a.active.upper, 35.0 * M_PI / 180, 1e-15);
    EXPECT_NEAR(a.active.lower, -35.0 * M_PI / 180, 1e-15);
    EXPECT_NEAR(a.passive.upper, 35.0 * M_PI / 180, 1e-15);
    EXPECT_NEAR(a.cone_limit, 40.0 * M_PI / 180, 1e-15);
    EXPECT_DOUBLE_EQ(a.max_force, 500.0);
    EXPECT_DOUBLE_EQ(a.max_torque, 50.0);
  }
  // base_anchors / platform_anchors: row i = A_i / b_i.
  Eigen::Matrix3d A;
  A << 0.15, 0, 0, 0, 0.15, 0, -0.15, 0, 0;
  EXPECT_EIGEN_NEAR(u.base_anchors(), A, 1e-15);
  EXPECT_EIGEN_NEAR(u.platform_anchors(), A, 1e-15);
  // Bone boxes = BoneModel::default_femur(), read from <collision><box>.
  const BoneModel ref = BoneModel::default_femur();
  ASSERT_EQ(scene.bones.proximal_F.size(), ref.proximal_F.size());
  ASSERT_EQ(scene.bones.distal_M.size(), ref.distal_M.size());
  for (std::size_t k = 0; k < ref.proximal_F.size(); ++k) {
    EXPECT_EIGEN_NEAR(scene.bones.proximal_F[k].center, ref.proximal_F[k].center, 1e-15);
    EXPECT_EIGEN_NEAR(scene.bones.proximal_F[k].half_extents, ref.proximal_F[k].half_extents, 1e-15);
    EXPECT_EIGEN_NEAR(scene.bones.proximal_F[k].rotation, ref.proximal_F[k].rotation, 1e-15);
  }
  for (std::size_t k = 0; k < ref.distal_M.size(); ++k) {
    EXPECT_EIGEN_NEAR(scene.bones.distal_M[k].center, ref.distal_M[k].center, 1e-15);
    EXPECT_EIGEN_NEAR(scene.bones.distal_M[k].half_extents, ref.distal_M[k].half_extents, 1e-15);
  }
  EXPECT_EQ(load_robossis(robossis::test::bundled_urdf_path()).legs[1].base_anchor, u.legs[1].base_anchor);
}

TEST(LoadRobossis, EditedCopyChangesTheKinematics) {
  const auto dir = temp_dir("edit");
  // Leg 2's base anchor moved out to R_b = 0.17 m, leg 3's stroke cut to 0.30 m, home raised by 1 cm,
  // leg 1's socket moved, a third proximal box added.
  std::string text = bundled();
  text = replaced(text, "<origin xyz=\"0 0.15 0\" rpy=\"0 0 1.570796326794897\"/>",
                  "<origin xyz=\"0 0.17 0\" rpy=\"0 0 1.570796326794897\"/>");
  const std::string leg3_d = text.substr(text.find("<joint name=\"leg3_d\""));
  text = replaced(text, leg3_d, replaced(leg3_d, "upper=\"0.33\"", "upper=\"0.30\""));
  text = replaced(text, "<origin xyz=\"0 0 0.25\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 0 0.26\" rpy=\"0 0 0\"/>");
  text = replaced(text, "<child link=\"ring_anchor1\"/>\n    <origin xyz=\"0.15 0 0\"",
                  "<child link=\"ring_anchor1\"/>\n    <origin xyz=\"0.16 0 0.01\"");
  text = replaced(
      text, "</link>\n  <joint name=\"proximal_bone_mount\"",
      "  <collision><origin xyz=\"0 0 -0.2\"/><geometry><box size=\"0.01 0.02 0.03\"/></geometry></collision>\n"
      "  </link>\n  <joint name=\"proximal_bone_mount\"");
  const Scene edited = load_robossis_scene(write(dir, "robossis.urdf", text));
  const RobossisModel& m = edited.robot;
  const RobossisModel ref = load_robossis();
  EXPECT_EIGEN_NEAR(m.legs[1].base_anchor, Eigen::Vector3d(0, 0.17, 0), 1e-15);
  EXPECT_DOUBLE_EQ(m.legs[2].length.upper, 0.30);
  EXPECT_DOUBLE_EQ(m.legs[0].length.upper, 0.33);
  EXPECT_NEAR(m.home_position.z(), 0.26, 1e-15);
  EXPECT_EIGEN_NEAR(m.legs[0].platform_anchor, Eigen::Vector3d(0.16, 0, 0.01), 1e-15);
  ASSERT_EQ(edited.bones.proximal_F.size(), 3u);
  EXPECT_EIGEN_NEAR(edited.bones.proximal_F[2].half_extents, Eigen::Vector3d(0.005, 0.01, 0.015), 1e-15);
  // The kinematics follow: leg 2's length at the reference home is now |(0, 0.15, 0.25) - (0, 0.17, 0)|.
  const IkResult r = ik(m, ref.home_position, ref.home_rotation);
  EXPECT_NEAR(r.lengths[1], std::hypot(0.02, 0.25), 1e-15);
  EXPECT_NEAR(r.lengths[0], std::sqrt(0.01 * 0.01 + 0.26 * 0.26), 1e-15);
  // Leg 2 now leans inward, about its tangent (passive) axis: psi_2 = asin(-0.02 / d_2).
  EXPECT_NEAR(r.passive_angles[1], std::asin(-0.02 / std::hypot(0.02, 0.25)), 1e-14);
  // Leg 3's shorter stroke now rejects a pose the default model accepts.
  const Eigen::Vector3d high(0, 0, 0.31);
  EXPECT_TRUE(ik(ref, high, Eigen::Matrix3d::Identity()).ok());
  const IkResult rh = ik(m, high, Eigen::Matrix3d::Identity());
  EXPECT_EQ(rh.legs[2].joint, LegJoint::kLength);
  // The environment variable points the no-argument overload at the edited copy.
  ASSERT_EQ(::setenv("ROBOSSIS_DATA_DIR", dir.string().c_str(), 1), 0);
  EXPECT_EQ(default_robossis_urdf_path(), (dir / "robossis.urdf").string());
  EXPECT_NEAR(load_robossis().home_position.z(), 0.26, 1e-15);
  ::unsetenv("ROBOSSIS_DATA_DIR");
  EXPECT_NEAR(load_robossis().home_position.z(), 0.25, 1e-15);
  std::filesystem::remove_all(dir);
}

/// Expect `fn` to throw E with every fragment in its message.
template <class E, class Fn>
void expect_error(Fn fn, std::initializer_list<const char*> fragments) {
  try {
    fn();
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const char* f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

template <class E>
void expect_rejected(const std::string& xml, std::initializer_list<const char*> fragments) {
  // The scene loader: it reads the robot as load_robossis does, then the bones.
  expect_error<E>([&] { (void)load_robossis_scene_from_string(xml, "edited.urdf"); }, fragments);
}

TEST(LoadRobossisRejects, MissingLink) {
  std::string t = removed(bundled(), "<link name=\"proximal_bone\">", "</link>");
  t = removed(t, "<joint name=\"proximal_bone_mount\"", "</joint>");
  expect_rejected<InvalidArgument>(t, {"missing link 'proximal_bone'"});
}

TEST(LoadRobossisRejects, LinkReferencedByAJointButNotDefined) {
  expect_rejected<InvalidArgument>(removed(bundled(), "<link name=\"leg2_lower\">", "</link>"),
                                   {"joint 'leg2_psi'", "leg2_lower", "no such link"});
}

TEST(LoadRobossisRejects, MissingJoint) {
  // Renamed: the tree stays valid, the convention is broken.
  expect_rejected<InvalidArgument>(replaced(bundled(), "name=\"leg2_psi\"", "name=\"leg2_passive\""),
                                   {"missing joint 'leg2_psi'", "leg 2"});
  // Removed: leg2_lower loses its parent.
  expect_rejected<InvalidArgument>(removed(bundled(), "<joint name=\"moving_ring_float\"", "</joint>"), {"root"});
}

TEST(LoadRobossisRejects, WrongJointType) {
  expect_rejected<InvalidArgument>(replaced(bundled(), "name=\"leg1_d\" type=\"prismatic\"",
                                            "name=\"leg1_d\" type=\"revolute\""),
                                   {"joint 'leg1_d' has type revolute", "expected prismatic"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "type=\"floating\"", "type=\"fixed\""),
                                   {"moving_ring_float", "expected floating"});
}

TEST(LoadRobossisRejects, MissingLimit) {
  const std::string t = bundled();
  const auto j = t.find("<joint name=\"leg3_theta\"");
  const auto a = t.find("<limit", j);
  const auto b = t.find("/>", a);
  std::string u = t;
  u.erase(a, b + 2 - a);
  expect_rejected<InvalidArgument>(u, {"joint 'leg3_theta'", "no <limit>"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "effort=\"500\" velocity=\"0.05\"", "velocity=\"0.05\""),
                                   {"joint 'leg1_d'", "missing attribute effort"});
}

TEST(LoadRobossisRejects, NanAttribute) {
  expect_rejected<InvalidArgument>(replaced(bundled(), "<origin xyz=\"0 0.15 0\"", "<origin xyz=\"nan 0.15 0\""),
                                   {"joint 'leg2_theta'", "<origin>", "xyz", "'nan' is not a finite number"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "upper=\"0.33\"", "upper=\"inf\""),
                                   {"joint 'leg1_d'", "<limit>", "upper"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<box size=\"0.028 0.028 0.2\"/></geometry></collision>",
                                            "<box size=\"0.028 abc 0.2\"/></geometry></collision>"),
                                   {"link 'proximal_bone'", "<box>", "'abc' is not a number"});
}

TEST(LoadRobossisRejects, EmptyAttribute) {
  expect_rejected<InvalidArgument>(replaced(bundled(), "upper=\"0.33\"", "upper=\"\""),
                                   {"joint 'leg1_d'", "upper", "is empty"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<origin xyz=\"0 0 0.25\"", "<origin xyz=\"  \""),
                                   {"joint 'moving_ring_float'", "xyz", "is empty"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<origin xyz=\"0 0 0.25\"", "<origin xyz=\"0 0.25\""),
                                   {"moving_ring_float", "has 2 value(s); expected 3"});
}

TEST(LoadRobossisRejects, NotXml) {
  expect_rejected<FileError>("<robot name=\"x\"><link name=\"a\">", {"edited.urdf", "not well-formed XML"});
  expect_rejected<FileError>("this is not xml at all", {"not well-formed XML"});
  expect_rejected<InvalidArgument>("<html/>", {"root element is <html>", "expected <robot>"});
  const auto dir = temp_dir("notxml");
  const std::string p = write(dir, "broken.urdf", bundled().substr(0, 500));
  expect_error<FileError>([&] { (void)load_robossis(p); }, {"broken.urdf", "not well-formed XML"});
  std::filesystem::remove_all(dir);
}

TEST(LoadRobossisRejects, MissingFile) {
  const std::string missing =
      (std::filesystem::temp_directory_path() / "robossis-no-such-dir" / "robossis.urdf").string();
  expect_error<FileError>([&] { (void)load_robossis(missing); }, {missing.c_str(), "does not exist"});
  expect_error<FileError>([] { (void)load_robossis(std::filesystem::temp_directory_path().string()); },
                          {"is a directory"});
}

TEST(LoadRobossisRejects, MissingLoopClosureFrame) {
  std::string t = removed(bundled(), "<link name=\"ring_anchor2\"/>", "/>");
  t = removed(t, "<joint name=\"ring_anchor2_mount\"", "</joint>");
  expect_rejected<InvalidArgument>(t, {"missing link 'ring_anchor2'", "loop closure of leg 2"});
  // The leg tip renamed: the leg chain still parses, the closure frame is missing.
  std::string u = replaced(bundled(), "<link name=\"leg3_tip\"/>", "<link name=\"leg3_end\"/>");
  u = replaced(u, "<child link=\"leg3_tip\"/>", "<child link=\"leg3_end\"/>");
  expect_rejected<InvalidArgument>(u, {"missing link 'leg3_tip'", "loop closure of leg 3"});
}

TEST(LoadRobossisRejects, InconsistentGeometry) {
  // Passive axis made parallel to the actuated axis: Q is no longer a frame.
  const std::string t = bundled();
  const auto j = t.find("<joint name=\"leg1_psi\"");
  std::string u = t;
  u.replace(u.find("<axis xyz=\"0 1 0\"/>", j), 19, "<axis xyz=\"1 0 0\"/>");
  expect_rejected<InvalidArgument>(u, {"leg 1", "leg1_psi", "orthonormal"});
  // U-joint axes that do not intersect.
  std::string v = t;
  const auto jp = v.find("<joint name=\"leg2_psi\"");
  v.replace(v.find("<origin xyz=\"0 0 0\"", jp), 19, "<origin xyz=\"0 0 0.01\"");
  expect_rejected<InvalidArgument>(v, {"joint 'leg2_psi'", "expected 0 0 0"});
  // Home pose outside the stroke.
  expect_rejected<InvalidArgument>(replaced(t, "<origin xyz=\"0 0 0.25\"", "<origin xyz=\"0 0 0.4\""),
                                   {"home pose", "leg 1", "length d"});
  // A non-box bone collision.
  expect_rejected<InvalidArgument>(replaced(t, "<box size=\"0.028 0.028 0.15\"/></geometry></collision>",
                                            "<sphere radius=\"0.02\"/></geometry></collision>"),
                                   {"link 'distal_bone'", "not a <box>"});
}

TEST(LoadRobossisRejects, InputUrdfdomOnlyLogsOrAccepts) {
  // urdfdom 3.0 prints an error and returns null, or silently accepts, for each of these; the raw XML
  // checks turn them into InvalidArgument naming the element.
  expect_rejected<InvalidArgument>(replaced(bundled(), "<robot name=\"robossis\">", "<robot>"),
                                   {"<robot> has no name attribute"});
  expect_rejected<InvalidArgument>(replaced(bundled(),
                                            "<geometry><box size=\"0.028 0.028 0.2\"/></geometry></collision>",
                                            "<geometry></geometry></collision>"),
                                   {"link 'proximal_bone'", "<geometry>", "no shape element"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<box size=\"0.028 0.028 0.2\"/></geometry></collision>",
                                            "<box/></geometry></collision>"),
                                   {"link 'proximal_bone'", "<box>", "missing attribute size"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<child link=\"ring_anchor3\"/>",
                                            "<child link=\"ring_anchor2\"/>"),
                                   {"joint 'ring_anchor3_mount'", "already the child of another joint"});
  // A joint whose parent is its own child: one parent per link and one root still hold, but the link never
  // reaches the root (urdfdom would build a shared-pointer cycle and leak it; found by fuzz_urdf).
  expect_rejected<InvalidArgument>(replaced(bundled(),
                                            "<parent link=\"moving_ring\"/>\n    <child link=\"ring_anchor3\"/>",
                                            "<parent link=\"ring_anchor3\"/>\n    <child link=\"ring_anchor3\"/>"),
                                   {"link 'ring_anchor3'", "cycle of joints"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "<material name=\"bone\"/></visual>",
                                            "<material name=\"ivory\"/></visual>"),
                                   {"link 'proximal_bone'", "material 'ivory'"});
  expect_rejected<InvalidArgument>(replaced(bundled(), "type=\"prismatic\"", "type=\"telescopic\""),
                                   {"joint 'leg1_d'", "type=\"telescopic\""});
}

}  // namespace
