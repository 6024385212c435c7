// Where the viewer's frames come from: the running system (LiveSource) or a recorded run
// (ReplaySource). A source publishes to the web server from a thread of its own and answers the
// pages' messages.
#pragma once

#include <sot/viewer/web_server.hh>

#include <stop_token>

namespace sot::viewer {

class Source {
 public:
  virtual ~Source() = default;
  // Publishes frames and messages to `server` until `stop` is requested.
  virtual void run(std::stop_token stop, WebServer& server) = 0;
  // A page's message, on the web server's thread: quick, never waiting on the network.
  virtual void handle(const ClientMessage& message, const WebServer::Reply& reply) = 0;
};

// "dyn.com": an entity and a signal, both names of letters, digits and '_' (never a command).
bool isSignalName(std::string_view name);

}  // namespace sot::viewer
