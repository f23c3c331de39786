# Muscle loads. Targets: BM_MuscleWrench <= 1 us for the bundled twelve-unit set (one tick's share),
# BM_HapticTickMuscles <= 3 us (the full tick with them).
robossis_add_benchmark(bench_tissue SOURCES bench_tissue.cpp LIBS robossis_tissue robossis::urdf)
