#include "decision_machine.hh"

#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include "PathPlanner.hh"

#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

namespace sot::decision {

namespace {

// What stops the machine in the FAILED state; what() is the whole story.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Between two readings of the robot's clock while waiting for the next poll.
constexpr std::chrono::milliseconds kClockInterval{50};

std::string fixed(double x, int digits = 3) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

std::string describePose(double x, double y, double yawRadians) {
  return "(" + fixed(x) + ", " + fixed(y) + ", " + fixed(yawRadians * 180 / std::numbers::pi, 1) + "°)";
}

std::string lineOf(const std::string& text, int number) {
  std::istringstream in(text);
  std::string line;
  for (int i = 0; i < number && std::getline(in, line); ++i) {
  }
  const std::size_t first = line.find_first_not_of(" \t");
  const std::size_t last = line.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : line.substr(first, last - first + 1);
}

// The first line that is more than blanks and a comment.
int firstCommandLine(const std::string& text) {
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string code = line.substr(0, line.find('#'));
    if (code.find_first_not_of(" \t\r") != std::string::npos) return number;
  }
  return 1;
}

// The coshell names the script "<coshell>" and its lines from 1 ("<coshell>:3: unknown entity…",
// the prefix left out when the script has one line); the message names the file and quotes the line.
std::string scriptFailure(const std::string& path, const std::string& text, std::string message) {
  static const std::string prefix = "<coshell>:";
  const std::size_t at = message.find(prefix);
  const std::size_t digits = at == std::string::npos ? 0 : at + prefix.size();
  const std::size_t end = at == std::string::npos ? 0 : message.find_first_not_of("0123456789", digits);
  int line = 0;
  if (at != std::string::npos && end != std::string::npos && end > digits && message.compare(end, 2, ": ") == 0) {
    line = std::stoi(message.substr(digits, end - digits));
  } else {
    line = firstCommandLine(text);
    message = "<coshell>:" + std::to_string(line) + ": " + message;
  }
  for (std::size_t at; (at = message.find("<coshell>")) != std::string::npos;) message.replace(at, 9, path);
  return "the interaction script failed at `" + lineOf(text, line) + "`: " + message;
}

PathPlanner::FirstFoot idlFoot(FirstFoot f) {
  switch (f) {
    case FirstFoot::Right:
      return PathPlanner::RIGHT;
    case FirstFoot::Left:
      return PathPlanner::LEFT;
    case FirstFoot::Auto:
      break;
  }
  return PathPlanner::AUTO;
}

}  // namespace

DecisionMachine::DecisionMachine(MachineOptions options, Record& record)
    : options_(std::move(options)), record_(record) {}

void DecisionMachine::run(std::stop_token stop) {
  try {
    runStates(stop);
  } catch (const std::exception& error) {
    record_.enter(State::Failed, error.what());
  }
  if (stop.stop_requested()) {
    std::cout << "sot-decision: stopped in " << stateName(record_.snapshot().state) << std::endl;
    return;
  }
  std::cout << "sot-decision: finished in " << stateName(record_.snapshot().state) << "; transitions:\n"
            << record_.report() << std::flush;
}

std::string DecisionMachine::command(const std::string& text) {
  try {
    return coshell_->runAndRead(text);
  } catch (const client::CommandError& error) {
    throw Failure("`" + text + "` failed: " + error.what());
  } catch (const client::ConnectionError& error) {
    throw Failure("`" + text + "`: " + error.what());
  }
}

std::vector<double> DecisionMachine::readVector(const std::string& signal) {
  try {
    return coshell_->readVector(signal);
  } catch (const std::exception& error) {
    throw Failure("reading " + signal + " failed: " + error.what());
  }
}

double DecisionMachine::robotTime() {
  const std::string ticks = command("engine.time");
  double seconds = 0;
  try {
    seconds = static_cast<double>(std::stoll(ticks)) * dt_;
  } catch (const std::exception&) {
    throw Failure("`engine.time` answered '" + ticks + "', not a tick count");
  }
  record_.setRobotTime(seconds);
  return seconds;
}

bool DecisionMachine::waitWall(std::stop_token stop, std::chrono::milliseconds duration) {
  std::mutex mutex;
  std::condition_variable_any woken;
  std::unique_lock lock(mutex);
  woken.wait_for(lock, stop, duration, [] { return false; });
  return !stop.stop_requested();
}

