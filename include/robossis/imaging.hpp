/// @file
/// Area header of the virtual C-arm and fluoroscopy. Header-only except png_io.hpp and
/// fluoroscopy_views.hpp, whose functions are in the compiled robossis::imaging (libpng).
#pragma once

#include "robossis/imaging/attenuation.hpp"
#include "robossis/imaging/carm.hpp"
#include "robossis/imaging/carm_jog.hpp"
#include "robossis/imaging/fluoroscopy_render.hpp"
#include "robossis/imaging/robossis_xray_scene.hpp"
#include "robossis/imaging/xray_primitives.hpp"
#include "robossis/imaging/xray_scene.hpp"
