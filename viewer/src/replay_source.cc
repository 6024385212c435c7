#include <sot/viewer/frame.hh>
#include <sot/viewer/replay_source.hh>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace sot::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// The tracer names its columns as the script says (`tracer.add dyn.com com`); the page knows
// some signals by their full names, so the names scripts/case-study.sot gives them are mapped back.
const std::map<std::string, std::string, std::less<>> kTracerAliases{{"com", "dyn.com"}, {"zmpref", "pg.zmpref"}};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

Table readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Table table;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header)");
  table.header = splitLine(line);
  if (table.header.empty() || table.header[0] != "time")
    throw std::runtime_error(path + ":1: the first column must be 'time'");
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitLine(line);
    if (fields.size() != table.header.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                               " values for " + std::to_string(table.header.size()) + " columns");
    std::vector<double>& row = table.rows.emplace_back(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& field = fields[c];
      const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), row[c]);
      if (error != std::errc() || end != field.data() + field.size())
        throw std::runtime_error(path + ":" + std::to_string(number) + ": column " + table.header[c] + ": '" + field +
                                 "' is not a number");
    }
    if (table.rows.size() > 1 && !(row[0] >= table.rows[table.rows.size() - 2][0]))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": time goes backwards");
  }
  if (table.rows.empty()) throw std::runtime_error(path + ": no rows");
  return table;
}

std::size_t column(const Table& table, const std::string& name, const std::string& path) {
  const auto found = std::find(table.header.begin(), table.header.end(), name);
  if (found == table.header.end()) throw std::runtime_error(path + ":1: no column '" + name + "'");
  return static_cast<std::size_t>(found - table.header.begin());
}

// The row shown at time t: the last one at or before it.
std::size_t rowAt(const Table& table, double t) {
  const auto after = std::upper_bound(table.rows.begin(), table.rows.end(), t,
                                      [](double time, const std::vector<double>& row) { return time < row[0]; });
  return after == table.rows.begin() ? 0 : static_cast<std::size_t>(after - table.rows.begin() - 1);
}

struct SignalColumns {
  std::string name;
  std::vector<std::size_t> columns;
};

}  // namespace

struct ReplaySource::Impl {
  ReplayOptions options;
  Table trace, signals;
  std::vector<std::string> joints;
  std::size_t waistColumn = 0, firstJoint = 0, firstWrench = 0;
  std::vector<std::array<std::size_t, 10>> personColumns;  // holding, hand xyz, held xyz, force xyz
  std::vector<SignalColumns> available;

  std::mutex mutex;  // what the pages change:
  bool playing = true;
  double speed = 1, time = 0;
  std::vector<std::string> watched;
  bool changed = true, watchedChanged = true;

  double duration() const { return trace.rows.back()[0]; }

  void load() {
    const std::string& path = options.trace;
    trace = readCsv(path);
    waistColumn = column(trace, "base_x", path);
    if (column(trace, "base_yaw", path) != waistColumn + 5)
      throw std::runtime_error(path + ":1: base_x … base_yaw apart");
    firstJoint = waistColumn + 6;
    firstWrench = column(trace, std::string(kForceSensorNames[0]) + "_fx", path);
    if (firstWrench < firstJoint) throw std::runtime_error(path + ":1: the force sensors come before the joints");
    time = trace.rows.front()[0];
    for (std::size_t c = firstJoint; c < firstWrench; ++c) joints.push_back(trace.header[c]);
    for (std::size_t s = 0; s < kForceSensorNames.size(); ++s) {
      if (column(trace, std::string(kForceSensorNames[s]) + "_fx", path) != firstWrench + 6 * s)
        throw std::runtime_error(path + ":1: the force sensors are not in the order " + kForceSensorNames[0] + " …");
    }
    for (std::size_t c = 0; c < trace.header.size(); ++c) {
      const std::string& name = trace.header[c];
      if (!name.starts_with("person_") || !name.ends_with("_holding")) continue;
      const std::string prefix = name.substr(0, name.size() - std::string("holding").size());
      std::array<std::size_t, 10> columns{};
      columns[0] = c;
      int k = 1;
      for (const char* point : {"hand", "held", "force"}) {
        for (const char* axis : {"x", "y", "z"}) columns[k++] = column(trace, prefix + point + "_" + axis, path);
      }
      personColumns.push_back(columns);
    }
    if (options.signals.empty()) return;
    signals = readCsv(options.signals);
    // com_0 com_1 com_2 → com; rleg_0_0 … rleg_3_3 → rleg (a matrix, row by row).
    const std::regex component("(.+?)((_[0-9]+)+)");
    for (std::size_t c = 1; c < signals.header.size(); ++c) {
      std::smatch match;
      std::string group = std::regex_match(signals.header[c], match, component) ? match[1].str() : signals.header[c];
      if (const auto alias = kTracerAliases.find(group); alias != kTracerAliases.end()) group = alias->second;
      if (available.empty() || available.back().name != group) available.push_back({group, {}});
      available.back().columns.push_back(c);
    }
    for (const char* name : {"dyn.com", "pg.zmpref"}) {
      if (std::any_of(available.begin(), available.end(), [&](const SignalColumns& s) { return s.name == name; }))
        watched.emplace_back(name);
    }
  }

