# The decision machine's transition table, without servers.
sot_test(decision_state_table_test SOURCES state_table_test.cc LIBS Sot::sot_decision)
