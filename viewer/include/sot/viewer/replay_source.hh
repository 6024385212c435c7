// A recorded run played back with no simulator: the simulator's --log (trace.csv: waist, joints,
// force sensors, persons) and, if given, the tracer's signals.csv. Play, pause, speed (0.25 to 4)
// and seek come from the pages; every page sees the same replay.
#pragma once

#include <sot/viewer/source.hh>

#include <memory>
#include <string>
#include <vector>

namespace sot::viewer {

struct ReplayOptions {
  std::string trace;    // sot-simulator --log
  std::string signals;  // the tracer's CSV; empty: none
  double rate = 50;     // frames per second of wall time
};

class ReplaySource final : public Source {
 public:
  // Reads both files now; throws std::runtime_error naming the file, line and column at fault.
  explicit ReplaySource(const ReplayOptions& options);
  ~ReplaySource() override;
  double duration() const;
  // The signals of signals.csv, by the names the page asks for them (see docs/viewer.md).
  std::vector<std::string> signalNames() const;
  void run(std::stop_token stop, WebServer& server) override;
  void handle(const ClientMessage& message, const WebServer::Reply& reply) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::viewer
