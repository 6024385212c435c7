#include <sot/decision/context.hh>

#include "planner_reference.hh"

#include <sot/coshell/naming.hh>

namespace sot::decision {

Context::Context(const MachineOptions& options, Record& record)
    : options(options), record(record), plannerName(coshell::formatNamePath(options.plannerPath)) {}

Context::~Context() = default;

std::string Context::command(const std::string& text) {
  try {
    return coshell->runAndRead(text);
  } catch (const client::CommandError& error) {
    throw Failure("`" + text + "` failed: " + error.what());
  } catch (const client::ConnectionError& error) {
    throw Failure("`" + text + "`: " + error.what());
  }
}

std::vector<double> Context::readVector(const std::string& signal) {
  try {
    return coshell->readVector(signal);
  } catch (const std::exception& error) {
    throw Failure("reading " + signal + " failed: " + error.what());
  }
}

double Context::robotTime() {
  const std::string ticks = command("engine.time");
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
