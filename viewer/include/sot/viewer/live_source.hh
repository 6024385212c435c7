// The running system seen from outside, as an observer: the simulated robot read from the
// DynamicsSimulator (its state, the truth), the watched vector signals read with the coshell's
// readVector (answered from the tick's copies, so the control loop never waits), the stack
// (`sot.display`), the graph (`pool.graph`, drawn by Graphviz) and the decision server's state,
// each once a second. It never sends a command that changes anything: the signals a page names are
// only ever read with readVector. What is unreachable is said in the status message and retried
// every second.
#pragma once

#include <sot/viewer/source.hh>

#include <memory>
#include <string>
#include <vector>

namespace sot::viewer {

struct LiveOptions {
  std::vector<std::string> orbArguments;  // for ORB_init
  std::string namingService;              // for messages
  std::string simulatorName = "sot/DynamicsSimulator";
  std::string coshellName = "sot/coshell-observer";  // reads only: the server refuses any change
  std::string decisionName = "sot/decision";
  double rate = 50;  // frames per second
  std::vector<std::string> signals{"dyn.com", "pg.zmpref", "pg.footprints"};
};

class LiveSource final : public Source {
 public:
  // At most this many signals are watched at once.
  static constexpr std::size_t kMaxWatched = 16;

  explicit LiveSource(LiveOptions options);
  ~LiveSource() override;
  void run(std::stop_token stop, WebServer& server) override;
  void handle(const ClientMessage& message, const WebServer::Reply& reply) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::viewer
