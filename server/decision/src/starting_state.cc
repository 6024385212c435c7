#include <sot/decision/context.hh>
#include <sot/decision/starting_state.hh>

#include "planner_reference.hh"
#include "text.hh"

#include <sot/coshell/orb.hh>

#include <algorithm>
#include <numbers>
#include <sstream>

namespace sot::decision {

void StartingState::enter(Context& context) {
  const MachineOptions& options = context.options;
  client::ClientOptions coshellOptions = options.coshell;
  coshellOptions.reconnectTimeout = options.connectTimeout;
  context.coshell.emplace(coshellOptions);
  // The first contact is bounded by the connect timeout alone (the client waits that long).
  std::string dtText;
  try {
    dtText = context.read("engine.dt");
    context.robotTime();
  } catch (const Unreachable& error) {
    throw Failure(error.what());
  }
  try {
    context.dt = std::stod(dtText);
  } catch (const std::exception&) {
    throw Failure("`engine.dt` answered '" + dtText + "', not a number of seconds");
  }
  orb_ = coshell::initOrb(options.orbArguments);
  deadline_ = std::chrono::steady_clock::now() + options.connectTimeout;
}

std::optional<Finished> StartingState::step(Context& context) {
  const MachineOptions& options = context.options;
  std::string why;
  try {
    context.planner = std::make_unique<PlannerReference>(PlannerReference{orb_, findPlanner(orb_, context), {}});
  } catch (const coshell::CorbaError& error) {
    why = error.what();
  }
  if (!why.empty()) {
    if (std::chrono::steady_clock::now() >= deadline_) throw Failure("cannot find the planner: " + why);
    return std::nullopt;
  }

  const std::vector<double> q = context.readVector(options.robotStateSignal);
  if (q.size() < 6) {
    throw Failure(options.robotStateSignal + " has " + std::to_string(q.size()) +
                  " entries, not the robot state [x y z roll pitch yaw …]");
  }
  context.robotStart = {q[0], q[1], q[5]};
  if (options.person) {
    context.person = {options.person->x, options.person->y, options.person->yawDegrees * std::numbers::pi / 180};
  } else {
    const std::vector<double> p = context.readVector(options.personSignal);
    if (p.size() != 3) {
      throw Failure(options.personSignal + " has " + std::to_string(p.size()) + " entries, not the person's [x y yaw]");
    }
    context.person = {p[0], p[1], p[2]};
  }
  const PlanarPose& start = context.robotStart;
  const PlanarPose& person = context.person;

  // Started again mid-run: a walk already sent is watched, not sent twice; an interaction already
  // in place is left as it is. These are questions only: what cannot be read here (no pg, no sot)
  // is reported by the state that uses it, with its command.
  const auto probe = [&](auto read) {
    try {
      return read();
    } catch (const Failure&) {
      return decltype(read()){};
    }
  };
  // The walking-together scripts' tasks first: their walk is pg's too, but not one to watch as the
  // walk to the person.
  if (const std::vector<std::string> together = pushedTasks(options.togetherText); !together.empty()) {
    if (stackHas(probe([&] { return context.read("sot.display"); }), together)) {
      return Finished{Outcome::TogetherUnderWay,
                      "the walking-together scripts' tasks are in the stack already: watching the walk together"};
    }
  }
  const std::string inprocess = options.patternGenerator + ".inprocess";
  const std::vector<double> walking = probe([&] { return context.readVector(inprocess); });
  if (walking.size() == 1 && walking[0] != 0) {
    context.goal = "the end of the walk under way";
    context.walkStart = context.robotTime();
    return Finished{Outcome::WalkUnderWay, inprocess + " is 1: a walk is under way, from " +
                                               describePose(start.x, start.y, start.yaw) + "; watching it"};
  }
  const std::vector<std::string> tasks = pushedTasks(options.scriptText);
  if (!tasks.empty()) {
    if (stackHas(probe([&] { return context.read("sot.display"); }), tasks)) {
      return Finished{Outcome::AlreadyInteracting,
                      "the interaction script's tasks are in the stack already: nothing to send"};
    }
  }
  return Finished{Outcome::Ready, "the robot at " + describePose(start.x, start.y, start.yaw) + ", the person at " +
                                      describePose(person.x, person.y, person.yaw) + "; asking " + context.plannerName};
}

}  // namespace sot::decision
