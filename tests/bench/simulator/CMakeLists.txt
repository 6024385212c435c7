sot_benchmark(bench_simulator SOURCES bench_simulator.cc LIBS Sot::sot_simulator)
add_dependencies(bench_simulator hold_posture_controller)
target_compile_definitions(bench_simulator PRIVATE
  SOT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/simulator/scenes/default.scene"
  SOT_HOLD_POSTURE_CONTROLLER="$<TARGET_FILE:hold_posture_controller>")
if(TARGET sot_openhrp)
  sot_benchmark(bench_contacts SOURCES bench_contacts.cc LIBS Sot::case_study_run)
  add_dependencies(bench_contacts sot-core sot-dynamic sot-pattern-generator sot-force)
endif()
