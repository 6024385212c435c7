// Malformed input of every kind gives a clear, positioned, bounded error and changes nothing.
#include "script_fixture.hh"

#include <chrono>
#include <random>

namespace sot::script::test {
namespace {

class MalformedInputTest : public ScriptTest {
 protected:
  void SetUp() override { run("loadPlugin sot-test-entities\nnew AllTypes all\nset all.vectorIn [1](1)"); }

  void expectClearError(const std::string& text, const std::string& expected = "") {
    SCOPED_TRACE(text.substr(0, 80));
    const std::string before = graphState();
    const std::string error = failure(text);
    EXPECT_EQ(error.rfind("test.sot:", 0), 0u) << error.substr(0, 200);
    EXPECT_LT(error.size(), 2500u);
    for (char c : error) {
      EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "control byte in: " << error.substr(0, 200);
    }
    if (!expected.empty()) {
      EXPECT_NE(error.find(expected), std::string::npos) << error.substr(0, 300);
    }
    EXPECT_EQ(graphState(), before);
  }
};

TEST_F(MalformedInputTest, UnbalancedBrackets) {
  expectClearError("set all.vectorIn [3](1,2,3", "expected ')'");
  expectClearError("set all.vectorIn [3(1,2,3)", "expected ']'");
  expectClearError("set all.vectorIn 3](1,2,3)", "expected '['");
  expectClearError("set all.vectorIn [3](1,2,3))", "unexpected text after the vector");
  expectClearError("set all.matrixIn [2,2]((1,2),(3,4)", "expected ')'");
  expectClearError("set all.matrixIn [2,2]((1,2,(3,4))", "");
  expectClearError("set all.matrixIn [2,2](1,2),(3,4))", "expected '('");
  expectClearError("set all.vectorIn [](", "expected a number");
}

TEST_F(MalformedInputTest, WrongCounts) {
  expectClearError("set all.vectorIn [3](1,2)", "expected 3 numbers, got 2");
  expectClearError("set all.vectorIn [1](1,2)", "more than the 1 numbers announced");
  expectClearError("set all.vectorIn [2]()", "expected 2 numbers, got 0");
  expectClearError("set all.matrixIn [2,2]((1,2),(3))", "row 2 has 1 numbers, expected 2");
  expectClearError("set all.matrixIn [2,2]((1,2),(3,4),(5,6))", "more than the 2 rows announced");
  expectClearError("set all.vectorIn [-1]()", "expected a size");
  expectClearError("set all.vectorIn [1.5](1)", "expected a size");
}

TEST_F(MalformedInputTest, HugeAndNotANumber) {
  expectClearError("set all.doubleIn 1e400", "not a finite number");
  expectClearError("set all.doubleIn nan", "not a finite number");
  expectClearError("set all.doubleIn -inf", "not a finite number");
  expectClearError("set all.vectorIn [2](NaN,1)", "not a finite number");
  expectClearError("set all.vectorIn [1](" + std::string(400, '9') + ")", "not a finite number");
  expectClearError("set all.vectorIn [99999999999](1)", "at most 1000000");
  expectClearError("set all.matrixIn [1000000,1000000]((1))", "more than 1000000 entries");
  expectClearError("set all.intIn 99999999999999999999999", "bad int literal");
  expectClearError("all.scale 1e999", "out of the range of a double");
  expectClearError("compute all.doubleOut 99999999999999999999999", "T must be a tick");
  expectClearError("engine.tick -5", "N must be in");
}

TEST_F(MalformedInputTest, BinaryJunk) {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 200; ++round) {
    std::string junk(1 + round % 60, '\0');
    for (char& c : junk) c = static_cast<char>(byte(random));
    for (char& c : junk) {
      if (c == '\n' || c == '#') c = 'x';  // one line, not a comment
    }
    if (junk.find_first_not_of(" \t\r\v\f") == std::string::npos) continue;
    expectClearError(junk);
    expectClearError("set all.vectorIn " + junk);
    expectClearError("get all." + junk);
  }
  expectClearError(std::string("new AllTypes \0\x01\x02", 16), "invalid entity name '\\x00\\x01\\x02");
}

TEST_F(MalformedInputTest, OneMegabyteLines) {
  const std::string mega(1 << 20, 'a');
  expectClearError(mega, "unknown command 'aaaa");
  expectClearError("get " + mega + ".x", "unknown entity");
  expectClearError("get all." + mega, "unknown signal");
  expectClearError("all." + mega, "unknown command");
  expectClearError("new " + mega + " x", "unknown entity class");
  expectClearError("new AllTypes " + mega, "invalid entity name");
  expectClearError("set all.vectorIn [3](" + std::string(1 << 20, '1') + ")", "not a finite number");
  expectClearError("set all.ref " + mega, "bad entity reference");
  expectClearError("set all.flagsIn " + std::string(1 << 20, '1'), "at most 64 bits");
  expectClearError("run " + mega, "cannot run");
  expectClearError("all.scale " + mega, "expected a number");
  std::string vector = "set all.vectorIn [100000](";
  for (int i = 0; i < 100000; ++i) vector += (i ? "," : "") + std::to_string(i);
  run(vector + ")");
  EXPECT_EQ(valueOf<graph::Vector>("all.vectorIn"), graph::Vector::LinSpaced(100000, 0, 99999));
}

TEST_F(MalformedInputTest, EmptyScriptsRunAndDoNothing) {
  TemporaryFolder folder;
  const std::string before = graphState();
  EXPECT_EQ(interpreter.runFile(folder.write("empty.sot", "")), "");
  EXPECT_EQ(interpreter.runText("", "test.sot"), "");
  EXPECT_EQ(interpreter.runText("\n\n# only a comment\n", "test.sot"), "");
  EXPECT_EQ(graphState(), before);
}

TEST_F(MalformedInputTest, AScriptThatRunsItself) {
  TemporaryFolder folder;
  const std::string self = folder.write("self.sot", "run self.sot\n");
  const std::string before = graphState();
  EXPECT_NE(failure("run " + self).find("recursive inclusion"), std::string::npos);
  EXPECT_EQ(graphState(), before);
}

// Each level runs the next twice: 2^40 lines from a few bytes, were the lines not counted.
TEST_F(MalformedInputTest, AChainOfIncludesThatMultipliesItselfIsStopped) {
  TemporaryFolder folder;
  for (int level = 0; level < 40; ++level) {
    const std::string next = "level" + std::to_string(level + 1) + ".sot";
    folder.write("level" + std::to_string(level) + ".sot", "run " + next + "\nrun " + next + "\n");
  }
  folder.write("level40.sot", "engine.time\n");
  const auto started = std::chrono::steady_clock::now();
  const std::string message = failure("run " + (folder.path() / "level0.sot").string());
  EXPECT_NE(message.find("more than 20000 script lines in one command (includes counted): split it"), std::string::npos)
      << message;
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
  // The count is per command: the next one starts from zero.
  EXPECT_EQ(run("new VectorSource after\ndestroy after"), "");
}

}  // namespace
}  // namespace sot::script::test
