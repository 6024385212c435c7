// A client of the coshell (SOT_Server_Command), found through the naming service.
//
//   auto args = coshell::splitOrbArguments(argc, argv, coshell::OrbRole::Client);
//   client::CoshellClient shell({.orbArguments = args.orb, .namingService = args.namingService});
//   std::cout << shell.runAndRead("pool.list");
//
// A call that finds the server gone (TRANSIENT, COMM_FAILURE, OBJECT_NOT_EXIST: restarted, or not
// yet up) resolves the name again, from the naming service's root each time, and retries until
// reconnectTimeout; so does a call that finds the name unbound or the naming service away (it may
// be restarting: the servers bind their names again within 0.5 s, see NameKeeper). A command
// (run, runAndRead) that the server may have received before it died is not sent twice: that call
// throws ConnectionError and the next one reconnects. Signal reads, writes and creations are
// repeated, since repeating them changes nothing. A client holding a server that still answers
// does not notice a restart of the naming service.
// One instance serves one thread at a time.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sot::client {

// The server ran the command and it failed; what() is the server's message.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The server could not be reached; what() says where it was looked for.
class ConnectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ClientOptions {
  std::vector<std::string> orbArguments;                     // for ORB_init (splitOrbArguments)
  std::string namingService = "the configured NameService";  // for messages
  std::vector<std::string> namePath{"sot", "coshell"};
  std::string ior;  // when not empty, the server's reference, used instead of the naming service
  std::chrono::milliseconds reconnectTimeout{2000};
};

class CoshellClient {
 public:
  explicit CoshellClient(ClientOptions options);
  ~CoshellClient();
  CoshellClient(const CoshellClient&) = delete;
  CoshellClient& operator=(const CoshellClient&) = delete;

  // Resolves the server now rather than at the first call; throws ConnectionError.
  void connect();

  // Returns once the server has the command; its failure, if any, is only logged by the server.
  void run(std::string_view command);
  // The command's output; throws CommandError when it fails.
  std::string runAndRead(std::string_view command);
  std::vector<double> readVector(std::string_view signalName);
  int createOutputVectorSignal(std::string_view signalName);
  int createInputVectorSignal(std::string_view signalName);
  std::vector<double> readInputVectorSignal(int rank);
  void writeOutputVectorSignal(int rank, std::span<const double> value);

  // "sot/coshell in the naming service at corbaname::127.0.0.1:2809"
  std::string target() const;
  // How many times the name was resolved again after the server went away.
  int reconnections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::client
