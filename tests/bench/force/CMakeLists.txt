# Led by the hand in the Bullet simulation, the SoT in the loop (a plain harness: figures printed
# beside their goals, nothing asserted).
if(TARGET sot_openhrp)
  add_executable(bench_led_by_hand bench_led_by_hand.cc)
  target_link_libraries(bench_led_by_hand PRIVATE Sot::sot_openhrp Sot::sot_simulator Sot::source_tree sot_walking)
  set_target_properties(bench_led_by_hand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  sot_target_warnings(bench_led_by_hand)
endif()
