/// @file
/// The haptic loop's default rate: the paper's haptic cycle runs at 1 kHz (the Sigma.7 and the simulated
/// Robossis exchange a sample and a force once per millisecond). The stability guard and the
/// rendered-impedance check bound the impedance at this rate unless told the real one, and the LoopRunner
/// runs the loop at it by default.
#pragma once

namespace robossis {

/// The paper's haptic rate [Hz] (period 1 ms).
inline constexpr double kDefaultLoopRateHz = 1000.0;

}  // namespace robossis