void DecisionMachine::runStates(std::stop_token stop) {
  // STARTING: the coshell, the robot's clock, the planner, the poses.
  client::ClientOptions coshellOptions = options_.coshell;
  coshellOptions.reconnectTimeout = options_.connectTimeout;
  coshell_.emplace(coshellOptions);
  const std::string dtText = command("engine.dt");
  try {
    dt_ = std::stod(dtText);
  } catch (const std::exception&) {
    throw Failure("`engine.dt` answered '" + dtText + "', not a number of seconds");
  }
  robotTime();

  CORBA::ORB_var orb = coshell::initOrb(options_.orbArguments);
  const std::string plannerName = coshell::formatNamePath(options_.plannerPath);
  PathPlanner::Planner_var planner;
  const auto deadline = std::chrono::steady_clock::now() + options_.connectTimeout;
  while (CORBA::is_nil(planner)) {
    std::string why;
    try {
      CosNaming::NamingContext_var root = coshell::namingRoot(orb, options_.namingService);
      CORBA::Object_var object = coshell::resolveName(root, options_.plannerPath);
      planner = PathPlanner::Planner::_narrow(object);
      if (CORBA::is_nil(planner)) throw Failure("'" + plannerName + "' in the naming service is not a PathPlanner::Planner");
    } catch (const coshell::CorbaError& error) {
      why = error.what();
    } catch (const CORBA::Exception& error) {
      why = "'" + plannerName + "' does not answer: " + coshell::describe(error);
    }
    if (!why.empty() && std::chrono::steady_clock::now() >= deadline) throw Failure("cannot find the planner: " + why);
    if (!why.empty() && !waitWall(stop, std::chrono::milliseconds(100))) return;
  }

  const std::vector<double> q = readVector(options_.robotStateSignal);
  if (q.size() < 6) {
    throw Failure(options_.robotStateSignal + " has " + std::to_string(q.size()) +
                  " entries, not the robot state [x y z roll pitch yaw …]");
  }
  const PathPlanner::Pose2D start{q[0], q[1], q[5]};
  PathPlanner::Pose2D person{};
  if (options_.person) {
    person = {options_.person->x, options_.person->y, options_.person->yawDegrees * std::numbers::pi / 180};
  } else {
    const std::vector<double> p = readVector(options_.personSignal);
    if (p.size() != 3) {
      throw Failure(options_.personSignal + " has " + std::to_string(p.size()) + " entries, not the person's [x y yaw]");
    }
    person = {p[0], p[1], p[2]};
  }
  record_.enter(State::Planning, "the robot at " + describePose(start.x, start.y, start.yaw) + ", the person at " +
                                     describePose(person.x, person.y, person.yaw) + "; asking " + plannerName);

  // PLANNING: footsteps to stand `distance` in front of the person, sent to the pattern generator.
  PathPlanner::Plan_var plan;
  try {
    plan = planner->planToPerson(start, person, options_.distance, idlFoot(options_.firstFoot));
  } catch (const PathPlanner::PlanningFailed& refused) {
    throw Failure("the planner refused: " + std::string(refused.message.in()));
  } catch (const CORBA::Exception& error) {
    throw Failure("the planner " + plannerName + " failed: " + coshell::describe(error));
  }
  const std::string goal = describePose(plan->goal.x, plan->goal.y, plan->goal.yaw);
  const std::string& pg = options_.patternGenerator;
  if (plan->steps.length() == 0) {
    robotTime();
    record_.enter(State::Switching, "already at " + goal + ": no step to make");
  } else {
    const std::string stepseq = plan->stepseq.in();
    record_.setStepseq(stepseq);
    command(pg + ".parsecmd :stepseq " + stepseq);
    const double walkStart = robotTime();
    double nextPoll = walkStart + options_.pollPeriod;
    record_.enter(State::Walking, std::to_string(plan->steps.length() - 1) + " steps to " + goal + " sent to " + pg);

    // WALKING: pg.inprocess every poll period of robot time.
    const std::string inprocess = pg + ".inprocess";
    while (true) {
      const double now = robotTime();
      if (now >= nextPoll - 1e-9) {
        const std::vector<double> walking = readVector(inprocess);
        record_.countPoll();
        if (walking.size() != 1) throw Failure(inprocess + " has " + std::to_string(walking.size()) + " entries, not 1");
        if (walking[0] == 0) break;
        if (now - walkStart > options_.walkTimeout) {
          throw Failure(inprocess + " is still 1 after " + fixed(now - walkStart, 1) +
                        " s of robot time (the walk timeout is " + fixed(options_.walkTimeout, 1) + " s)");
        }
        while (nextPoll <= now + 1e-9) nextPoll += options_.pollPeriod;
        record_.setMessage("walking to " + goal + ": " + inprocess + " is 1 at " + fixed(now) + " s");
      }
      if (!waitWall(stop, kClockInterval)) return;
    }
    record_.enter(State::Switching, inprocess + " is 0: the walk is over");
  }

  // SWITCHING: the interaction script, whole, so that it takes effect between two ticks.
  try {
    coshell_->runAndRead(options_.scriptText);
  } catch (const client::CommandError& error) {
    throw Failure(scriptFailure(options_.scriptPath, options_.scriptText, error.what()));
  } catch (const client::ConnectionError& error) {
    throw Failure("running the interaction script " + options_.scriptPath + ": " + error.what());
  }
  robotTime();
  record_.enter(State::Interacting, "ran the interaction script " + options_.scriptPath);
}

}  // namespace sot::decision
