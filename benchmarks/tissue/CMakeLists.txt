# Muscle loads. Target: BM_MuscleWrench <= 1 us for the bundled twelve-unit set (one tick's share).
if(TARGET robossis_tissue)
  robossis_add_benchmark(bench_tissue SOURCES bench_tissue.cpp LIBS robossis_tissue)
endif()
