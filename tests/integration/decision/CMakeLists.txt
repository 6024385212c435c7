# The decision server and the planner over real processes: omniNames, a robot-less sot-server
# with the real pattern generator, sot-planner and sot-decision.
foreach(_test decision_walk_test decision_failure_test)
  sot_test(integration_${_test} SOURCES ${_test}.cc
    LIBS Sot::sot_client Sot::sot_orb Sot::idl_Decision Sot::idl_PathPlanner TIMEOUT 240 LABELS integration)
  add_dependencies(integration_${_test} sot-server sot-planner sot-decision sot-core sot-pattern-generator)
endforeach()
# It counts the polls of a walk in robot time: alone, so that the tick loop keeps its pace.
set_tests_properties(integration_decision_walk_test PROPERTIES RUN_SERIAL TRUE)
