#include <sot/core/tracer.hh>

#include <sot/graph/engine.hh>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <pthread.h>
#include <sched.h>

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
  if (writing_.valid()) writing_.wait();
  snapshot_.resize(0, 0);
  for (const Trace& trace : traces_) removeDynamicSignal(trace.signal->name());
  traces_.clear();
  recording_ = false;
  rowCount_ = 0;
  next_ = 0;
  width_ = 0;
  buffer_.resize(0, 0);
}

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
  buffer_.resize(width_, capacity_);
  times_.resize(capacity_);
  // Touched now, so that copying the rows for a dump later costs no page faults in a tick.
  if (writing_.valid()) writing_.wait();
  snapshot_.setZero(width_ + 1, capacity_);
  rowCount_ = 0;
  next_ = 0;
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
  times_[next_] = static_cast<double>(t) * (inPool() ? engine().dt() : 1.0);
  auto row = buffer_.col(next_);
  for (const Trace& trace : traces_) {
    auto out = row.segment(trace.offset, trace.rows * trace.cols);
    try {
      recordTrace(trace, t, out);
    } catch (const std::exception& e) {
      out.setConstant(kNaN);
      ++readErrors_;
      lastReadError_ = e.what();
    }
  }
  next_ = (next_ + 1) % capacity_;
  rowCount_ = std::min(rowCount_ + 1, capacity_);
}

Tracer::~Tracer() {
  if (writing_.valid()) writing_.wait();
}

long Tracer::startDump(const std::string& path) {
  if (writing_.valid()) writing_.wait();
  std::FILE* opened = std::fopen(path.c_str(), "w");
  if (!opened) throw GraphError(this->name() + ".dump: cannot write '" + path + "'");
  const std::shared_ptr<std::FILE> file(opened, &std::fclose);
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
  // The rows, oldest first, with their time in the first line, into the snapshot that start()
  // sized; the writer reads it until done (start, clear and the destructor wait for it).
  const long first = rowCount_ < capacity_ ? 0 : next_;
  for (long k = 0; k < rowCount_; ++k) {
    const long col = (first + k) % capacity_;
    snapshot_(0, k) = times_[col];
    snapshot_.col(k).tail(width_) = buffer_.col(col);
  }
  const long count = rowCount_;
  writing_ = std::async(std::launch::async, [file, path, header = std::move(header), &rows = snapshot_, count,
                                              owner = this->name()] {
    // Idle priority: formatting takes tens of milliseconds of a core the control loop may need.
    const sched_param idle{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
    std::fprintf(file.get(), "%s\n", header.c_str());
    for (Eigen::Index k = 0; k < count; ++k) {
      std::fprintf(file.get(), "%.17g", rows(0, k));
      for (Eigen::Index i = 1; i < rows.rows(); ++i) std::fprintf(file.get(), ",%.17g", rows(i, k));
      std::fputc('\n', file.get());
    }
    if (std::fflush(file.get()) != 0) throw GraphError(owner + ".dump: writing '" + path + "' failed");
    return std::to_string(count) + " rows written to " + path + "\n";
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
