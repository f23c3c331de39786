robossis_add_benchmark(bench_robossis SOURCES bench_robossis.cpp LIBS robossis::urdf)
