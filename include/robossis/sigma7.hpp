/// @file
/// All header-only sigma.7 kinematics (docs/sigma7_kinematics.md). The URDF loader is declared separately in
/// robossis/sigma7/load_sigma7.hpp (compiled, robossis::urdf).
#pragma once

#include "robossis/sigma7/arm_joints.hpp"
#include "robossis/sigma7/delta_fk.hpp"
#include "robossis/sigma7/delta_geometry.hpp"
#include "robossis/sigma7/delta_ik.hpp"
#include "robossis/sigma7/delta_jacobian.hpp"
#include "robossis/sigma7/device_state.hpp"
#include "robossis/sigma7/grasp.hpp"
#include "robossis/sigma7/model.hpp"
#include "robossis/sigma7/workspace.hpp"
#include "robossis/sigma7/wrist.hpp"
