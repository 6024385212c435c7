// Tracer: records chosen signals every tick while started, and writes them as CSV.
//
//   tracer.add dyn.com com     # column(s) com_0, com_1, com_2
//   tracer.start               # preallocates the buffer: recording does not allocate
//   tracer.stop
//   tracer.dump /tmp/log.csv   # header "time,com_0,com_1,com_2"; time in seconds (tick·dt)
//   tracer.wait                # until the file is written
//
// `dump` copies the rows and writes the file on a thread of its own: a large file takes tens of
// milliseconds to format, which must not be taken from the control loop the command runs in.
// Doubles, ints and bools take one column, vectors one per entry, matrices one per entry in
// row-major order (NAME_r_c). The buffer keeps the last `bufferSize` ticks (default 20000).
// A value that cannot be read at a tick, or whose size changed, is recorded as NaN. Each
// recorded signal is read through an input of the tracer plugged into it, so a signal that
// disappears (its entity destroyed, an op point removed) only turns its columns into NaN.
#pragma once

#include <sot/graph/entity.hh>

#include <future>
#include <string>
#include <vector>

namespace sot::core {

class Tracer : public Entity {
 public:
  // After the device and everything else that ticks, so that it records the tick's values.
  static constexpr int kTickPriority = 1000;

  explicit Tracer(const std::string& name);
  int tickPriority() const override { return kTickPriority; }
  void onTick(Time t) override;

  // Throws for a signal type that has no numeric value, a name used twice, or while recording.
  void add(SignalBase& signal, const std::string& column);
  void clear();
  // Reads every signal once to size the columns; throws (and stays stopped) if one cannot be read.
  void start();
  void stop();
  bool recording() const { return recording_; }
  void setBufferSize(long rows);
  ~Tracer() override;
  // Opens `path` (throws if it cannot), copies the recorded rows and starts writing them in the
  // background, after any dump still being written; returns the number of rows.
  long startDump(const std::string& path);
  // Waits for the dump under way, if any, and says what it wrote; throws if writing failed.
  std::string waitForDump();
  // Both: writes the CSV and returns the number of rows written.
  long dump(const std::string& path);
  long rowCount() const { return rowCount_; }

 private:
  struct Trace {
    SignalBase* signal;  // the tracer's own input, plugged into the recorded signal
    std::string name;
    std::string source;  // path of the recorded signal, for messages
    Eigen::Index rows = 0;
    Eigen::Index cols = 0;  // 1 for scalars and vectors
    Eigen::Index offset = 0;
    bool matrix = false;
    bool scalar = false;  // a double, int or bool: one column named NAME
  };
  void recordTrace(const Trace& trace, Time t, Eigen::Ref<Eigen::VectorXd> out);

  std::vector<Trace> traces_;
  long inputsMade_ = 0;  // names the inputs: trace0, trace1, ...
  bool recording_ = false;
  long capacity_ = 20000;
  Eigen::Index width_ = 0;
  Matrix buffer_;        // width_ × capacity_, one column per recorded tick
  Eigen::VectorXd times_;
  long rowCount_ = 0;    // rows held (≤ capacity_)
  long next_ = 0;        // column to write next
  long readErrors_ = 0;
  std::string lastReadError_;
  Matrix snapshot_;                   // (width_ + 1) × capacity_: the rows a dump writes, time first
  std::future<std::string> writing_;  // the dump being written: what it wrote, or its error
};

}  // namespace sot::core
