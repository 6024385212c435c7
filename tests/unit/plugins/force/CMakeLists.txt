sot_test(force_admittance_test SOURCES admittance_test.cc LIBS Sot::sot_force)
sot_test(force_task_force_test SOURCES task_force_test.cc LIBS Sot::sot_force Sot::allocation_counter DEPENDS sot-core sot-force)
sot_test(force_hrp2_test SOURCES hrp2_force_test.cc LIBS Sot::sot_force Sot::sot_model Sot::allocation_counter DEPENDS sot-core sot-force)
sot_test(force_script_test SOURCES script_test.cc LIBS Sot::sot_force Sot::sot_script Sot::sot_model DEPENDS sot-core sot-dynamic sot-force)
