// The coshell command-line client and its completion, against a real sot-server.
#include "sot_server_process.hh"

#include <sot/client/completer.hh>
#include <sot/client/coshell_client.hh>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace sot::testing {
namespace {

using client::CoshellClient;
using ::testing::ElementsAre;

class CoshellCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new SotServerProcess(kName); }
  static void TearDownTestSuite() {
    server_->process().sendSignal(SIGTERM);
    server_->process().wait(std::chrono::seconds(10));
    delete server_;
  }
  // Runs coshell with `args` and returns its exit status; its output is in `output`.
  int coshell(std::vector<std::string> args, const std::string& standardInput = "/dev/null") {
    std::vector<std::string> argv{binary("bin/coshell"), "--naming", sharedNamingService().hostPort(), "--name", kName};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess process(argv, {}, standardInput);
    const int status = process.wait(std::chrono::seconds(30));
    output = process.output();
    return status;
  }
  std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = (folder_.path() / name).string();
    std::ofstream(path) << text;
    return path;
  }
  bool exists(const std::string& entity) {
    CoshellClient client(clientOptions(kName));
    return client.runAndRead("pool.list").find(entity + " (") != std::string::npos;
  }

  static constexpr const char* kName = "cli/coshell";
  static SotServerProcess* server_;
  TemporaryDirectory folder_;
  std::string output;
};

SotServerProcess* CoshellCliTest::server_ = nullptr;

TEST_F(CoshellCliTest, CommandLinesRunInOrderAndPrintTheirOutput) {
  EXPECT_EQ(coshell({"-c", "new VectorSource cliSource", "-c", "set cliSource.value [2](1,2)", "-c",
                     "get cliSource.out", "-c", "engine.dt"}),
            0)
      << output;
  EXPECT_EQ(output, "[2](1,2)\n0.005\n");
}

TEST_F(CoshellCliTest, AFailingCommandStopsWithStatusOne) {
  EXPECT_EQ(coshell({"-c", "get nobody.out", "-c", "new VectorSource neverMade"}), 1) << output;
  EXPECT_NE(output.find("unknown entity 'nobody'"), std::string::npos) << output;
  EXPECT_FALSE(exists("neverMade"));
}

TEST_F(CoshellCliTest, ScriptFilesRunLineByLineAndErrorsNameTheLine) {
  const std::string good =
      writeFile("good.sot", "# a comment\n\nnew VectorSource fromFile\nset fromFile.value [1](4)\nget fromFile.out\n");
  EXPECT_EQ(coshell({good}), 0) << output;
  EXPECT_EQ(output, "[1](4)\n");
  const std::string bad = writeFile(
      "bad.sot", "new VectorSource beforeError\n\nplug beforeError.out nobody.in\nnew VectorSource afterError\n");
  EXPECT_EQ(coshell({bad}), 1) << output;
  EXPECT_NE(output.find(bad + ":3: "), std::string::npos) << output;
  EXPECT_TRUE(exists("beforeError"));
  EXPECT_FALSE(exists("afterError"));
}

TEST_F(CoshellCliTest, StandardInputIsAScript) {
  const std::string input = writeFile("input.sot", "new AllTypes fromStdin\nfromStdin.echo through standard input\n");
  EXPECT_EQ(coshell({}, input), 0) << output;
  EXPECT_EQ(output, "through standard input\n");
  const std::string more = writeFile("more.sot", "fromStdin.echo dash\n");
  EXPECT_EQ(coshell({"-"}, more), 0) << output;
  EXPECT_EQ(output, "dash\n");
  const std::string failing = writeFile("failing.sot", "fromStdin.echo one\nfromStdin.nothing\n");
  EXPECT_EQ(coshell({}, failing), 1) << output;
  EXPECT_NE(output.find("<stdin>:2: "), std::string::npos) << output;
}

TEST_F(CoshellCliTest, WatchPrintsVectorSignalsAsCsvRows) {
  ASSERT_EQ(coshell({"-c", "new VectorSource watched", "-c", "set watched.value [3](1.5,-2,1e-3)", "-c",
                     "new VectorSource flag", "-c", "set flag.value [1](1)", "--watch", "watched.out", "--watch",
                     "flag.out", "--every", "0.02", "--count", "4"}),
            0)
      << output;
  std::vector<std::string> lines;
  std::istringstream text(output);
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << output;
  EXPECT_EQ(lines[0], "time,watched.out_0,watched.out_1,watched.out_2,flag.out_0");
  double previous = -1;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    double time = 0;
    ASSERT_EQ(std::sscanf(lines[row].c_str(), "%lf,", &time), 1) << lines[row];
    EXPECT_GT(time, previous);
    previous = time;
    EXPECT_EQ(lines[row].substr(lines[row].find(',')), ",1.5,-2,0.001,1") << lines[row];
  }
  EXPECT_GE(previous, 0.06 - 0.005) << "3 periods of 0.02 s after the first row";

  EXPECT_EQ(coshell({"--watch", "watched.nothing", "--count", "1"}), 1);
  EXPECT_NE(output.find("--watch watched.nothing: "), std::string::npos) << output;
  EXPECT_EQ(coshell({"--watch", "watched.out", "--every", "0"}), 2);
  EXPECT_NE(output.find("--every"), std::string::npos) << output;
}

