/// @file
/// Umbrella of the header-only Robossis kinematics (no urdfdom): model, IK (single and batch), FK,
/// assembly modes, Jacobian, statics, conditioning, workspace. The URDF loader is robot/load_robossis.hpp
/// (links robossis::urdf). See docs/robossis_kinematics.md.
#pragma once

#include "robossis/robot/assembly_modes.hpp"
#include "robossis/robot/conditioning.hpp"
#include "robossis/robot/fk.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/ik_batch.hpp"
#include "robossis/robot/jacobian.hpp"
#include "robossis/robot/model.hpp"
#include "robossis/robot/statics.hpp"
#include "robossis/robot/workspace.hpp"
