/// @file
/// Load a muscle set from its JSON data file (compiled in robossis::tissue; nlohmann-json stays inside
/// src/tissue). The format is documented in docs/muscles.md; urdf/thigh_muscles.json is the default set.
///
/// Path points are given in named anatomical frames; each frame is placed on a fragment link of the robot
/// URDF (`proximal_bone` or `distal_bone`) by `xyz` [m] and `rpy` [rad] (URDF convention, R = Rz Ry Rx).
/// The links' mounts on the rings come from the scene (identity in urdf/robossis.urdf).
///
/// Errors: FileError if the file is missing or is not JSON (naming the path); InvalidArgument naming the
/// muscle, frame or field for any malformed content (unknown or missing key, wrong type, non-finite or
/// out-of-range number, unknown frame or link, a muscle that does not span the fracture, ...).
#pragma once

#include <string>

#include "robossis/core/pose.hpp"
#include "robossis/tissue/muscle_set.hpp"

namespace robossis {

/// Where the fragment links sit: proximal_bone in {F}, distal_bone in {M}.
struct FragmentMounts {
  Pose X_F_proximal;  ///< pose of link proximal_bone in {F}
  Pose X_M_distal;    ///< pose of link distal_bone in {M}
};

/// Parse a muscle set from JSON text; `source` names it in error messages.
[[nodiscard]] MuscleSet parse_muscle_set(const std::string& json_text, const FragmentMounts& mounts = {},
                                         const std::string& source = "<string>");

/// Load a muscle set from a JSON file.
[[nodiscard]] MuscleSet load_muscle_set(const std::string& path, const FragmentMounts& mounts = {});

/// Path of the bundled thigh_muscles.json, next to the bundled robossis.urdf.
[[nodiscard]] std::string default_muscle_set_path();

/// Load the bundled thigh muscle set (twelve units of OpenSim's gait2392 that span a mid-shaft fracture).
[[nodiscard]] MuscleSet load_default_muscle_set(const FragmentMounts& mounts = {});

}  // namespace robossis
