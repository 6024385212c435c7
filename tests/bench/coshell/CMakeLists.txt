sot_benchmark(bench_coshell SOURCES bench_coshell.cc LIBS Sot::sot_coshell)
add_dependencies(bench_coshell sot-test-entities)
sot_benchmark(bench_hostile SOURCES bench_hostile.cc LIBS Sot::sot_coshell)
add_dependencies(bench_hostile sot-test-entities)
