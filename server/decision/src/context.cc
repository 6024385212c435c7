#include <sot/decision/context.hh>

#include "planner_reference.hh"

#include <sot/coshell/naming.hh>

namespace sot::decision {

Context::Context(const MachineOptions& options, Record& record)
    : options(options), record(record), plannerName(coshell::formatNamePath(options.plannerPath)) {}

Context::~Context() = default;

namespace {

// The first line of a command, for messages (the interaction script is sent whole).
std::string firstLine(const std::string& text) {
  const std::size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end) + " …";
}

}  // namespace

std::string Context::command(const std::string& text) {
  try {
    return coshell->runAndRead(text);
  } catch (const client::CommandError& error) {
    throw Failure("`" + firstLine(text) + "` failed: " + error.what());
  } catch (const client::ConnectionError& error) {
    throw FateUnknown("`" + firstLine(text) + "`: " + error.what());
  }
}

std::string Context::read(const std::string& text) {
  try {
    return coshell->runAndRead(text);
  } catch (const client::CommandError& error) {
    throw Failure("`" + text + "` failed: " + error.what());
  } catch (const client::ConnectionError& error) {
    throw Unreachable("`" + text + "`: " + error.what());
  }
}

std::vector<double> Context::readVector(const std::string& signal) {
  try {
    return coshell->readVector(signal);
  } catch (const client::ConnectionError& error) {
    throw Unreachable("reading " + signal + ": " + error.what());
  } catch (const std::exception& error) {
    throw Failure("reading " + signal + " failed: " + error.what());
  }
}

double Context::robotTime() {
  const std::string ticks = read("engine.time");
  double seconds = 0;
  try {
    seconds = static_cast<double>(std::stoll(ticks)) * dt;
  } catch (const std::exception&) {
    throw Failure("`engine.time` answered '" + ticks + "', not a tick count");
  }
  record.setRobotTime(seconds);
  return seconds;
}

}  // namespace sot::decision
