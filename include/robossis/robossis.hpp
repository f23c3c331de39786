/// @file
/// Umbrella header: every part of robossis that needs no third-party library beyond Eigen: core, contact
/// (its SIMD cores are compiled in robossis::contact, which robossis::core links), the Robossis and Sigma.7
/// kinematics (robossis/robot.hpp, robossis/sigma7.hpp), the scene (robot and bones, scene/scene.hpp), the devices, mapper, haptic loop, runner and
/// recorder (robossis/teleop.hpp) and the virtual C-arm (robossis/imaging.hpp). Not included, because each
/// needs its own compiled part: the URDF loaders (robot/load_robossis.hpp, scene/load_robossis_scene.hpp,
/// sigma7/load_sigma7.hpp: robossis::urdf), PNG I/O and the standard views (imaging/png_io.hpp, imaging/fluoroscopy_views.hpp:
/// robossis::imaging) and the Force Dimension device (device/force_dimension.hpp). Linking
/// robossis::robossis gives every compiled part but the device SDK's.
#pragma once

#include "robossis/version.hpp"

#include "robossis/core/check.hpp"
#include "robossis/core/norm_limits.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/types.hpp"

#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/contact_coherence.hpp"
#include "robossis/contact/obb.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/contact/sat_batch.hpp"

#include "robossis/imaging.hpp"
#include "robossis/robot.hpp"
#include "robossis/scene/scene.hpp"
#include "robossis/sigma7.hpp"
#include "robossis/teleop.hpp"
