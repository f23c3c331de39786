/// @file
/// Every numerical tolerance and threshold of the library, in one place. Each constant says what it bounds,
/// its unit and why it has that value; the code that uses it names it instead of repeating the literal.
/// A value that is the same number as another but bounds something else has its own name, so one can change
/// without the other. Templates convert with S(kName): the float build rounds the same double.
#pragma once

namespace robossis {

// ---- rotations, quaternions, unit vectors (core) -----------------------------------------------------------

/// Default tolerance of is_rotation / validate_rotation: max |R^T R - I| and |det R - 1| (unitless). A
/// rotation computed in double is orthonormal to about 1e-15 and passes; a matrix typed with a few digits,
/// or scaled by 1 + 1e-6, does not.
inline constexpr double kRotationTolerance = 1e-9;

/// Smallest quaternion norm Pose::from_quaternion normalises (unitless). Above it normalisation is exact to
/// double precision; below it the input is a zero quaternion, not a rotation.
inline constexpr double kQuaternionNormFloor = 1e-12;

/// Largest | |v| - 1 | of a direction parameter that must be a unit vector (the fracture-reduction femur axis
/// and lateral direction, unitless): the same margin as kRotationTolerance, so a vector normalised in double
/// passes and one typed with a few digits does not.
inline constexpr double kUnitVectorTolerance = 1e-9;

/// Smallest |a x b| of two unit directions that are taken as different (the sine of their angle, unitless).
/// 1e-6 rad apart is already far below any direction a script means; closer, the two are one direction.
inline constexpr double kParallelSineTolerance = 1e-6;

/// so3_exp switches to its Taylor series below this theta^2 [rad^2]: (1 - cos theta) / theta^2 cancels there,
/// while the series' first dropped term (theta^4 / 720) is below 1e-26, far under double rounding of 1/2.
inline constexpr double kSo3ExpTaylorAngleSquared = 1e-12;

/// so3_log returns the zero vector when sin(theta) is below this (unitless): the guard against dividing by
/// an exact zero; any larger sine gives a finite theta / (2 sin theta).
inline constexpr double kSo3LogZeroSine = 1e-300;

/// rpy_from_rotation treats cos(beta) at or below this as the gimbal lock beta = +-pi/2 (unitless), where
/// alpha and gamma are no longer separate; alpha is then set to 0.
inline constexpr double kRpyGimbalTolerance = 1e-12;

// ---- Robossis robot (robot/) -------------------------------------------------------------------------------

/// Orthonormality of the leg frames Q_i and socket rotations C_i (RobossisModel::validate, load_robossis;
/// unitless, as kRotationTolerance). Looser than kRotationTolerance, so that leg frames assembled from URDF
/// axes and rpy angles written with about seven significant digits are accepted.
inline constexpr double kLegFrameTolerance = 1e-6;

/// Platform anchors b_1, b_2, b_3 with |(b2 - b1) x (b3 - b1)| below this [m^2] are collinear: no ring
/// triangle to recover the pose from. A millimetre-sized triangle is still a million times larger.
inline constexpr double kCollinearAnchorsFloor = 1e-9;

/// leg_ik: a leg shorter than this [m] (spherical centre on the universal joint) has no direction and is
/// degenerate. Far below any real leg (0.18 m and more) and above 0, which a rounded zero could miss.
inline constexpr double kLegLengthFloor = 1e-12;

/// Default FK convergence bound on max |g_ij| = | |B_i - B_j|^2 - l_ij^2 | [m^2] (FkOptions::tolerance):
/// a few 1e-14 m on the ring's distances (g ~ 2 l delta with l = 0.2 to 0.3 m), reached in a few Newton
/// steps and a few hundred ulps of l^2 above what rounding allows.
inline constexpr double kFkResidualTolerance = 1e-14;

/// FK takes an undamped Newton step only when |det J| exceeds this times max|J_ij|^3 (unitless, relative):
/// below it J is singular to about twelve digits and the step would be noise, so damping takes over.
inline constexpr double kFkSingularDeterminant = 1e-12;

/// First Levenberg-Marquardt damping of FK, relative to the mean diagonal of J^T J (unitless): small enough
/// that the damped step is still nearly the Gauss-Newton one, large enough to regularise a singular J.
inline constexpr double kFkInitialDamping = 1e-6;

/// Added to the mean diagonal of J^T J [m^4 / rad^2] before scaling by kFkInitialDamping, so the damping is
/// positive even where J^T J = 0.
inline constexpr double kFkDampingFloor = 1e-30;

/// FK damping [m^4 / rad^2] below which the solver returns to undamped Newton steps: far below the
/// diagonal of J^T J at any usable geometry, so the damping no longer changes the step.
inline constexpr double kFkDampingReset = 1e-14;

/// assembly_modes: two solutions closer than this in every wrapped passive angle are one mode [rad]
/// (AssemblyModeOptions::dedupe): far above the spread of one root polished from different seeds, far
/// below the grid step (3e-3 rad at 2048 samples) that separates the modes the sweep can tell apart.
inline constexpr double kAssemblyModeDedupe = 1e-7;

/// assembly_modes: a local minimum of |f(psi_1)| below this fraction of the largest l_ij^2 (unitless) is
/// polished as a possible tangential (double) root. Larger minima are far from any root at the grid
/// resolution; Newton polishing discards the false candidates.
inline constexpr double kAssemblyModeTangentialRoot = 1e-2;

/// efforts_from_wrench: relative pivot threshold of the FullPivLU of J^T (unitless). A pivot smaller than
/// this times the largest one means J^T is singular to about ten digits: no meaningful efforts.
inline constexpr double kEffortsPivotThreshold = 1e-10;

/// Workspace sweep: default bisection tolerance on the boundary [m or rad] (WorkspaceOptions::tolerance):
/// a tenth of a micrometre or microradian, well below what a joint limit is known to.
inline constexpr double kWorkspaceBisectionTolerance = 1e-7;

/// Default singularity flag of the dimensionally homogeneous Jacobian J_h (unitless;
/// SingularityThresholds): singular when sigma_min(J_h) < kSingularMinSigma ... (cond(J_h) = 2.41 at home,
/// docs/robossis_kinematics.md §10: both bounds are about three orders of magnitude from normal operation).
inline constexpr double kSingularMinSigma = 1e-3;
/// ... or cond(J_h) > kSingularMaxCondition.
inline constexpr double kSingularMaxCondition = 1e3;

// ---- sigma.7 haptic device (sigma7/) -----------------------------------------------------------------------

/// Default tolerance on the normalised delta singularity measures det A / L_b^3 and B_ii / (L_a L_b)
/// (unitless; Sigma7Model::singularity_tolerance): both are of order 1 in the workspace.
inline constexpr double kDeltaSingularityTolerance = 1e-6;

/// delta_fk: two sphere centres closer than this times L_b, or the third this close to their line, are
/// degenerate (unitless, relative to the forearm length): no unique intersection circle.
inline constexpr double kDeltaDegenerateDistance = 1e-9;

/// DeltaGeometry: arm angles phi_i, phi_j with |sin((phi_i - phi_j) / 2)| at or below this coincide
/// (unitless; about 0.11 deg apart): the arms would sit on top of each other.
inline constexpr double kDeltaArmSeparation = 1e-3;

/// Default threshold on cos(q_2) below which wrist_ik reports the gimbal singularity (unitless).
inline constexpr double kWristGimbalTolerance = 1e-9;

/// Sigma7Model::mirrored: the mirror normal M^T y in {Delta} must lie in the base plane, |z| below this
/// (unitless, M is a rotation); otherwise the mirror image is not another delta with rotated arms.
inline constexpr double kSigma7MirrorNormalTolerance = 1e-9;

/// reachable_workspace_radius: default bisection tolerance on a ray's boundary [m], a micrometre against
/// a radius of about 75 mm.
inline constexpr double kSigma7WorkspaceRadiusTolerance = 1e-6;

// ---- URDF loaders (src/urdf/) ------------------------------------------------------------------------------

/// Lengths and positions read from a URDF that must coincide, agree between arms or vanish [m]. URDF
/// numbers are decimal text; 1e-9 m accepts their rounding and refuses any real offset.
inline constexpr double kUrdfLengthTolerance = 1e-9;

/// sigma.7 URDF: joint axes and origin rotations that must match the expected ones (|difference|,
/// unitless). Strict, as kRotationTolerance: the angles must be written to full double precision, as
/// urdf/sigma7.urdf does.
inline constexpr double kSigma7UrdfAngleTolerance = 1e-9;

/// Robossis URDF: joint axes and zero origin rotations that must match the expected ones (|difference|,
/// unitless), as loose as kLegFrameTolerance since the leg frames are built from them.
inline constexpr double kRobossisUrdfAxisTolerance = 1e-6;

/// A joint <axis> shorter than this (unitless, before normalising) is zero: no direction.
inline constexpr double kUrdfAxisNormFloor = 1e-12;

// ---- device scripts (device/) ------------------------------------------------------------------------------

/// CsvReplayScript: a row whose quaternion norm is at or below this is refused (unitless). A recorded
/// quaternion is unit to the printed digits; a near-zero one is a blank or corrupt row.
inline constexpr double kReplayQuaternionNormFloor = 1e-9;

// ---- imaging (imaging/) ------------------------------------------------------------------------------------

/// XrayScene: orthonormality of primitive rotations (unitless, as kRotationTolerance). The renderer works in
/// float (relative rounding 6e-8), so 1e-6 is invisible in the image and accepts poses composed from
/// rounded inputs.
inline constexpr double kXrayRotationTolerance = 1e-6;

/// A segment shorter than this [m] has no direction: a rod whose end points coincide, or a robot leg whose
/// spherical centre sits on its base anchor (not redrawn).
inline constexpr double kXrayMinSegmentLength = 1e-9;

/// frame_with_axis: a hint whose part orthogonal to the axis is shorter than this (the hint's unit) is
/// parallel to the axis, and any perpendicular x is taken instead.
inline constexpr double kFrameHintParallelTolerance = 1e-9;

/// Fluoroscopy rasteriser: pixel-index margin of the projected bounding box [pixels], so rays through the
/// box's very rim are not lost to rounding of the projection.
inline constexpr double kPixelSpanMargin = 1e-6;

/// Fluoroscopy rasteriser: a bounding box with a corner less than this in front of the source [m] reaches
/// behind the source plane; it has no projective bound and every pixel is visited.
inline constexpr double kSourcePlaneMinDepth = 1e-9;

/// SAT: edge pairs whose |a_i x b_j| (the sine of the angle between the edges, unitless) is below this are
/// not tested; the error that can cause is at most 3 * kParallelEdgeEpsilon * (sum of the six half extents),
/// see contact/sat.hpp.
inline constexpr double kParallelEdgeEpsilon = 1e-6;

/// Rotations that arrive at run time (device readings, the mapper's anchor poses): orthonormality
/// (unitless). Looser than kRotationTolerance, because a device driver assembles its rotation from sensor
/// data and a frontend may send it through float.
inline constexpr double kPoseInputRotationTolerance = 1e-6;

/// Haptic loop stale timer: slack [s] so that a timeout of a whole number of periods latches on the first
/// tick past it, not one early from the rounding of the summed periods.
inline constexpr double kStaleTimeSlack = 1e-9;

/// Passivity controller: below this speed [m/s] no damping is added (alpha = -E / v^2 would blow up).
inline constexpr double kPassivityVelocityFloor = 1e-3;

/// Session recorder: the smallest depth [m] used as a weight when averaging contact pairs, so that pairs
/// that just touch still count.
inline constexpr double kContactDepthWeightFloor = 1e-12;

}  // namespace robossis
