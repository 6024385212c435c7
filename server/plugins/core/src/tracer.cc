#include <sot/core/tracer.hh>

#include <sot/graph/engine.hh>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fcntl.h>
#include <limits>
#include <memory>
#include <pthread.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sot::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isNumeric(SignalType type) {
  switch (type) {
    case SignalType::Double:
    case SignalType::Int:
    case SignalType::Bool:
    case SignalType::Vector:
    case SignalType::Matrix:
    case SignalType::Homogeneous:
      return true;
    default:
      return false;
  }
}

}  // namespace

// The recorded rows, one column per tick with its time first. The tick writes them and dumps read
// them, one double at a time through atomic_ref, so that a dump can read while recording goes on.
// `rowsBegun` says whether the tick has come back round to a column: a reader that read row k
// from column k % capacity holds what the tick recorded as row k if, after an acquire fence,
// rowsBegun ≤ k + capacity (writing row k + capacity into that column begins with rowsBegun =
// k + capacity + 1, published by a release fence before the column's first store).
struct Tracer::Ring {
  Ring(Eigen::Index width, long capacity) : values(Matrix::Zero(width + 1, capacity)) {}
  long capacity() const { return values.cols(); }
  Matrix values;
  std::atomic<long> rowsBegun{0};
};

Tracer::Tracer(const std::string& name) : Entity(name) {
  addCommand("add", {{"E.sig", ArgKind::Text}, {"NAME", ArgKind::Text, true}},
             "record signal E.sig under NAME (default: E.sig)", [this](const CommandArgs& args) {
               SignalBase& signal = engine().pool().signal(args.text(0));
               add(signal, args.has(1) ? args.text(1) : args.text(0));
               return std::string();
             });
  addCommand("clear", {}, "forget every signal and every recorded row", [this](const CommandArgs&) {
    clear();
    return std::string();
  });
  addCommand("start", {}, "record every tick from now on", [this](const CommandArgs&) {
    start();
    return std::string();
  });
  addCommand("stop", {}, "stop recording (the rows are kept)", [this](const CommandArgs&) {
    stop();
    return std::string();
  });
  addCommand("bufferSize", {{"ROWS", ArgKind::Integer, true}}, "print, or set, the number of ticks kept",
             [this](const CommandArgs& args) {
               if (args.has(0)) setBufferSize(args.integer(0));
               return std::to_string(capacity_) + "\n";
             });
  addCommand("dump", {{"FILE", ArgKind::Text}}, "write the recorded rows as CSV, in the background (see wait)",
             [this](const CommandArgs& args) {
               const long rows = startDump(args.text(0));
               std::string text = "writing " + std::to_string(rows) + " rows to " + args.text(0) + "\n";
               if (readErrors_ > 0) {
                 text += std::to_string(readErrors_) + " values recorded as NaN; last: " + lastReadError_ + "\n";
               }
               return text;
             });
  addCommand("wait", {}, "wait until the last dump is written, and say what it wrote",
             [this](const CommandArgs&) { return waitForDump(); });
}

void Tracer::add(SignalBase& signal, const std::string& column) {
  if (recording_) throw GraphError(this->name() + ".add: stop recording first");
  if (!isNumeric(signal.type())) {
    throw GraphError(this->name() + ".add: " + signal.path() + " holds a " + std::string(typeName(signal.type())) +
                     ", which has no numeric value to record");
  }
  if (column.empty() || column.find_first_of(",\"\n") != std::string::npos) {
    throw GraphError(this->name() + ".add: '" + column + "' cannot be a CSV column name");
  }
  for (const Trace& trace : traces_) {
    if (trace.name == column) throw GraphError(this->name() + ".add: a signal is already recorded as '" + column + "'");
  }
  const std::string inputName = "trace" + std::to_string(inputsMade_++);
  const std::string help = "recorded as " + column + " (" + signal.path() + ")";
  SignalBase* input = nullptr;
  switch (signal.type()) {
    case SignalType::Double: input = &addDynamicSignal(std::make_unique<Input<double>>(this, inputName, help)); break;
    case SignalType::Int: input = &addDynamicSignal(std::make_unique<Input<int>>(this, inputName, help)); break;
    case SignalType::Bool: input = &addDynamicSignal(std::make_unique<Input<bool>>(this, inputName, help)); break;
    case SignalType::Vector: input = &addDynamicSignal(std::make_unique<Input<Vector>>(this, inputName, help)); break;
    case SignalType::Matrix: input = &addDynamicSignal(std::make_unique<Input<Matrix>>(this, inputName, help)); break;
    default: input = &addDynamicSignal(std::make_unique<Input<Homogeneous>>(this, inputName, help)); break;
  }
  try {
    input->plug(signal);
  } catch (...) {
    removeDynamicSignal(inputName);
    throw;
  }
  traces_.push_back(Trace{input, column, signal.path()});
}

