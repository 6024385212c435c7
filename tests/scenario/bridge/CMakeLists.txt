sot_test(scenario_bridge_standing_test SOURCES standing_test.cc
  LIBS Sot::sot_openhrp Sot::sot_simulator LABELS scenario TIMEOUT 600 DEPENDS sot-core sot-dynamic)
sot_test(bridge_device_following_error_test SOURCES device_following_error_test.cc
  LIBS Sot::sot_openhrp Sot::allocation_counter)
