# The fuzz targets proper are built with clang by scripts/fuzz; these replay their corpora with the
# regular build.
sot_test(script_fuzz_corpus_test
  SOURCES corpus_replay_test.cc interpreter_fuzz.cc ${PROJECT_SOURCE_DIR}/tests/unit/graph/test_entities.cc
  LIBS Sot::sot_script)
sot_test(servant_fuzz_corpus_test
  SOURCES servant_corpus_replay_test.cc servant_fuzz.cc ${PROJECT_SOURCE_DIR}/tests/unit/graph/test_entities.cc
  LIBS Sot::sot_coshell INCLUDES ${PROJECT_SOURCE_DIR}/server/coshell/src)