void Tracer::clear() {
  for (const Trace& trace : traces_) removeDynamicSignal(trace.signal->name());
  traces_.clear();
  recording_ = false;
  ring_.reset();  // a dump being written keeps the rows it reads
  rowsWritten_ = 0;
  width_ = 0;
}

long Tracer::rowCount() const { return ring_ ? std::min(rowsWritten_, ring_->capacity()) : 0; }

void Tracer::setBufferSize(long rows) {
  if (recording_) throw GraphError(this->name() + ".bufferSize: stop recording first");
  if (rows < 1 || rows > 100000000) throw GraphError(this->name() + ".bufferSize: expected 1 to 1e8 rows, got " + std::to_string(rows));
  capacity_ = rows;
}

void Tracer::start() {
  if (recording_) return;
  const Time now = inPool() ? engine().time() : 0;
  Eigen::Index width = 0;
  for (Trace& trace : traces_) {
    trace.offset = width;
    trace.matrix = false;
    trace.scalar = false;
    trace.cols = 1;
    switch (trace.signal->type()) {
      case SignalType::Vector:
        trace.rows = static_cast<TypedSignal<Vector>*>(trace.signal)->get(now).size();
        break;
      case SignalType::Matrix: {
        const Matrix& m = static_cast<TypedSignal<Matrix>*>(trace.signal)->get(now);
        trace.rows = m.rows();
        trace.cols = m.cols();
        trace.matrix = true;
        break;
      }
      case SignalType::Homogeneous:
        trace.rows = 4;
        trace.cols = 4;
        trace.matrix = true;
        break;
      default:
        trace.signal->read(now);  // fails, as it should, if it has no value
        trace.rows = 1;
        trace.scalar = true;
    }
    width += trace.rows * trace.cols;
  }
  width_ = width;
  row_.resize(width_ + 1);
  // A new ring, zeroed so that its pages are touched here and not in a tick; a dump still being
  // written keeps the old one.
  ring_ = std::make_shared<Ring>(width_, capacity_);
  rowsWritten_ = 0;
  readErrors_ = 0;
  recording_ = true;
}

void Tracer::stop() { recording_ = false; }

void Tracer::recordTrace(const Trace& trace, Time t, Eigen::Ref<Eigen::VectorXd> out) {
  switch (trace.signal->type()) {
    case SignalType::Double: out[0] = static_cast<TypedSignal<double>*>(trace.signal)->get(t); return;
    case SignalType::Int: out[0] = static_cast<TypedSignal<int>*>(trace.signal)->get(t); return;
    case SignalType::Bool: out[0] = static_cast<TypedSignal<bool>*>(trace.signal)->get(t) ? 1 : 0; return;
    case SignalType::Vector: {
      const Vector& v = static_cast<TypedSignal<Vector>*>(trace.signal)->get(t);
      if (v.size() != trace.rows) throw GraphError(trace.source + " changed size");
      out = v;
      return;
    }
    case SignalType::Matrix: {
      const Matrix& m = static_cast<TypedSignal<Matrix>*>(trace.signal)->get(t);
      if (m.rows() != trace.rows || m.cols() != trace.cols) throw GraphError(trace.source + " changed size");
      for (Eigen::Index r = 0; r < m.rows(); ++r) out.segment(r * m.cols(), m.cols()) = m.row(r).transpose();
      return;
    }
    case SignalType::Homogeneous: {
      const Homogeneous& m = static_cast<TypedSignal<Homogeneous>*>(trace.signal)->get(t);
      for (int r = 0; r < 4; ++r) out.segment<4>(4 * r) = m.row(r).transpose();
      return;
    }
    default:
      return;
  }
}