  RobotFrame frameAt(double t, double factor) const {
    RobotFrame frame;
    const std::vector<double>& row = trace.rows[rowAt(trace, t)];
    frame.time = row[0];
    frame.realTimeFactor = factor;
    for (int k = 0; k < 6; ++k) frame.waist[k] = row[waistColumn + k];
    frame.joints.assign(row.begin() + static_cast<std::ptrdiff_t>(firstJoint),
                        row.begin() + static_cast<std::ptrdiff_t>(firstWrench));
    for (std::size_t k = 0; k < 24; ++k) frame.wrenches[k] = row[firstWrench + k];
    for (const auto& columns : personColumns) {
      PersonView& person = frame.persons.emplace_back();
      person.holding = row[columns[0]] != 0;
      for (int k = 0; k < 3; ++k) {
        person.hand[k] = row[columns[1 + k]];
        person.held[k] = row[columns[4 + k]];
        person.force[k] = row[columns[7 + k]];
      }
    }
    for (const std::string& name : watched) {
      SignalValue& signal = frame.signals.emplace_back();
      signal.name = name;
      const auto source =
          std::find_if(available.begin(), available.end(), [&](const SignalColumns& s) { return s.name == name; });
      if (source == available.end() || signals.rows.empty()) continue;
      const std::vector<double>& values = signals.rows[rowAt(signals, frame.time)];
      for (const std::size_t c : source->columns) signal.value.push_back(values[c]);
    }
    return frame;
  }

  std::string replayJson() const {
    return "{\"type\":\"replay\",\"playing\":" + std::string(playing ? "true" : "false") +
           ",\"speed\":" + jsonNumber(speed) + ",\"time\":" + jsonNumber(time) +
           ",\"duration\":" + jsonNumber(duration()) + "}";
  }
};

ReplaySource::ReplaySource(const ReplayOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->load();
}

ReplaySource::~ReplaySource() = default;

double ReplaySource::duration() const { return impl_->duration(); }

std::vector<std::string> ReplaySource::signalNames() const {
  std::vector<std::string> names;
  for (const SignalColumns& signal : impl_->available) names.push_back(signal.name);
  return names;
}

void ReplaySource::handle(const ClientMessage& message, const WebServer::Reply& reply) {
  Impl& d = *impl_;
  const auto error = [&](const std::string& text) { reply(errorMessage(text)); };
  const std::lock_guard lock(d.mutex);
  if (message.type == "play") {
    if (d.time >= d.duration()) d.time = d.trace.rows.front()[0];
    d.playing = true;
  } else if (message.type == "pause") {
    d.playing = false;
  } else if (message.type == "speed") {
    if (!(message.value >= 0.25 && message.value <= 4)) return error("speed: from 0.25 to 4");
    d.speed = message.value;
  } else if (message.type == "seek") {
    if (!std::isfinite(message.time)) return error("seek: a \"time\" in seconds");
    d.time = std::clamp(message.time, d.trace.rows.front()[0], d.duration());
  } else if (message.type == "watch" || message.type == "unwatch") {
    if (message.type == "unwatch") {
      std::erase(d.watched, message.signal);
    } else if (std::find(d.watched.begin(), d.watched.end(), message.signal) == d.watched.end()) {
      if (std::none_of(d.available.begin(), d.available.end(),
                       [&](const SignalColumns& s) { return s.name == message.signal; })) {
        std::string names;
        for (const SignalColumns& s : d.available) names += (names.empty() ? "" : ", ") + s.name;
        return error("cannot watch " + message.signal + ": not in the recording" +
                     (names.empty() ? std::string(" (no signals file)") : " (it has " + names + ")"));
      }
      d.watched.push_back(message.signal);
    }
    d.watchedChanged = true;
  } else {
    return error("'" + message.type + "' is not understood (play, pause, speed, seek, watch, unwatch)");
  }
  d.changed = true;
}

void ReplaySource::run(std::stop_token stop, WebServer& server) {
  Impl& d = *impl_;
  {
    server.publishMessage("hello", helloMessage("replay", d.joints, d.duration()));
    server.publishMessage("status", R"({"type":"status","simulator":{"connected":true,"message":"replay of )" +
                                        d.options.trace +
                                        R"("},"coshell":{"connected":false,"message":"replay"},)"
                                        R"("decision":null})");
  }
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / d.options.rate));
  Clock::time_point last = Clock::now(), lastReplayMessage{};
  while (!stop.stop_requested()) {
    const Clock::time_point now = Clock::now();
    RobotFrame frame;
    {
      const std::lock_guard lock(d.mutex);
      if (d.playing) {
        d.time += std::chrono::duration<double>(now - last).count() * d.speed;
        if (d.time >= d.duration()) {
          d.time = d.duration();
          d.playing = false;
          d.changed = true;
        }
      }
      if (d.watchedChanged) server.publishMessage("signals", signalsMessage(d.watched));
      // While playing, the time goes out twice a second for the timeline, besides each frame's own.
      if (d.changed || (d.playing && now - lastReplayMessage > std::chrono::milliseconds(500))) {
        server.publishMessage("replay", d.replayJson());
        lastReplayMessage = now;
      }
      d.changed = d.watchedChanged = false;
      frame = d.frameAt(d.time, d.playing ? d.speed : 0.0);
      frame.sampledAt =
          std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
    }
    server.publishFrame(encodeFrame(frame));
    last = now;
    std::this_thread::sleep_until(now + period);
  }
}

}  // namespace sot::viewer
