// Tracer: records chosen signals every tick while started, and writes them as CSV.
//
//   tracer.add dyn.com com     # column(s) com_0, com_1, com_2
//   tracer.start               # preallocates the buffer: recording does not allocate
//   tracer.stop
//   tracer.dump /tmp/log.csv   # header "time,com_0,com_1,com_2"; time in seconds (tick·dt)
//   tracer.wait                # until the file is written
//
// `dump` writes the file on a thread of its own (TracerWriter), straight from the ring buffer
// (TracerRing), while recording goes on: formatting a large file takes tens of milliseconds, and
// copying the rows milliseconds, neither of which may be taken from the control loop the command
// runs in. Should the ring wrap onto rows the writer has not reached yet (a buffer nearly full and
// a writer starved of CPU), those rows are left out and `wait` says how many. Dumps asked in a row
// are written in turn.
// Doubles, ints and bools take one column, vectors one per entry, matrices one per entry in
// row-major order (NAME_r_c). The buffer keeps the last `bufferSize` ticks (default 20000).
// A value that cannot be read at a tick, or whose size changed, is recorded as NaN. Each
// recorded signal is read through an input of the tracer plugged into it, so a signal that
// disappears (its entity destroyed, an op point removed) only turns its columns into NaN.
#pragma once

#include <sot/core/tools/tracer_writer.hh>
#include <sot/graph/entity.hh>

#include <memory>
#include <string>
#include <vector>

namespace sot::core {

class TracerRing;

class Tracer : public graph::Entity {
 public:
  // After the device and everything else that ticks, so that it records the tick's values.
  static constexpr int kTickPriority = 1000;

  explicit Tracer(const std::string& name);
  int tickPriority() const override { return kTickPriority; }
  void onTick(graph::Time t) override;

  // Throws for a signal type that has no numeric value, a name used twice, or while recording.
  void add(graph::SignalBase& signal, const std::string& column);
  void clear();
  // Reads every signal once to size the columns; throws (and stays stopped) if one cannot be read.
  void start();
  void stop();
  bool recording() const { return recording_; }
  void setBufferSize(long rows);
  // Opens `path` (throws if it cannot) and starts writing the rows recorded so far in the
  // background, after any dump still being written; returns the number of rows. Never waits.
  long startDump(const std::string& path);
  // Waits for the dumps under way, if any, and says what they wrote; throws if writing failed.
  // While a control loop owns the engine it waits at most 1 ms, then says "still writing".
  std::string waitForDump();
  // Both: writes the CSV (waiting as waitForDump does) and returns the number of rows.
  long dump(const std::string& path);
  // The rows a dump would write now: those recorded since start, at most the buffer's size.
  long rowCount() const;

 private:
  struct Trace {
    graph::SignalBase* signal;  // the tracer's own input, plugged into the recorded signal
    std::string name;
    std::string source;  // path of the recorded signal, for messages
    Eigen::Index rows = 0;
    Eigen::Index cols = 0;  // 1 for scalars and vectors
    Eigen::Index offset = 0;
    bool matrix = false;
    bool scalar = false;  // a double, int or bool: one column named NAME
  };
  void recordTrace(const Trace& trace, graph::Time t, Eigen::Ref<Eigen::VectorXd> out);

  std::vector<Trace> traces_;
  long inputsMade_ = 0;  // names the inputs: trace0, trace1, ...
  bool recording_ = false;
  long capacity_ = 20000;
  std::shared_ptr<TracerRing> ring_;  // the rows since the last start: time, then the columns
  Eigen::VectorXd row_;               // the row being recorded, before it goes into the ring
  long readErrors_ = 0;
  std::string lastReadError_;
  TracerWriter writer_;  // the dumps under way outlive it (see ~TracerWriter)
};

}  // namespace sot::core
