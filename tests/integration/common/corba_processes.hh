// Real processes for integration tests: an omniNames on a free loopback port, and child
// processes (servers, clients) whose output is captured. Each object kills only the process it
// started, when it goes out of scope.
//
//   sot::testing::NamingService naming;                  // omniNames, answering
//   sot::testing::ChildProcess server({sot::testing::binary("bin/sot-server"), "--naming", naming.hostPort()});
//   ASSERT_TRUE(server.waitForOutput("serving", std::chrono::seconds(10))) << server.output();
//   naming.restart();                                    // a new, empty omniNames on the same port
#pragma once

#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sot::testing {

// A path in the build tree ("bin/sot-server"), from SOT_BINARY_DIR that ctest sets.
inline std::string binary(const std::string& relative) {
  const char* dir = std::getenv("SOT_BINARY_DIR");
  if (!dir) throw std::runtime_error("SOT_BINARY_DIR is not set (run the test through ctest)");
  return std::string(dir) + "/" + relative;
}

// A temporary directory removed with everything in it.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sot-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline sockaddr_in loopbackAddress(int port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  return address;
}

// A loopback port nobody listens on at the time of the call, below the kernel's ephemeral range:
// the ORBs of other tests running in parallel bind their endpoints in that range, and one of them
// could take a port between this call and the moment our server binds it.
inline int freeLoopbackPort() {
  int ephemeralLow = 32768, ephemeralHigh = 60999;
  std::ifstream("/proc/sys/net/ipv4/ip_local_port_range") >> ephemeralLow >> ephemeralHigh;
  std::random_device seed;
  std::mt19937 random(seed());
  // Below the range when there is room for it there, else above it.
  std::uniform_int_distribution<int> candidates =
      ephemeralLow > 4096 ? std::uniform_int_distribution<int>(std::max(1024, ephemeralLow - 12000), ephemeralLow - 1)
                          : std::uniform_int_distribution<int>(ephemeralHigh + 1, 65535);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int port = candidates(random);
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    const sockaddr_in address = loopbackAddress(port);
    const bool free = bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
    close(fd);
    if (free) return port;
  }
  throw std::runtime_error("cannot find a free loopback port");
}

// Whether process `pid` holds a socket listening on loopback `port`: a connection that succeeds
// proves only that somebody listens there.
inline bool listensOn(pid_t pid, int port) {
  char localAddress[32];
  std::snprintf(localAddress, sizeof localAddress, "0100007F:%04X", port);
  std::vector<std::string> listeningInodes;
  std::ifstream table("/proc/net/tcp");
  std::string line;
  std::getline(table, line);  // the header
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
    if (local == localAddress && state == "0A") listeningInodes.push_back("socket:[" + inode + "]");
  }
  const std::string descriptors = "/proc/" + std::to_string(pid) + "/fd";
  DIR* directory = opendir(descriptors.c_str());
  if (!directory) return false;
  bool found = false;
  while (dirent* entry = readdir(directory)) {
    char target[64];
    const ssize_t length = readlink((descriptors + "/" + entry->d_name).c_str(), target, sizeof target - 1);
    if (length <= 0) continue;
    target[length] = '\0';
    for (const std::string& inode : listeningInodes) found = found || inode == target;
  }
  closedir(directory);
  return found;
}

// Where a child's standard error goes: into its output log, in the order a user would see them, or
// into a log of its own for tests that tell errors from output.
enum class StandardError { WithOutput, Separate };

// A child process with its standard output and error captured in files.
class ChildProcess {
 public:
  // `standardInput`: a file the child reads as its standard input.
  explicit ChildProcess(std::vector<std::string> argv, std::vector<std::string> extraEnvironment = {},
                        const std::string& standardInput = "/dev/null",
                        StandardError standardError = StandardError::WithOutput)
      : argv_(std::move(argv)) {
    logPath_ = (log_.path() / "output.log").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (standardError == StandardError::Separate) {
      errorLogPath_ = (log_.path() / "errors.log").string();
      posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errorLogPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                       0644);
    } else {
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, standardInput.c_str(), O_RDONLY, 0);
    std::vector<char*> args;
    for (std::string& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    std::vector<std::string> environment;
    for (char** e = environ; *e; ++e) environment.emplace_back(*e);
    for (const std::string& e : extraEnvironment) environment.push_back(e);
    std::vector<char*> env;
    for (std::string& e : environment) env.push_back(e.data());
    env.push_back(nullptr);
    // A test process may block signals in its threads; the child must start with none blocked.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
    const int error = posix_spawn(&pid_, args[0], &actions, &attributes, args.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (error != 0) throw std::runtime_error("cannot start " + argv_[0] + ": " + std::to_string(error));
  }
  ~ChildProcess() {
    if (running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
    }
    return !exited_;
  }
  void sendSignal(int signal) {
    if (running()) kill(pid_, signal);
  }
  // The exit code (or 128 + the signal that ended it), or -1 if it still runs after `timeout`.
  int wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() >= deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  }
  // What it wrote on its standard output (and error, unless StandardError::Separate).
  std::string output() const { return read(logPath_); }
  // What it wrote on its standard error with StandardError::Separate; empty otherwise.
  std::string errors() const { return errorLogPath_.empty() ? std::string() : read(errorLogPath_); }
  // Waits until the text appears in its output or errors; false if it exits or the time passes first.
  bool waitForOutput(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto written = [&] { return (output() + errors()).find(text) != std::string::npos; };
    while (!written()) {
      if (std::chrono::steady_clock::now() >= deadline || !running()) return written();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

 private:
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::vector<std::string> argv_;
  TemporaryDirectory log_;
  std::string logPath_, errorLogPath_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

// omniNames on a free loopback port, with its data in a temporary directory; answering once
// constructed. Should another process take the port first, omniNames cannot bind it: it starts
// again on another port.
class NamingService {
 public:
  NamingService() {
    std::string failures;
    for (int attempt = 0; attempt < 5; ++attempt) {
      port_ = freeLoopbackPort();
      if (start(failures)) return;
    }
    throw std::runtime_error(failures);
  }
  int port() const { return port_; }
  std::string hostPort() const { return "127.0.0.1:" + std::to_string(port_); }
  std::string corbaname() const { return "corbaname::" + hostPort(); }
  ChildProcess& process() { return *process_; }

  // Kills omniNames (SIGKILL: it unbinds nothing) and, `away` later, starts a new one on the same
  // port with an empty data directory, so with no name bound; answering once it returns. Throws if
  // the port was taken meanwhile.
  void restart(std::chrono::milliseconds away = std::chrono::milliseconds(0)) {
    process_.reset();
    std::this_thread::sleep_for(away);
    std::string failure;
    if (!start(failure)) throw std::runtime_error(failure);
  }

 private:
  // On port_, from an empty data directory; false (and why in `failures`) if it does not listen.
  bool start(std::string& failures) {
    for (const auto& file : std::filesystem::directory_iterator(data_.path())) std::filesystem::remove_all(file);
    const std::string port = std::to_string(port_);
    process_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        "/usr/bin/omniNames", "-start", port, "-always", "-datadir", data_.path().string(), "-errlog",
        (data_.path() / "errors.log").string(), "-ORBendPoint", "giop:tcp:127.0.0.1:" + port});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (process_->running() && !listensOn(process_->pid(), port_) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (process_->running() && listensOn(process_->pid(), port_)) return true;
    failures += "omniNames did not start on port " + port + ": " + process_->output() + "\n";
    process_.reset();
    return false;
  }

  TemporaryDirectory data_;
  int port_ = 0;
  std::unique_ptr<ChildProcess> process_;
};

}  // namespace sot::testing
