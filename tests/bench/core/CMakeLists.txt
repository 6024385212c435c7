sot_benchmark(bench_core SOURCES bench_core.cc LIBS Sot::sot_core Sot::sot_model)
target_include_directories(bench_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/plugins/core)
add_dependencies(bench_core sot-core)