void Tracer::onTick(Time t) {
  if (!recording_) return;
  row_[0] = static_cast<double>(t) * (inPool() ? engine().dt() : 1.0);
  for (const Trace& trace : traces_) {
    auto out = row_.segment(1 + trace.offset, trace.rows * trace.cols);
    try {
      recordTrace(trace, t, out);
    } catch (const std::exception& e) {
      out.setConstant(kNaN);
      ++readErrors_;
      lastReadError_ = e.what();
    }
  }
  Ring& ring = *ring_;
  const long row = rowsWritten_;
  ring.rowsBegun.store(row + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  double* column = ring.values.col(row % ring.capacity()).data();
  for (Eigen::Index i = 0; i < row_.size(); ++i) {
    std::atomic_ref<double>(column[i]).store(row_[i], std::memory_order_relaxed);
  }
  rowsWritten_ = row + 1;
}

Tracer::~Tracer() {
  if (writing_.valid()) writing_.wait();  // so that a file being written is whole
}

namespace {

// Writes rows [first, first + count) of `ring` (null: none) as CSV lines, oldest first, leaving
// out those the tick has already overwritten; returns how many it left out.
long writeRows(std::FILE* file, Tracer::Ring* ring, long first, long count) {
  if (!ring) return 0;
  const long capacity = ring->capacity();
  std::vector<double> values(static_cast<size_t>(ring->values.rows()));
  long lost = 0;
  for (long row = first; row < first + count; ++row) {
    double* column = ring->values.col(row % capacity).data();
    for (size_t i = 0; i < values.size(); ++i) {
      values[i] = std::atomic_ref<double>(column[i]).load(std::memory_order_relaxed);
    }
    std::atomic_thread_fence(std::memory_order_acquire);
    if (ring->rowsBegun.load(std::memory_order_relaxed) > row + capacity) {
      ++lost;
      continue;
    }
    std::fprintf(file, "%.17g", values[0]);
    for (size_t i = 1; i < values.size(); ++i) std::fprintf(file, ",%.17g", values[i]);
    std::fputc('\n', file);
  }
  return lost;
}

}  // namespace

long Tracer::startDump(const std::string& path) {
  // Opened here, so that a path that cannot be written is the command's error, but not emptied:
  // a dump asked before this one may still be writing the same file. The writer empties it.
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  std::FILE* opened = descriptor >= 0 ? fdopen(descriptor, "w") : nullptr;
  if (!opened) {
    if (descriptor >= 0) ::close(descriptor);
    throw GraphError(this->name() + ".dump: cannot write '" + path + "'");
  }
  std::shared_ptr<std::FILE> file(opened, &std::fclose);
  std::string header = "time";
  for (const Trace& trace : traces_) {
    if (trace.scalar) {
      header += "," + trace.name;
    } else if (!trace.matrix) {
      for (Eigen::Index i = 0; i < trace.rows; ++i) header += "," + trace.name + "_" + std::to_string(i);
    } else {
      for (Eigen::Index r = 0; r < trace.rows; ++r) {
        for (Eigen::Index c = 0; c < trace.cols; ++c) {
          header += "," + trace.name + "_" + std::to_string(r) + "_" + std::to_string(c);
        }
      }
    }
  }
  const long count = rowCount();
  const long first = rowsWritten_ - count;
  writing_ = std::async(std::launch::async, [file = std::move(file), path, header = std::move(header), ring = ring_, first, count,
                                              previous = std::move(writing_), owner = this->name()]() mutable {
    std::string report, failures;
    if (previous.valid()) {
      try {
        report = previous.get();
      } catch (const std::exception& e) {
        failures = std::string(e.what()) + "\n";
      }
    }
    // Idle priority: formatting takes tens of milliseconds of a core the control loop may need.
    const sched_param idle{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
    struct stat status{};
    const int fd = fileno(file.get());
    if (fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && ftruncate(fd, 0) != 0) {
      throw GraphError(failures + report + owner + ".dump: cannot empty '" + path + "'");
    }
    std::fprintf(file.get(), "%s\n", header.c_str());
    const long lost = writeRows(file.get(), ring.get(), first, count);
    const bool flushed = std::fflush(file.get()) == 0;
    file.reset();  // closed now, not when the last future of this dump is gone
    if (!flushed) throw GraphError(failures + report + owner + ".dump: writing '" + path + "' failed");
    report += std::to_string(count - lost) + " rows written to " + path + "\n";
    if (lost > 0) {
      report += std::to_string(lost) + " rows left out: the ring buffer came round onto them before they were " +
                "written (a larger bufferSize, or a dump sooner, keeps them)\n";
    }
    if (!failures.empty()) throw GraphError(failures + report);
    return report;
  });
  return count;
}


std::string Tracer::waitForDump() {
  if (!writing_.valid()) return "no dump under way\n";
  return writing_.get();
}

long Tracer::dump(const std::string& path) {
  const long rows = startDump(path);
  waitForDump();
  return rows;
}

}  // namespace sot::core
