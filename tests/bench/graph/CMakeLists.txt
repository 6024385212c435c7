sot_benchmark(bench_graph SOURCES graph_bench.cc LIBS Sot::sot_graph Sot::allocation_counter)
