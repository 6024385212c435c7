#include <sot/core/tools/tracer.hh>

#include <sot/core/tools/tracer_ring.hh>
#include <sot/graph/engine.hh>

#include <algorithm>
#include <limits>
#include <memory>

namespace sot::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isNumeric(graph::SignalType type) {
  switch (type) {
    case graph::SignalType::Double:
    case graph::SignalType::Int:
    case graph::SignalType::Bool:
    case graph::SignalType::Vector:
    case graph::SignalType::Matrix:
    case graph::SignalType::Homogeneous: return true;
    default: return false;
  }
}

}  // namespace

Tracer::Tracer(const std::string& name) : graph::Entity(name), writer_(name) {
  addCommand("add", {{"E.sig", graph::ArgKind::Text}, {"NAME", graph::ArgKind::Text, true}},
             "record signal E.sig under NAME (default: E.sig)", [this](const graph::CommandArgs& args) {
               graph::SignalBase& signal = engine().pool().signal(args.text(0));
               add(signal, args.has(1) ? args.text(1) : args.text(0));
               return std::string();
             });
  addCommand("clear", {}, "forget every signal and every recorded row", [this](const graph::CommandArgs&) {
    clear();
    return std::string();
  });
  addCommand("start", {}, "record every tick from now on", [this](const graph::CommandArgs&) {
    start();
    return std::string();
  });
  addCommand("stop", {}, "stop recording (the rows are kept)", [this](const graph::CommandArgs&) {
    stop();
    return std::string();
  });
  addCommand(
      "bufferSize", {{"ROWS", graph::ArgKind::Integer, true}}, "print, or set, the number of ticks kept",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) setBufferSize(args.integer(0));
        return std::to_string(capacity_) + "\n";
      },
      graph::Effect::ReadsWithoutArgs);
  addCommand("dump", {{"FILE", graph::ArgKind::Text}}, "write the recorded rows as CSV, in the background (see wait)",
             [this](const graph::CommandArgs& args) {
               engine().checkWrite(args.text(0), this->name() + ".dump");
               const long rows = startDump(args.text(0));
               std::string text = "writing " + std::to_string(rows) + " rows to " + args.text(0) + "\n";
               if (readErrors_ > 0) {
                 text += std::to_string(readErrors_) + " values recorded as NaN; last: " + lastReadError_ + "\n";
               }
               return text;
             });
  addCommand("wait", {},
             "say what the last dumps wrote, once written (while a control loop ticks, waits at most 1 ms: "
             "'still writing' until then)",
             [this](const graph::CommandArgs&) { return waitForDump(); });
}

void Tracer::add(graph::SignalBase& signal, const std::string& column) {
  if (recording_) throw graph::GraphError(this->name() + ".add: stop recording first");
  if (!isNumeric(signal.type())) {
    throw graph::GraphError(this->name() + ".add: " + signal.path() + " holds a " +
                            std::string(graph::typeName(signal.type())) + ", which has no numeric value to record");
  }
  // A column name goes into the CSV file's header as it is: no separator, quote or control
  // character, nothing a spreadsheet would run (a leading '=', '+', '-' or '@'), and of a name's size.
  constexpr std::size_t kLongestColumn = 256;
  const bool printable = std::all_of(column.begin(), column.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && c != 0x7f && c != ',' && c != '"';
  });
  if (column.empty() || column.size() > kLongestColumn || !printable ||
      std::string_view("=+-@").find(column[0]) != std::string_view::npos) {
    throw graph::GraphError(this->name() + ".add: '" +
                            (column.size() > kLongestColumn ? column.substr(0, 64) + "..." : column) +
                            "' cannot be a CSV column name (printable, at most 256 characters, no ',' or '\"', not "
                            "starting with = + - @)");
  }
  for (const Trace& trace : traces_) {
    if (trace.name == column)
      throw graph::GraphError(this->name() + ".add: a signal is already recorded as '" + column + "'");
  }
  const std::string inputName = "trace" + std::to_string(inputsMade_++);
  const std::string help = "recorded as " + column + " (" + signal.path() + ")";
  graph::SignalBase* input = nullptr;
  switch (signal.type()) {
    case graph::SignalType::Double:
      input = &addDynamicSignal(std::make_unique<graph::Input<double>>(this, inputName, help));
      break;
    case graph::SignalType::Int:
      input = &addDynamicSignal(std::make_unique<graph::Input<int>>(this, inputName, help));
      break;
    case graph::SignalType::Bool:
      input = &addDynamicSignal(std::make_unique<graph::Input<bool>>(this, inputName, help));
      break;
    case graph::SignalType::Vector:
      input = &addDynamicSignal(std::make_unique<graph::Input<graph::Vector>>(this, inputName, help));
      break;
    case graph::SignalType::Matrix:
      input = &addDynamicSignal(std::make_unique<graph::Input<graph::Matrix>>(this, inputName, help));
      break;
    default:
      input = &addDynamicSignal(std::make_unique<graph::Input<graph::Homogeneous>>(this, inputName, help));
      break;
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
  if (recording_) throw graph::GraphError(this->name() + ".bufferSize: stop recording first");
  if (rows < 1 || rows > 100000000)
    throw graph::GraphError(this->name() + ".bufferSize: expected 1 to 1e8 rows, got " + std::to_string(rows));
  capacity_ = rows;
}