TEST_F(CoshellCliTest, AnUnreachableServerSaysWhereItLooked) {
  const std::string nowhere = "127.0.0.1:" + std::to_string(freeLoopbackPort());
  ChildProcess noNaming({binary("bin/coshell"), "--naming", nowhere, "--wait", "0.2", "-c", "pool.list"});
  EXPECT_EQ(noNaming.wait(std::chrono::seconds(20)), 3) << noNaming.output();
  EXPECT_NE(noNaming.output().find("corbaname::" + nowhere), std::string::npos) << noNaming.output();
  ChildProcess noName({binary("bin/coshell"), "--naming", sharedNamingService().hostPort(), "--name", "cli/nobody",
                       "--wait", "0.2", "-c", "pool.list"});
  EXPECT_EQ(noName.wait(std::chrono::seconds(20)), 3) << noName.output();
  EXPECT_NE(noName.output().find("cli/nobody"), std::string::npos) << noName.output();
  EXPECT_NE(noName.output().find(sharedNamingService().corbaname()), std::string::npos) << noName.output();
}

TEST_F(CoshellCliTest, HelpAndBadOptions) {
  EXPECT_EQ(coshell({"--help"}), 0);
  EXPECT_NE(output.find("Exit status"), std::string::npos) << output;
  EXPECT_NE(output.find("--naming"), std::string::npos) << output;
  EXPECT_EQ(coshell({"--no-such-option"}), 2) << output;
  EXPECT_EQ(coshell({"--naming", "no-port"}), 2) << output;
}

TEST_F(CoshellCliTest, CompletionAsksTheServerForNames) {
  CoshellClient client(clientOptions(kName));
  client.runAndRead("new VectorSource completeMe\nnew VectorSum completeSum");
  client::Completer completer(client);
  EXPECT_THAT(completer.complete("complete", false), ElementsAre("completeMe", "completeSum"));
  EXPECT_THAT(completer.complete("completeMe.o", false), ElementsAre("completeMe.out"));
  EXPECT_THAT(completer.complete("completeMe.comp", false), ElementsAre("completeMe.computations"));
  EXPECT_THAT(completer.complete("completeSum.", false),
              ElementsAre("completeSum.a", "completeSum.b", "completeSum.computations", "completeSum.help",
                          "completeSum.print", "completeSum.signals", "completeSum.sum"));
  const std::vector<std::string> first = completer.complete("lo", true);
  EXPECT_NE(std::find(first.begin(), first.end(), "loadPlugin"), first.end());
  EXPECT_NE(std::find(first.begin(), first.end(), "loop"), first.end());
  const std::vector<std::string> argument = completer.complete("lo", false);
  EXPECT_EQ(std::find(argument.begin(), argument.end(), "loadPlugin"), argument.end()) << "builtins only come first";
  EXPECT_TRUE(completer.complete("nobody.x", false).empty());
}

// The interactive prompt on a terminal: readline, completion from the server, history.
TEST_F(CoshellCliTest, InteractivePromptCompletesNamesAndKeepsHistory) {
  const std::string history = (folder_.path() / "history").string();
  int terminal = -1;
  const pid_t pid = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("COSHELL_HISTORY", history.c_str(), 1);
    setenv("TERM", "dumb", 1);
    const std::string program = binary("bin/coshell");
    const std::string naming = sharedNamingService().hostPort();
    execl(program.c_str(), program.c_str(), "--naming", naming.c_str(), "--name", kName, static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string screen;
  // Reads what the terminal shows until `text` appears after `from`, or 10 s pass.
  auto waitFor = [&](const std::string& text, std::size_t from) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (screen.find(text, from) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      pollfd readable{terminal, POLLIN, 0};
      if (poll(&readable, 1, 100) > 0) {
        char buffer[1024];
        const ssize_t n = read(terminal, buffer, sizeof buffer);
        if (n <= 0) break;
        screen.append(buffer, static_cast<std::size_t>(n));
      }
    }
    return screen.find(text, from) != std::string::npos;
  };
  auto type = [&](const std::string& keys) {
    ASSERT_EQ(write(terminal, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  };
  // Each line is typed at a prompt, as a person would: between lines the terminal is not raw.
  std::size_t mark = 0;
  auto atPrompt = [&](const std::string& keys) {
    ASSERT_TRUE(waitFor("sot> ", mark)) << screen;
    mark = screen.size();
    type(keys);
  };
  atPrompt("new VectorSource ptySource\n");
  atPrompt("set ptySource.value [1](3)\n");
  atPrompt("get ptySource.o\t\n");
  EXPECT_TRUE(waitFor("[1](3)", mark)) << "completion should have made 'get ptySource.out': " << screen;
  EXPECT_NE(screen.find("ptySource.out", mark), std::string::npos) << screen;
  atPrompt("get nobody.thing\n");
  EXPECT_TRUE(waitFor("error: unknown entity 'nobody'", mark)) << screen;
  atPrompt("\x04");
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "coshell did not leave at end of input: " << screen;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  close(terminal);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  std::ifstream saved(history);
  std::stringstream lines;
  lines << saved.rdbuf();
  EXPECT_NE(lines.str().find("new VectorSource ptySource"), std::string::npos) << lines.str();
  EXPECT_NE(lines.str().find("get ptySource.out"), std::string::npos) << lines.str();
}

TEST(CompletionParsers, ReadTheServersListings) {
  EXPECT_THAT(client::entityNamesOf("a (A)\nengine (Engine)\n"), ElementsAre("a", "engine"));
  EXPECT_THAT(client::signalNamesOf("in  value (vector): the vector\nout out (vector) <- x.y: value\n"),
              ElementsAre("value", "out"));
  EXPECT_THAT(client::commandNamesOf("VectorSource 'src':\n- help: list\n- scale FACTOR [TIMES]: multiply\n"),
              ElementsAre("help", "scale"));
}

}  // namespace
}  // namespace sot::testing
