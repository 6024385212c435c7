sot_benchmark(bench_solver SOURCES solver_bench.cc LIBS sot_solver_samples)
