#include <sot/core/tools/tracer.hh>

#include <sot/core/tools/tracer_ring.hh>
#include <sot/graph/engine.hh>

#include <limits>
#include <memory>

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

Tracer::Tracer(const std::string& name) : Entity(name), writer_(name) {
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
}

long Tracer::rowCount() const { return ring_ ? ring_->rowsKept() : 0; }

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
  row_.resize(width + 1);
  // A new ring, its pages touched here and not in a tick; a dump still being written keeps the old one.
  ring_ = std::make_shared<TracerRing>(width + 1, capacity_);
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
  ring_->push(std::span<const double>(row_.data(), static_cast<std::size_t>(row_.size())));
}

long Tracer::startDump(const std::string& path) {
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
  writer_.queue(path, std::move(header), ring_);
  return rowCount();
}

std::string Tracer::waitForDump() { return writer_.wait(); }

long Tracer::dump(const std::string& path) {
  const long rows = startDump(path);
  waitForDump();
  return rows;
}

}  // namespace sot::core
