# Integration tests of the coshell: real omniNames, real sot-server and coshell processes.
foreach(_test coshell_server_test coshell_lifecycle_test coshell_cli_test)
  sot_test(integration_${_test} SOURCES ${_test}.cc LIBS Sot::sot_client Sot::sot_orb GTest::gmock TIMEOUT 240 LABELS integration)
  add_dependencies(integration_${_test} sot-server coshell sot-test-entities)
endforeach()
sot_test(coshell_orb_arguments_test SOURCES orb_arguments_test.cc LIBS Sot::sot_orb)
sot_test(integration_coshell_sot_core_test SOURCES coshell_sot_core_test.cc LIBS Sot::sot_client Sot::sot_orb TIMEOUT 120 LABELS integration)
add_dependencies(integration_coshell_sot_core_test sot-server sot-core)
# It measures the tick period under load: alone, so that other tests do not take its cores.
set_tests_properties(integration_coshell_server_test PROPERTIES RUN_SERIAL TRUE)
