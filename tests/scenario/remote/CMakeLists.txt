# The SoT as a remote OpenHRP controller: real omniNames, sot-controller, sot-simulator and
# coshell processes.
sot_test(scenario_remote_controller_test SOURCES remote_controller_test.cc
  LIBS Sot::sot_client Sot::sot_orb Sot::idl_OpenHRP LABELS scenario TIMEOUT 180
  DEPENDS sot-controller sot-simulator coshell sot-core sot-dynamic)
