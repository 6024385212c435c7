sot_test(scenario_bridge_standing_test SOURCES standing_test.cc
  LIBS Sot::sot_openhrp Sot::sot_simulator LABELS scenario TIMEOUT 600 DEPENDS sot-core sot-dynamic)
