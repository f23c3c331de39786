# sigma.7 kinematics. Target: each <= 150 ns.
robossis_add_benchmark(bench_sigma7 SOURCES bench_sigma7.cpp)
