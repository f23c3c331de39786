// The bundled thigh muscles against the forces measured or modelled in femoral shaft reduction:
// - Gosling et al., J Orthop Res 24(3), 2006 (doi 10.1002/jor.20045): intraoperative reduction of femoral
//   shaft fractures, peak resultant 411 N and 74 N m, distraction along the shaft up to 396 N;
// - Graham et al., "Bone-muscle interaction of the fractured femur", J Orthop Res 26(8), 2008 (doi 10.1002/jor.20611): a musculoskeletal model of the fractured
//   femur, 428 N for a mid-shaft fracture and 893 N of hip traction at 60 mm displacement, most sensitive to
//   the muscles' rest lengths.
// The muscles here are passive (resting activation 0, the anaesthetised default) and their rest lengths have
// adapted to the displaced fragment (adapted_to_pose): restoring length stretches them. Nothing below is
// fitted to those figures; docs/muscles.md lists the values this model gives and why they differ.
#include <gtest/gtest.h>

#include <vector>

#include "robossis/tissue/load_muscles.hpp"

namespace robossis {
namespace {

const Pose kAnatomical{Vector3d(0, 0, 0.25), Matrix3d::Identity()};  // the reduced fragment (home pose)

Pose shortened_by(double d) {
  Pose X = kAnatomical;
  X.position.z() -= d;  // toward the hip
  return X;
}

// The wrench with each unit's tendon elastic (static balance) instead of rigid.
Wrench elastic_wrench(const MuscleSet& set, const Pose& X_FM) {
  Wrench W;
  for (const Muscle& m : set.muscles) {
    const double L = path_length(m.path.data(), m.path.size(), X_FM, Twist{}).length;
    const MuscleTendonState s = elastic_tendon_static_state(m.parameters, set.curves, L, set.resting_activation);
    add_path_wrench(m.path.data(), m.path.size(), X_FM, s.tendon_force, W);
  }
  return W;
}

TEST(MuscleValidation, RestoringTwentyMillimetresOfShorteningStaysWithinTheMeasuredDistraction) {
  const MuscleSet set = adapted_to_pose(load_default_muscle_set(), kAnatomical, shortened_by(0.020));
  const double rigid = -muscle_wrench(set, kAnatomical, Twist{}).wrench_F.force.z();
  const double elastic = -elastic_wrench(set, kAnatomical).force.z();
  // Gosling: up to 396 N along the shaft. Passive fibres of gait2392 sit below their optimal length with hip
  // and knee extended, so they carry force only once stretched past it: the model gives a fraction of the
  // measured figure (tone and fascia, absent here, carry the rest).
  EXPECT_GT(rigid, 0.0);
  EXPECT_LE(rigid, 396.0) << "rigid-tendon traction " << rigid << " N exceeds Gosling's measured 396 N";
  EXPECT_GT(elastic, 0.0);
  EXPECT_LE(elastic, rigid) << "an elastic tendon can only take up stretch";
  // Graham's model needs 428 N at mid-shaft: ours is below it for the same reason.
  EXPECT_LT(rigid, 428.0);
}

TEST(MuscleValidation, HipTractionAtSixtyMillimetresIsOfTheOrderOfGrahamsModel) {
  const MuscleSet set = adapted_to_pose(load_default_muscle_set(), kAnatomical, shortened_by(0.060));
  const double rigid = -muscle_wrench(set, kAnatomical, Twist{}).wrench_F.force.z();
  const double elastic = -elastic_wrench(set, kAnatomical).force.z();
  // Graham: 893 N at 60 mm. Within a factor of three with elastic tendons; the rigid tendon puts the whole
  // 60 mm into the fibres and overshoots it several times, which is where the elastic tendon changes the
  // answer (docs/muscles.md).
  EXPECT_GT(elastic, 893.0 / 3.0) << "elastic-tendon traction " << elastic << " N";
  EXPECT_LT(elastic, 893.0 * 3.0) << "elastic-tendon traction " << elastic << " N";
  EXPECT_GT(rigid, elastic);
  // The curve rises monotonically with distraction.
  double previous = 0.0;
  for (double back = 0.0; back <= 0.0601; back += 0.01) {
    const double f = -muscle_wrench(set, shortened_by(0.060 - back), Twist{}).wrench_F.force.z();
    EXPECT_GE(f, previous - 1e-9) << "at " << back << " m of distraction";
    previous = f;
  }
}

TEST(MuscleValidation, CorrectingMalrotationNeedsLessThanTheMeasuredTorque) {
  const MuscleSet set = adapted_to_pose(load_default_muscle_set(), kAnatomical, shortened_by(0.020));
  for (double degrees : {10.0, 20.0, 30.0}) {
    Pose X = kAnatomical;
    X.rotation = Eigen::AngleAxisd(degrees * M_PI / 180.0, Vector3d::UnitZ()).toRotationMatrix();
    const Wrench W = muscle_wrench(set, X, Twist{}).wrench_F;
    // Gosling: up to 74 N m. The muscles resist the rotation (torque about the shaft opposes it).
    EXPECT_LT(W.torque.norm(), 74.0) << degrees << " deg";
    EXPECT_LT(W.torque.z(), 0.0) << degrees << " deg";
  }
}

TEST(MuscleValidation, ResidualToneRaisesTheHoldingForceMonotonically) {
  MuscleSet set = load_default_muscle_set();
  double previous = -1.0;
  for (double a : {0.0, 0.01, 0.02, 0.05, 0.1}) {
    set.resting_activation = a;
    const double f = -muscle_wrench(set, kAnatomical, Twist{}).wrench_F.force.z();
    EXPECT_GT(f, previous) << "activation " << a;
    previous = f;
  }
}

}  // namespace
}  // namespace robossis
