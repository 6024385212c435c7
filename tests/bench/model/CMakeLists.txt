# sot_model_kdl_reference (the KDL tree built from a Model) is defined in tests/unit/model.
sot_benchmark(bench_model SOURCES model_bench.cc LIBS sot_model_kdl_reference Sot::sot_solver)
