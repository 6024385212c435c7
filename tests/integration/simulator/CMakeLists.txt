# Faulty controller plugin for the refusal test (a module, loaded by path).
add_library(sot_test_faulty_controller MODULE nan_controller.cc)
target_link_libraries(sot_test_faulty_controller PRIVATE Sot::sot_controller_api)
set_target_properties(sot_test_faulty_controller PROPERTIES PREFIX "")
sot_target_warnings(sot_test_faulty_controller)

sot_test(test_simulator_cli SOURCES cli_test.cc LABELS simulator integration TIMEOUT 240 DEPENDS sot-simulator sot_test_faulty_controller)

sot_test(test_simulator_remote_controller SOURCES remote_controller_test.cc LIBS Sot::idl_OpenHRP
  LABELS simulator integration TIMEOUT 240 DEPENDS sot-simulator sot-remote-controller hold_posture_controller)
