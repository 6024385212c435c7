sot_test(coshell_probes_test SOURCES probes_test.cc LIBS Sot::sot_coshell Sot::allocation_counter)
sot_test(coshell_kept_answers_test SOURCES kept_answers_test.cc LIBS Sot::sot_coshell
  INCLUDES ${PROJECT_SOURCE_DIR}/server/coshell/src DEPENDS sot-test-entities)
