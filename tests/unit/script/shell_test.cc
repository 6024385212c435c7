// sot-shell as a user runs it: the built binary with files, -c lines and pipes.
#include "script_fixture.hh"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sot::script::test {
namespace {

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

class ShellTest : public ::testing::Test {
 protected:
  // Runs `sot-shell ARGS` with `input` piped into it.
  Outcome shell(const std::string& args, const std::string& input = "") {
    const char* binaryDir = std::getenv("SOT_BINARY_DIR");
    if (!binaryDir) throw graph::GraphError("SOT_BINARY_DIR is not set (run the test through ctest)");
    const std::string binary = std::string(binaryDir) + "/bin/sot-shell";
    const std::string in = folder.write("stdin.txt", input);
    const std::string out = (folder.path() / "stdout.txt").string();
    const std::string err = (folder.path() / "stderr.txt").string();
    const std::string command = "cd '" + folder.path().string() + "' && cat '" + in + "' | '" + binary + "' " + args +
                                " > '" + out + "' 2> '" + err + "'";
    const int raw = std::system(command.c_str());
    Outcome outcome;
    outcome.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    outcome.out = contents(out);
    outcome.err = contents(err);
    return outcome;
  }
  static std::string contents(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }
  TemporaryFolder folder;
};

TEST_F(ShellTest, PipedScriptRunsAndPrints) {
  const Outcome o = shell("", "loadPlugin sot-test-entities\nnew VectorSource v\nset v.value [2](1, 2)\nget v.out\n");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "[2](1,2)\n");
  EXPECT_EQ(o.err, "");
}

TEST_F(ShellTest, PipedScriptStopsAtTheFirstError) {
  const Outcome o = shell("", "loadPlugin sot-test-entities\nnew VectorSource v\nget v.ot\nget engine.nothing\n");
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.out, "");
  EXPECT_EQ(o.err, "<stdin>:3: unknown signal 'ot' of entity 'v' (VectorSource) — did you mean 'out'?\n");
}

TEST_F(ShellTest, CommandLinesRunInOrderWithFiles) {
  folder.write("make.sot", "new VectorSource v\nset v.value [1](3)\n");
  const Outcome o =
      shell("-c 'loadPlugin sot-test-entities' make.sot -c 'get v.out' -c 'engine.tick 4' -c engine.time");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "[1](3)\n4\n");
}

TEST_F(ShellTest, AFailingCommandLineGivesItsPositionAndStatus) {
  const Outcome o = shell("-c 'pool.list' -c 'nonsense here' -c 'pool.list'");
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.out, "engine (Engine)\npool (Pool)\n");
  EXPECT_EQ(o.err.rfind("-c:2: unknown command 'nonsense'", 0), 0u) << o.err;
}

TEST_F(ShellTest, AFailingFileGivesTheIncludeChain) {
  folder.write("inner.sot", "\nget pool.x\n");
  folder.write("outer.sot", "run inner.sot\n");
  const Outcome o = shell("outer.sot");
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.err, "in outer.sot:1 (run)\ninner.sot:2: unknown signal 'x' of entity 'pool' (Pool)\n");
  const Outcome missing = shell("missing.sot");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "missing.sot: cannot run 'missing.sot': no such file\n");
}

TEST_F(ShellTest, DashReadsStandardInputAmongOtherArguments) {
  const Outcome o = shell("-c 'engine.tick 2' - -c engine.time", "engine.time\nengine.tick\n");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "2\n3\n");
}

TEST_F(ShellTest, HelpAndBadOptions) {
  const Outcome help = shell("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Usage: sot-shell"), std::string::npos);
  EXPECT_NE(help.out.find("--command"), std::string::npos);
  const Outcome bad = shell("--no-such-option");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("unrecognised option"), std::string::npos) << bad.err;
}

TEST_F(ShellTest, JunkOnStandardInputIsAnErrorNotACrash) {
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 131 + 7) % 256);
  const Outcome o = shell("", junk);
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.err.rfind("<stdin>:1: ", 0), 0u) << o.err.substr(0, 200);
}

}  // namespace
}  // namespace sot::script::test
