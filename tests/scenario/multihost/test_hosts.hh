// Three test hosts on this machine, each a network namespace of its own with one Ethernet link to
// a switch (a bridge in a fourth namespace), on a subnet of the test's own: the robot host
// 10.213.0.1, the planning host 10.213.0.2, the operator host 10.213.0.3. Nothing is routed out of
// them and their loopbacks are their own: a process on one host reaches another only over the
// link. The namespaces go (and their links with them) when the object does; the processes started
// in them must be gone first.
#pragma once

#include "../../integration/common/corba_processes.hh"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sot::testing {

// Whether the process (in whatever namespace it runs) has a socket listening on `port`.
inline bool listening(pid_t pid, int port) {
  std::ifstream table("/proc/" + std::to_string(pid) + "/net/tcp");
  char wanted[8];
  std::snprintf(wanted, sizeof wanted, ":%04X", port);
  std::string line;
  std::getline(table, line);
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state;
    fields >> slot >> local >> remote >> state;
    if (state == "0A" && local.size() > 5 && local.substr(local.size() - 5) == wanted) return true;
  }
  return false;
}

class TestHosts {
 public:
  enum Host { kRobot, kPlanning, kOperator };

  // Fills `why` and stays empty (available() false) when namespaces cannot be made here.
  TestHosts() {
    const std::string tag = std::to_string(::getpid() % 100000);
    switch_ = "sotsw" + tag;
    for (int h = 0; h < 3; ++h) hosts_[h] = std::string("sot") + "rpo"[h] + tag;
    if (!run({"netns", "add", switch_})) {
      why_ = "cannot create network namespaces here (ip netns add needs root): " + lastError_;
      return;
    }
    created_.push_back(switch_);
    ok_ = run({"-n", switch_, "link", "add", "br0", "type", "bridge"}) &&
          run({"-n", switch_, "link", "set", "br0", "up"});
    for (int h = 0; ok_ && h < 3; ++h) {
      const std::string port = std::string("p") + "rpo"[h];
      ok_ = run({"netns", "add", hosts_[h]}) && (created_.push_back(hosts_[h]), true) &&
            run({"-n", hosts_[h], "link", "set", "lo", "up"}) &&
            run({"link", "add", "eth0", "netns", hosts_[h], "type", "veth", "peer", "name", port, "netns", switch_}) &&
            run({"-n", hosts_[h], "addr", "add", address(Host(h)) + "/24", "dev", "eth0"}) &&
            run({"-n", hosts_[h], "link", "set", "eth0", "up"}) &&
            run({"-n", switch_, "link", "set", port, "master", "br0"}) &&
            run({"-n", switch_, "link", "set", port, "up"});
    }
    if (!ok_) why_ = "setting up the test hosts failed: " + lastError_;
  }
  ~TestHosts() {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) run({"netns", "del", *it});
  }
  TestHosts(const TestHosts&) = delete;
  TestHosts& operator=(const TestHosts&) = delete;

  bool available() const { return ok_; }
  const std::string& why() const { return why_; }
  // What the last command that failed said.
  const std::string& lastError() const { return lastError_; }
  static std::string address(Host host) { return "10.213.0." + std::to_string(host + 1); }

  // The command line that runs `argv` on `host`.
  std::vector<std::string> on(Host host, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {ipPath(), "netns", "exec", hosts_[host]});
    return argv;
  }
  // The host's link to the switch down or up again (a cut cable).
  bool setLink(Host host, bool up) {
    return run({"-n", switch_, "link", "set", std::string("p") + "rpo"[host], up ? "up" : "down"});
  }
  // netem on the host's side of its link: delay and loss; false where the kernel has no netem.
  bool impair(Host host, const std::string& delay, const std::string& loss) {
    return runTool("tc",
                   {"-n", hosts_[host], "qdisc", "add", "dev", "eth0", "root", "netem", "delay", delay, "loss", loss});
  }

 private:
  static std::string ipPath() {
    for (const char* path : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
      if (std::filesystem::exists(path)) return path;
    return "ip";
  }
  bool run(std::vector<std::string> args) {
    args.insert(args.begin(), ipPath());
    return spawnAndWait(args);
  }
  bool runTool(const std::string& tool, std::vector<std::string> args) {
    for (const std::string dir : {"/usr/sbin/", "/sbin/", "/usr/bin/", "/bin/"}) {
      if (std::filesystem::exists(dir + tool)) {
        args.insert(args.begin(), dir + tool);
        return spawnAndWait(args);
      }
    }
    lastError_ = tool + " not found";
    return false;
  }
  bool spawnAndWait(const std::vector<std::string>& args) {
    ChildProcess command(args);
    const int status = command.wait(std::chrono::seconds(20));
    if (status != 0) {
      lastError_ = args[1] + " " + (args.size() > 2 ? args[2] : "") + ": " + command.output();
      return false;
    }
    return true;
  }

  std::string switch_;
  std::array<std::string, 3> hosts_;
  std::vector<std::string> created_;
  bool ok_ = false;
  std::string why_, lastError_;
};

}  // namespace sot::testing
