# The SoT controlling the simulated HRP-2 in-process: per-period cost of the controller beside
# the physics step of the same run (a plain harness: figures printed; it exits 1 on a deadline miss).
if(SOT_BUILD_BENCHMARKS AND TARGET sot_openhrp)
  add_executable(bench_bridge bench_bridge.cc)
  target_link_libraries(bench_bridge PRIVATE Sot::sot_openhrp Sot::sot_simulator)
  target_compile_definitions(bench_bridge PRIVATE SOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(bench_bridge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  sot_target_warnings(bench_bridge)
  add_dependencies(bench_bridge sot-core sot-dynamic)
endif()
