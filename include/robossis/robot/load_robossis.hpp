/// @file
/// Load the Robossis model from URDF (compiled in robossis::urdf; urdfdom stays inside src/urdf).
///
/// File convention (urdf/robossis.urdf documents it in its header comment, docs/robossis_kinematics.md in
/// full): root link `fixed_ring` = {F}; per leg i = 1..3 the chain
///   fixed_ring -leg{i}_theta (revolute)-> -leg{i}_psi (revolute)-> -leg{i}_d (prismatic)->
///   -leg{i}_sph_z (revolute/continuous)-> -leg{i}_sph_y (revolute)-> -leg{i}_sph_x (revolute)-> leg{i}_tip;
/// the moving ring `moving_ring` = {M} attached by the floating joint `moving_ring_float` whose origin is
/// the home pose; loop-closure frames `ring_anchor{i}` fixed to moving_ring (origin b_i, rotation C_i),
/// which must coincide with `leg{i}_tip`. The links `proximal_bone` and `distal_bone` (the bone boxes) belong
/// to the scene: load_robossis_scene (scene/load_robossis_scene.hpp) reads them, load_robossis ignores them.
/// Read from the file: A_i (leg{i}_theta origin), Q_i = [a1 a2 e0] (the three joint axes in {F}), b_i and
/// C_i (ring_anchor{i}), limits of theta/psi/d (<limit>), the cone limit (min |limit| of leg{i}_sph_y and
/// leg{i}_sph_x), actuator ratings (<limit effort> of leg{i}_d, leg{i}_theta), home pose.
/// L_c = mean |b_i|.
///
/// Errors: FileError if the file is missing/unreadable/not XML (message names the path); InvalidArgument
/// naming the element for any malformed content (missing link, joint or loop-closure frame, wrong joint
/// type, missing <limit>, empty or non-finite attribute, non-intersecting U-joint axes, home pose out of
/// the joint limits, ...).
#pragma once

#include <string>

#include "robossis/robot/model.hpp"

namespace robossis {

/// Load the Robossis robot (without its bones) from a URDF file. Python: `load_robossis(path)`.
[[nodiscard]] RobossisModel load_robossis(const std::string& path);

/// Load the bundled urdf/robossis.urdf (default_robossis_urdf_path()). Python: `load_robossis()`.
[[nodiscard]] RobossisModel load_robossis();

/// Load from URDF text; `source` names it in error messages.
[[nodiscard]] RobossisModel load_robossis_from_string(const std::string& xml, const std::string& source = "<string>");

/// Path of the bundled URDF: $ROBOSSIS_DATA_DIR/robossis.urdf when the environment variable is set and
/// non-empty, else <data dir>/robossis.urdf: the Python package's own urdf/, the installed
/// share/robossis/urdf, or (a build tree only) the source tree's urdf/.
[[nodiscard]] std::string default_robossis_urdf_path();

}  // namespace robossis
