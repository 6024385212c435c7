// A sot-server child process with the test entities, registered under its own name in one
// omniNames shared by the tests of a binary (the ORB of a process knows one naming service).
#pragma once

#include "../common/corba_processes.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

namespace sot::testing {

inline NamingService& sharedNamingService() {
  static NamingService naming;
  return naming;
}

inline client::ClientOptions clientOptions(const std::string& name,
                                           std::chrono::milliseconds reconnect = std::chrono::seconds(5)) {
  const coshell::OrbArguments args =
      coshell::splitOrbArguments({"test", "--naming", sharedNamingService().hostPort()}, coshell::OrbRole::Client);
  return client::ClientOptions{.orbArguments = args.orb,
                               .namingService = args.namingService,
                               .namePath = coshell::parseNamePath(name),
                               .ior = {},
                               .reconnectTimeout = reconnect};
}

class SotServerProcess {
 public:
  explicit SotServerProcess(const std::string& name, std::vector<std::string> extra = {})
      : process_(arguments(name, std::move(extra))) {
    if (!process_.waitForOutput("sot-server: serving", std::chrono::seconds(20))) {
      throw std::runtime_error("sot-server did not start:\n" + process_.output());
    }
  }
  ChildProcess& process() { return process_; }

 private:
  static std::vector<std::string> arguments(const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{
        binary("bin/sot-server"), "--naming", sharedNamingService().hostPort(), "--name", name, "--plugin",
        "sot-test-entities"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  ChildProcess process_;
};

// "key value" lines of `loop.stats`.
inline double statistic(const std::string& stats, const std::string& key) {
  std::istringstream in(stats);
  for (std::string k, v; in >> k >> v;) {
    if (k == key) return std::stod(v == "yes" ? "1" : v == "no" ? "0" : v);
  }
  throw std::runtime_error("no '" + key + "' in:\n" + stats);
}

}  // namespace sot::testing
