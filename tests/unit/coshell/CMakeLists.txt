sot_test(coshell_probes_test SOURCES probes_test.cc LIBS Sot::sot_coshell Sot::allocation_counter)
