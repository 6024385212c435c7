# Integration tests of the coshell: real omniNames, real sot-server and coshell processes.
# coshell_server_test and hostile_client_test measure the tick period under load: alone, so
# that other tests do not take their cores.
foreach(_test coshell_server_test coshell_lifecycle_test coshell_cli_test hostile_client_test)
  set(_serial)
  if(_test MATCHES "^(coshell_server_test|hostile_client_test)$")
    set(_serial RUN_SERIAL)
  endif()
  sot_test(integration_${_test} SOURCES ${_test}.cc LIBS Sot::sot_client Sot::sot_orb GTest::gmock TIMEOUT 240
    LABELS integration DEPENDS sot-server coshell sot-test-entities sot-dynamic ${_serial})
endforeach()
sot_test(coshell_orb_arguments_test SOURCES orb_arguments_test.cc LIBS Sot::sot_orb)
sot_test(integration_coshell_sot_core_test SOURCES coshell_sot_core_test.cc LIBS Sot::sot_client Sot::sot_orb
  TIMEOUT 120 LABELS integration DEPENDS sot-server sot-core)
# Kills and restarts omniNames under sot-server, sot-planner and sot-simulator, with a 2 s budget:
# alone.
sot_test(integration_coshell_naming_restart_test SOURCES naming_restart_test.cc LIBS Sot::sot_client Sot::sot_orb
  TIMEOUT 120 LABELS integration DEPENDS sot-server sot-planner sot-simulator coshell RUN_SERIAL)
