# The case study end to end: real omniNames, sot-simulator with the SoT in-process, sot-planner,
# sot-decision and a coshell client; its checks shown to fail on a robot whose feet slide; and the
# robot through faults (the decision server killed mid-walk) and a soak of 16 clients.
foreach(test case_study slippery_floor faults)
  sot_test(scenario_${test}_test SOURCES ${test}_test.cc LIBS Sot::sot_client Sot::sot_orb
    LABELS scenario TIMEOUT 240 RUN_SERIAL
    DEPENDS sot-decision sot-planner sot-simulator sot-openhrp-controller sot-trace-kinematics sot-core sot-dynamic
      sot-pattern-generator sot-force)
endforeach()
# The same case study in one process, several times (tests/common/case_study_run.hh). Serial:
# it keeps a core busy for 15 s, which would take it from the tests that time a control loop.
sot_test(scenario_case_study_contacts_test SOURCES contacts_test.cc LIBS Sot::case_study_run
  LABELS scenario TIMEOUT 300 RUN_SERIAL DEPENDS sot-core sot-dynamic sot-pattern-generator sot-force)
# Walking with compliant arms (scripts/walk-with-person.sot), in one process: serial for the same
# reason.
sot_test(scenario_walk_with_person_test SOURCES walk_with_person_test.cc
  LIBS Sot::sot_openhrp Sot::sot_simulator Sot::source_tree LABELS scenario TIMEOUT 300 RUN_SERIAL
  DEPENDS sot-core sot-dynamic sot-pattern-generator sot-force)
# Led by the hand (scripts/led-by-hand.sot), in one process: serial for the same reason.
sot_test(scenario_led_by_hand_test SOURCES led_by_hand_test.cc
  LIBS Sot::sot_openhrp Sot::sot_simulator Sot::source_tree sot_walking LABELS scenario TIMEOUT 300 RUN_SERIAL
  DEPENDS sot-core sot-dynamic sot-pattern-generator sot-force)
