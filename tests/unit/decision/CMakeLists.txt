# The decision machine's transition table, without servers.
sot_test(decision_state_table_test SOURCES state_table_test.cc LIBS Sot::sot_decision)
# The :stepseq text written from a plan's numbers, read back with the pattern generator's parser
# (sot_graph) and planned with its footstep limits (sot_walking).
sot_test(decision_step_sequence_test SOURCES step_sequence_test.cc LIBS Sot::sot_decision Sot::sot_graph sot_walking)
