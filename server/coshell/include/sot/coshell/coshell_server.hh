// The coshell: the SOT_Server_Command servants over an engine, registered in the naming service:
// one for operators (sot/coshell), one for observers (sot/coshell-observer, read only).
//
// A host process (sot-server, the robot controller) owns one:
//
//   CoshellServer coshell(engine, interpreter, {.orbArguments = args.orb, .wake = [&] { loop.wake(); }});
//   coshell.start();   // the entity `coshell` exists, the name is bound, calls are served
//   ...
//   coshell.stop();    // the name is unbound and calls in progress have returned
//
// Every call reaches the graph through Engine::post, so it is applied between two ticks.
#pragma once

#include <sot/script/interpreter.hh>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sot::coshell {

struct CoshellServerOptions {
  // For ORB_init (see splitOrbArguments); the process's ORB is shared if it already exists.
  std::vector<std::string> orbArguments;
  // Where the naming service is, for messages.
  std::string namingService = "the configured NameService";
  // Where the operator servant is bound; empty: not registered (reach it through ior()).
  std::vector<std::string> namePath{"sot", "coshell"};
  // Where the observer servant is bound: a client there reads (readVector, get, help, lists,
  // display) and changes nothing. Empty: no observer servant.
  std::vector<std::string> observerNamePath{"sot", "coshell-observer"};
  // If not empty, the operator servant answers only calls that come through this Unix socket
  // (the ORB must listen on giop:unix:PATH, see operatorSocketArguments): its file permissions
  // decide who may command the robot. Observers are served on every endpoint.
  std::string operatorSocket{};
  // Called after each job is posted, so that the loop owning the engine runs it without waiting
  // for its next tick (TickLoop::wake). May be empty when the loop polls.
  std::function<void()> wake;
  // The entity holding the client-created signals.
  std::string entityName = "coshell";
};

class CoshellServer {
 public:
  CoshellServer(graph::Engine& engine, script::Interpreter& interpreter, CoshellServerOptions options);
  ~CoshellServer();
  CoshellServer(const CoshellServer&) = delete;
  CoshellServer& operator=(const CoshellServer&) = delete;

  // Creates the coshell entity if the pool has none, activates the servant and binds its name.
  // Throws CorbaError (naming service unreachable, ...) and leaves nothing started.
  void start();
  // Unbinds the name (if it is still ours), then waits for the calls in progress. The loop that
  // owns the engine must still run until this returns.
  void stop();
  bool running() const;

  // The servants' references as text ("IOR:..."), for clients that do not use the naming service.
  std::string ior() const;
  std::string observerIor() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::coshell
