# The decision server and the planner over real processes: omniNames, a robot-less sot-server
# with the real pattern generator, sot-planner and sot-decision. The walk test counts the polls
# of a walk in robot time: alone, so that the tick loop keeps its pace.
foreach(_test decision_walk_test decision_failure_test decision_together_test)
  set(_serial)
  if(_test STREQUAL "decision_walk_test")
    set(_serial RUN_SERIAL)
  endif()
  sot_test(integration_${_test} SOURCES ${_test}.cc
    LIBS Sot::sot_client Sot::sot_orb Sot::idl_Decision Sot::idl_PathPlanner TIMEOUT 240 LABELS integration
    DEPENDS sot-server sot-planner sot-decision sot-core sot-pattern-generator ${_serial})
endforeach()
