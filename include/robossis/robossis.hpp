/// @file
/// Umbrella header: everything header-only that needs no FCL, urdfdom or device SDK.
#pragma once

#include "robossis/version.hpp"

#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"
#include "robossis/core/rotation.hpp"
#include "robossis/core/spatial.hpp"
#include "robossis/core/types.hpp"

#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/obb.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"
#include "robossis/contact/sat_batch.hpp"
