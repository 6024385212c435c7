// Replays the servant fuzzer's corpus, and inputs larger than the fuzzer makes, through its target
// with the regular compiler, so that every build checks what the fuzzer checks.
#include "servant_fuzz.hh"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

using sot::fuzz::ServantOperation;

void feed(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

std::string call(ServantOperation operation, const std::string& text) {
  std::string bytes{static_cast<char>(operation), static_cast<char>(text.size() & 0xff),
                    static_cast<char>(text.size() >> 8)};
  return bytes + text;
}

TEST(ServantFuzzCorpus, EveryCorpusFileRunsWithoutBreakingAnInvariant) {
  const char* source = std::getenv("SOT_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "run through ctest";
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(source) / "tests/fuzz/servant_corpus")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    SCOPED_TRACE(entry.path().string());
    feed(bytes.str());
    ++files;
  }
  EXPECT_GE(files, 8);
}

TEST(ServantFuzzCorpus, LargeInputs) {
  std::string probes;
  for (int i = 0; i < 200; ++i) {
    const std::string name = "s" + std::to_string(i);
    probes += call(ServantOperation::RunAndRead,
                   "new VectorSource " + name + "\nset " + name + ".value [1](" + std::to_string(i) + ")");
    probes += call(ServantOperation::ReadVector, name + ".out");
    probes += call(ServantOperation::Tick, "");
  }
  feed(probes);

  std::mt19937 random(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int input = 0; input < 500; ++input) {
    std::string bytes(512, '\0');
    for (char& b : bytes) b = static_cast<char>(byte(random));
    feed(bytes);
  }
}

}  // namespace
