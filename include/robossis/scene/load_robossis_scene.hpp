/// @file
/// Load the Robossis scene, the robot and the bone boxes it holds, from URDF (compiled in robossis::urdf;
/// urdfdom stays inside src/urdf).
///
/// File convention: the robot's (robot/load_robossis.hpp), plus the links `proximal_bone` (fixed to
/// fixed_ring) and `distal_bone` (fixed to moving_ring) whose <collision><box> elements are the bone OBBs,
/// the proximal boxes expressed in {F} and the distal ones in {M}.
///
/// Errors: FileError if the file is missing/unreadable/not XML (message names the path); InvalidArgument
/// naming the element for malformed robot content (as load_robossis) or a malformed bone box (the link and
/// the <collision> index), or a fragment without boxes.
#pragma once

#include <string>

#include "robossis/robot/load_robossis.hpp"  // default_robossis_urdf_path()
#include "robossis/scene/scene.hpp"

namespace robossis {

/// Load the robot and its bones from a URDF file. Python: `load_robossis_scene(path)`.
[[nodiscard]] Scene load_robossis_scene(const std::string& path);

/// Load the bundled urdf/robossis.urdf (default_robossis_urdf_path()). Python: `load_robossis_scene()`.
[[nodiscard]] Scene load_robossis_scene();

/// Load from URDF text; `source` names it in error messages.
[[nodiscard]] Scene load_robossis_scene_from_string(const std::string& xml, const std::string& source = "<string>");

}  // namespace robossis
