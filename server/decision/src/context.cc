#include <sot/decision/context.hh>

#include "planner_reference.hh"

#include <sot/coshell/naming.hh>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sot::decision {

std::vector<std::string> pushedTasks(const std::string& script) {
  std::vector<std::string> tasks;
  std::istringstream in(script);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string command, task, extra;
    if (words >> command >> task && command.ends_with(".push") && !(words >> extra)) tasks.push_back(task);
  }
  return tasks;
}

std::vector<std::string> stackTasks(const std::string& display) {
  std::vector<std::string> tasks;
  std::istringstream in(display);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string rank, name;
    if (words >> rank >> name && rank.size() > 1 && rank.back() == '.' && name.size() > 1 && name.back() == ':' &&
        std::all_of(rank.begin(), rank.end() - 1, [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      tasks.push_back(name.substr(0, name.size() - 1));
  }
  return tasks;
}

bool stackHas(const std::string& display, const std::vector<std::string>& tasks) {
  const std::vector<std::string> present = stackTasks(display);
  return !tasks.empty() && std::all_of(tasks.begin(), tasks.end(), [&](const std::string& task) {
    return std::find(present.begin(), present.end(), task) != present.end();
  });
}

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
