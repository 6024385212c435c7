# The case study end to end: real omniNames, sot-simulator with the SoT in-process, sot-planner,
# sot-decision and a coshell client.
if(TARGET sot-decision AND TARGET sot-planner AND TARGET sot-simulator)
  sot_test(scenario_case_study_test SOURCES case_study_test.cc LIBS Sot::sot_client Sot::sot_orb
    LABELS scenario TIMEOUT 240)
  add_dependencies(scenario_case_study_test sot-decision sot-planner sot-simulator sot-openhrp-controller
    sot-core sot-dynamic sot-pattern-generator sot-force)
  set_tests_properties(scenario_case_study_test PROPERTIES RUN_SERIAL TRUE)
endif()
