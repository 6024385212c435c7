// SIGINT and SIGTERM turned into an orderly shutdown: construct this in main() before any thread
// starts (the ORB's included), so that no thread but the one calling wait() receives them.
#pragma once

namespace sot::coshell {

class ShutdownSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread and in every thread it starts afterwards.
  ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;
  // Waits for one of them and returns its number.
  int wait();
};

}  // namespace sot::coshell