void Tracer::start() {
  if (recording_) return;
  const graph::Time now = inPool() ? engine().time() : 0;
  Eigen::Index width = 0;
  for (Trace& trace : traces_) {
    trace.offset = width;
    trace.matrix = false;
    trace.scalar = false;
    trace.cols = 1;
    switch (trace.signal->type()) {
      case graph::SignalType::Vector:
        trace.rows = static_cast<graph::TypedSignal<graph::Vector>*>(trace.signal)->get(now).size();
        break;
      case graph::SignalType::Matrix: {
        const graph::Matrix& m = static_cast<graph::TypedSignal<graph::Matrix>*>(trace.signal)->get(now);
        trace.rows = m.rows();
        trace.cols = m.cols();
        trace.matrix = true;
        break;
      }
      case graph::SignalType::Homogeneous:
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
  // The ring is allocated and its pages touched by this command, between two ticks: its size
  // bounds how long that holds the loop (256 MiB: about a tenth of a second here) and the memory.
  constexpr double kMaxRingBytes = 256.0 * (1 << 20);
  const double bytes = double(width + 1) * double(capacity_) * double(sizeof(double));
  if (bytes > kMaxRingBytes) {
    throw graph::GraphError(this->name() + ".start: " + std::to_string(capacity_) + " rows of " +
                            std::to_string(width + 1) + " values would take " +
                            std::to_string(static_cast<long>(bytes / (1 << 20))) +
                            " MiB, more than the 256 MiB a tracer may hold: a smaller bufferSize, or dumps sooner");
  }
  row_.resize(width + 1);
  // A new ring, its pages touched here and not in a tick; a dump still being written keeps the old one.
  ring_ = std::make_shared<TracerRing>(width + 1, capacity_);
  readErrors_ = 0;
  recording_ = true;
}

void Tracer::stop() { recording_ = false; }

void Tracer::recordTrace(const Trace& trace, graph::Time t, Eigen::Ref<Eigen::VectorXd> out) {
  switch (trace.signal->type()) {
    case graph::SignalType::Double: out[0] = static_cast<graph::TypedSignal<double>*>(trace.signal)->get(t); return;
    case graph::SignalType::Int: out[0] = static_cast<graph::TypedSignal<int>*>(trace.signal)->get(t); return;
    case graph::SignalType::Bool: out[0] = static_cast<graph::TypedSignal<bool>*>(trace.signal)->get(t) ? 1 : 0; return;
    case graph::SignalType::Vector: {
      const graph::Vector& v = static_cast<graph::TypedSignal<graph::Vector>*>(trace.signal)->get(t);
      if (v.size() != trace.rows) throw graph::GraphError(trace.source + " changed size");
      out = v;
      return;
    }
    case graph::SignalType::Matrix: {
      const graph::Matrix& m = static_cast<graph::TypedSignal<graph::Matrix>*>(trace.signal)->get(t);
      if (m.rows() != trace.rows || m.cols() != trace.cols) throw graph::GraphError(trace.source + " changed size");
      for (Eigen::Index r = 0; r < m.rows(); ++r) out.segment(r * m.cols(), m.cols()) = m.row(r).transpose();
      return;
    }
    case graph::SignalType::Homogeneous: {
      const graph::Homogeneous& m = static_cast<graph::TypedSignal<graph::Homogeneous>*>(trace.signal)->get(t);
      for (int r = 0; r < 4; ++r) out.segment<4>(4 * r) = m.row(r).transpose();
      return;
    }
    default: return;
  }
}

void Tracer::onTick(graph::Time t) {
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

std::string Tracer::waitForDump() {
  // A control loop is not held for a dump: it is told to ask again.
  if (!inPool() || !engine().loopOwned()) return writer_.wait();
  const std::optional<std::string> report = writer_.wait(std::chrono::milliseconds(1));
  return report ? *report : "still writing; '" + name() + ".wait' again says when it is done\n";
}

long Tracer::dump(const std::string& path) {
  const long rows = startDump(path);
  waitForDump();
  return rows;
}

}  // namespace sot::core
