/// @file
/// Load the sigma.7 model from URDF (compiled in robossis::urdf; urdfdom stays inside src/urdf).
/// Implements the file side of docs/sigma7_kinematics.md (parameters of §4, limits, wrist axes of §8) and the
/// link/joint description of paper IV.B (the HC as links connected by joints, parent-child, closed loops).
///
/// File convention (urdf/sigma7.urdf documents it in its header comment, docs/sigma7_kinematics.md in full):
/// - root link `sigma7_device` = device frame {D}; fixed joint `delta_mount` -> `delta_base` = {Δ}, origin
///   (rotation M, translation −M c_0): the delta -> device mapping p_dev = M (p_Δ − c_0) (an assumption).
/// - per arm i = 0, 1, 2 the chain delta_base -arm<i>_motor (revolute, active)-> arm<i>_upper
///   -arm<i>_elbow_flex-> arm<i>_elbow -arm<i>_elbow_swing-> arm<i>_forearm -arm<i>_effector_swing->
///   arm<i>_distal -arm<i>_effector_flex-> arm<i>_tip (passive joints: continuous or revolute).
///   arm<i>_motor origin = (R_B cos φ_i, R_B sin φ_i, 0), yaw φ_i, axis y; elbow_flex origin (L_a, 0, 0),
///   axis y; elbow_swing axis z; effector_swing origin (L_b, 0, 0), axis z; effector_flex axis y.
/// - `effector` hangs from delta_base by the floating joint `effector_floating` (origin = c_0, no rotation);
///   loop closures: link arm<i>_tip must coincide with link `effector_arm<i>`, fixed to the effector by
///   `effector_arm<i>_mount` at (r_E cos φ_i, r_E sin φ_i, 0), yaw φ_i.
/// - wrist: effector -wrist_1-> wrist_link_1 -wrist_2-> wrist_link_2 -wrist_3-> `handle`, revolute, no
///   translations (intersecting axes); wrist_1's origin rotation is Mᵀ (handle = identity in {D} at zero);
///   each axis is ± a device axis, which gives the axis order and signs.
/// - grasp: `grasp` (revolute, parent handle) -> grasp_finger -grasp_finger_tip_mount (fixed)->
///   grasp_finger_tip; L_g = distance of the tip from the grasp axis; limits [0, max] = right hand,
///   [−max, 0] = left hand.
/// Read from the file: R_B, r_E, L_a, L_b, φ_i, M, c_0, motor / wrist / grasp limits (<limit>), motor
/// efforts, wrist axis order and signs, L_g, handedness. Joint offsets and signs are calibration, not
/// geometry: they keep their defaults (0, +1).
///
/// Errors: FileError if the file is missing, unreadable or not XML (message names the path);
/// InvalidArgument naming the element for any malformed content (missing link or joint, wrong joint type,
/// missing <limit>, empty or non-finite attribute, arms that disagree, axes not intersecting, ...).
#pragma once

#include <string>

#include "robossis/sigma7/model.hpp"

namespace robossis {

/// Load a sigma.7 model from a URDF file. Python: `load_sigma7(path)`.
[[nodiscard]] Sigma7Model load_sigma7(const std::string& path);

/// Load the bundled urdf/sigma7.urdf (default_sigma7_urdf_path()). Python: `load_sigma7()`.
[[nodiscard]] Sigma7Model load_sigma7();

/// Load from URDF text; `source` names it in error messages.
[[nodiscard]] Sigma7Model load_sigma7_from_string(const std::string& xml, const std::string& source = "<string>");

/// Path of the bundled URDF: $ROBOSSIS_DATA_DIR/sigma7.urdf when the environment variable is set and
/// non-empty, else <data dir>/sigma7.urdf: the installed share/robossis/urdf, or the source tree's urdf/.
[[nodiscard]] std::string default_sigma7_urdf_path();

}  // namespace robossis
