// sot-shell on a terminal: a pseudo-terminal types lines with tabs, as a user would.
#include "script_fixture.hh"

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <poll.h>
#include <sstream>
#include <thread>

namespace sot::script::test {
namespace {

class TerminalSession {
 public:
  explicit TerminalSession(const std::string& home) {
    const char* binaryDir = std::getenv("SOT_BINARY_DIR");
    if (!binaryDir) throw graph::GraphError("SOT_BINARY_DIR is not set (run the test through ctest)");
    const std::string binary = std::string(binaryDir) + "/bin/sot-shell";
    pid_ = forkpty(&terminal_, nullptr, nullptr, nullptr);
    if (pid_ < 0) throw graph::GraphError("forkpty failed");
    if (pid_ == 0) {
      setenv("HOME", home.c_str(), 1);
      setenv("TERM", "dumb", 1);
      execl(binary.c_str(), "sot-shell", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~TerminalSession() {
    if (pid_ > 0 && !finished_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (terminal_ >= 0) close(terminal_);
  }

  // Types `keys`, then collects what the terminal shows until `until` appears (or 10 s pass).
  std::string type(const std::string& keys, const std::string& until) {
    if (write(terminal_, keys.data(), keys.size()) != static_cast<ssize_t>(keys.size())) return "";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    std::string shown;
    while (shown.find(until) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      pollfd ready{terminal_, POLLIN, 0};
      if (poll(&ready, 1, 100) <= 0) continue;
      char buffer[4096];
      const ssize_t n = read(terminal_, buffer, sizeof buffer);
      if (n <= 0) break;
      shown.append(buffer, static_cast<std::size_t>(n));
    }
    return shown;
  }

  int exitStatus() {
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) return -1;
      char buffer[4096];
      pollfd ready{terminal_, POLLIN, 0};
      if (poll(&ready, 1, 50) > 0 && read(terminal_, buffer, sizeof buffer) < 0 && errno != EINTR) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    finished_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  int terminal_ = -1;
  pid_t pid_ = -1;
  bool finished_ = false;
};

// After Enter, wait for the prompt at the start of a line: on a dumb terminal a completion
// redraws the whole line from "\r", prompt included, before the command has even run.
constexpr const char* kFreshPrompt = "\nsot> ";

std::string contents(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(ShellInteractiveTest, TabCompletesAndHistoryIsKept) {
  TemporaryFolder home;
  {
    TerminalSession session(home.path().string());
    EXPECT_NE(session.type("", "sot> ").find("sot> "), std::string::npos);
    // Ctrl-C drops the typed line (it reaches neither the interpreter nor the history).
    EXPECT_NE(session.type("destroy pool\x03", "sot> ").find("sot> "), std::string::npos);
    session.type("loadPl\tsot-test-ent\t\n", kFreshPrompt);
    session.type("new VectorSo\tv\n", kFreshPrompt);
    session.type("set v.va\t[1](4)\n", kFreshPrompt);
    EXPECT_NE(session.type("get v.o\t\n", kFreshPrompt).find("[1](4)"), std::string::npos);
    EXPECT_NE(session.type("get v.nothing\n", kFreshPrompt).find("unknown signal 'nothing'"), std::string::npos);
    EXPECT_NE(session.type("engine.tim\t\n", kFreshPrompt).find("sot> "), std::string::npos);
    session.type("\x04", "");
    EXPECT_EQ(session.exitStatus(), 1);  // one line failed
  }
  EXPECT_EQ(contents(home.path() / ".sot_shell_history"),
            "loadPlugin sot-test-entities \nnew VectorSource v\nset v.value [1](4)\nget v.out \nget v.nothing\n"
            "engine.time \n");
  // A new session starts from that history: previous-history (C-p) brings back the last line.
  TerminalSession again(home.path().string());
  again.type("", "sot> ");
  EXPECT_NE(again.type("\x10\n", kFreshPrompt).find("engine.time \r\n0\r\n"), std::string::npos);
  again.type("\x04", "");
  EXPECT_EQ(again.exitStatus(), 0);
}

}  // namespace
}  // namespace sot::script::test
