# The fuzz target proper is built with clang by scripts/fuzz; this replays its corpus with the
# regular build.
sot_test(script_fuzz_corpus_test
  SOURCES corpus_replay_test.cc interpreter_fuzz.cc ${PROJECT_SOURCE_DIR}/tests/unit/graph/test_entities.cc
  LIBS Sot::sot_script)
