// Independent check of the loop-closure convention of urdf/sigma7.urdf: the tree is composed here with
// urdfdom and Eigen (not with the loader), driven by the active joints and the passive values from
// robossis::delta_arm_joints; every link arm<i>_tip must then coincide with effector_arm<i>, and the handle
// must have the pose reported by the model (position = delta FK, rotation = wrist FK) in sigma7_device.
#include <map>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "robossis/sigma7.hpp"
#include "support/eigen_matchers.hpp"
#include "support/random.hpp"

namespace {

using robossis::Matrix3d;
using robossis::Vector3d;
using Iso = Eigen::Isometry3d;

Iso origin_of(const urdf::Joint& j) {
  const urdf::Pose& p = j.parent_to_joint_origin_transform;
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Iso X = Iso::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

// Pose of `link` in the root for joint values `q` (revolute/continuous: angle; floating: `floating`).
Iso link_pose(const urdf::ModelInterface& model, const std::string& link, const std::map<std::string, double>& q,
              const Iso& floating) {
  Iso X = Iso::Identity();
  urdf::LinkConstSharedPtr l = model.getLink(link);
  while (l && l->parent_joint) {
    const urdf::Joint& j = *l->parent_joint;
    Iso motion = Iso::Identity();
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      const auto it = q.find(j.name);
      EXPECT_NE(it, q.end()) << "no value for joint " << j.name;
      const double v = it == q.end() ? 0.0 : it->second;
      motion.linear() = Eigen::AngleAxisd(v, Vector3d(j.axis.x, j.axis.y, j.axis.z)).toRotationMatrix();
    } else if (j.type == urdf::Joint::FLOATING) {
      motion = floating;
    }
    X = origin_of(j) * motion * X;
    l = model.getLink(j.parent_link_name);
  }
  return X;
}

TEST(Sigma7UrdfChain, LoopsCloseAndHandleMatchesTheModel) {
  const auto model = urdf::parseURDFFile(std::string(ROBOSSIS_URDF_DIR) + "/sigma7.urdf");
  ASSERT_TRUE(model);
  const robossis::Sigma7Model m;  // the file's documented defaults (checked separately by test_load_sigma7)
  robossis::test::Rng rng(47);
  for (int k = 0; k < 500; ++k) {
    const Vector3d qd(robossis::test::uniform(rng, -0.5, 1.39), robossis::test::uniform(rng, -0.5, 1.39),
                      robossis::test::uniform(rng, -0.5, 1.39));
    const Vector3d qw(robossis::test::uniform(rng, -2.0, 2.0), robossis::test::uniform(rng, -1.2, 1.2),
                      robossis::test::uniform(rng, -1.7, 1.7));
    const auto fk = robossis::delta_fk(m.delta, qd);
    ASSERT_TRUE(fk.ok());
    const auto aj = robossis::delta_arm_joints(m.delta, qd, fk.position);
    std::map<std::string, double> q;
    for (int i = 0; i < 3; ++i) {
      const std::string a = "arm" + std::to_string(i);
      q[a + "_motor"] = aj.motor[i];
      q[a + "_elbow_flex"] = aj.elbow_flex[i];
      q[a + "_elbow_swing"] = aj.elbow_swing[i];
      q[a + "_effector_swing"] = aj.effector_swing[i];
      q[a + "_effector_flex"] = aj.effector_flex[i];
    }
    q["wrist_1"] = qw[0];
    q["wrist_2"] = qw[1];
    q["wrist_3"] = qw[2];
    Iso floating = Iso::Identity();  // the effector translates from its home pose c_0 to p_Δ
    floating.translation() = fk.position - m.workspace_centre;
    for (int i = 0; i < 3; ++i) {
      const Iso tip = link_pose(*model, "arm" + std::to_string(i) + "_tip", q, floating);
      const Iso att = link_pose(*model, "effector_arm" + std::to_string(i), q, floating);
      ASSERT_EIGEN_NEAR(tip.translation(), att.translation(), 1e-12) << "arm " << i << " k " << k;
      ASSERT_EIGEN_NEAR(tip.linear(), att.linear(), 1e-12) << "arm " << i;
    }
    const Iso handle = link_pose(*model, "handle", q, floating);
    EXPECT_EIGEN_NEAR(handle.translation(), m.delta_fk(qd).position, 1e-12);
    EXPECT_EIGEN_NEAR(handle.linear(), m.wrist_fk(qw), 1e-12);
  }
}

}  // namespace
