# Haptic loop. Target: BM_HapticTick <= 2 us median; BM_HapticTickLatency reports p50/p99/max over 1e6 ticks.
robossis_add_benchmark(bench_teleop SOURCES bench_teleop.cpp LIBS robossis::urdf)
