// Replays the fuzz corpus, and inputs too large for the fuzzer, through the fuzz target with the
// regular compiler, so that every build checks what the fuzzer checks.
#include "interpreter_fuzz.hh"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

void feed(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

TEST(ScriptFuzzCorpus, EveryCorpusFileRunsWithoutBreakingAnInvariant) {
  const char* source = std::getenv("SOT_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "run through ctest";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(source) / "tests/fuzz/corpus")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    SCOPED_TRACE(entry.path().string());
    feed(text.str());
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(ScriptFuzzCorpus, LargeInputs) {
  feed(std::string(1 << 20, 'x'));
  feed("set all.vectorIn [3](" + std::string(1 << 20, '7') + ")");
  feed("get " + std::string(1 << 20, '.'));
  std::string lines;
  for (int i = 0; i < 20000; ++i) lines += "set all.vectorIn [2](" + std::to_string(i) + ",-0)\nget all.vectorOut\n";
  feed(lines);
}

}  // namespace
