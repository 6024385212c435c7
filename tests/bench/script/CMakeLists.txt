sot_benchmark(bench_script SOURCES script_bench.cc LIBS Sot::sot_script)
add_dependencies(bench_script sot-test-entities)
