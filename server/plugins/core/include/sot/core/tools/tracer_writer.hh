// TracerWriter: writes the Tracer's dumps as CSV files, each on a thread of its own at idle
// priority, straight from a TracerRing into which rows go on being pushed.
//
// A dump is its header line, then the rows the ring kept when it was queued, oldest first, one
// line each, the values in "%.17g" separated by commas. A row the ring has come round onto before
// the dump reached it is left out, and the dump's report says how many were. Dumps are written in
// turn, each once those queued before it are done, so that a file an earlier dump is still
// writing is emptied only then.
//
// Thread safety: queue, wait and the destructor are called by one thread at a time, the one that
// pushes into the rings (the Tracer's: the control loop). `queue` returns once the file is open,
// without waiting for any dump; the dump's thread shares the ring (see TracerRing) and keeps it
// alive until the dump is written.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>

namespace sot::core {

class TracerRing;

class TracerWriter {
 public:
  // `owner` begins the messages: "OWNER.dump: cannot write 'PATH'".
  explicit TracerWriter(std::string owner);
  // Does not wait: the dumps under way go on, and the process (or the unloading of this plugin)
  // waits for them, so that their files are whole but the thread that destroys a tracer (the
  // control loop's) is not held.
  ~TracerWriter();

  // Opens `path` without emptying it (throws GraphError if it cannot) and queues the dump of
  // `header` and the rows `ring` keeps now (none if it is null).
  void queue(const std::string& path, std::string header, std::shared_ptr<const TracerRing> ring);
  // Waits for the dumps queued since the last wait and says what they wrote, oldest first:
  // "N rows written to PATH\n", followed by "M rows left out: ...\n" if M > 0; "no dump under
  // way\n" if there were none. Throws GraphError if one failed, with that report, its failure
  // included, as the message.
  std::string wait();
  // The same, if they are written within `timeout`; nullopt while they are still being written.
  std::optional<std::string> wait(std::chrono::milliseconds timeout);

 private:
  std::string owner_;
  std::future<std::string> writing_;  // the last dump queued: the report of it and those before it
};

}  // namespace sot::core
