/// @file
/// Umbrella of the teleoperation layer (docs/teleoperation.md): mapper, simulated sigma.7 with its scripts
/// and hand model, joint drives, haptic loop, fixed-rate runner (std::thread) and session recorder.
/// Header-only; the URDF loaders (robot/load_robossis.hpp, sigma7/load_sigma7.hpp) link robossis::urdf.
#pragma once

#include "robossis/device/csv_replay_script.hpp"
#include "robossis/device/device_script.hpp"
#include "robossis/device/hand_model.hpp"
#include "robossis/device/haptic_device.hpp"
#include "robossis/device/simulated_sigma7.hpp"
#include "robossis/loop/haptic_loop.hpp"
#include "robossis/loop/joint_drive.hpp"
#include "robossis/loop/latency_histogram.hpp"
#include "robossis/session/loop_runner.hpp"
#include "robossis/session/session_recorder.hpp"
#include "robossis/core/euler.hpp"
#include "robossis/teleop/mapper.hpp"
