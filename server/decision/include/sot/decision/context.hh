// What the states of the decision machine share: the options, the record, the coshell client
// and the planner, the robot's clock, and what one state hands on to the next.
#pragma once

#include <sot/client/coshell_client.hh>
#include <sot/decision/options.hh>
#include <sot/decision/record.hh>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::decision {

// What stops the machine in the FAILED state; what() is the whole story.
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The coshell could not be reached by a call that only reads: the machine steps the state again
// until it is reached, for MachineOptions::reconnectTimeout at most.
class Unreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command that changes the robot was sent and the connection failed: whether it arrived is not
// known. The state checks the robot before it sends it again.
class FateUnknown : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The planner's object reference; defined where it is used, so that the public headers need no
// generated stubs.
struct PlannerReference;

// The tasks a script pushes (`sot.push NAME` lines), in order.
std::vector<std::string> pushedTasks(const std::string& script);
// The tasks of a stack as `sot.display` lists them ("  1. taskLegs: 36 rows, …"), in order.
std::vector<std::string> stackTasks(const std::string& display);
// Whether the stack `display` lists has every task of `tasks` (none: false).
bool stackHas(const std::string& display, const std::vector<std::string>& tasks);

struct PlanarPose {
  double x = 0, y = 0, yaw = 0;  // m, m, rad
};

struct Context {
  Context(const MachineOptions& options, Record& record);
  ~Context();

  // The coshell's answer to `text`, a command that changes something; throws Failure naming the
  // command when it fails, FateUnknown when the connection fails.
  std::string command(const std::string& text);
  // The same for a command that only reads (engine.time, sot.display): Unreachable when the
  // connection fails.
  std::string read(const std::string& text);
  // Throws Failure naming the signal, Unreachable when the connection fails.
  std::vector<double> readVector(const std::string& signal);
  // s: engine.time (ticks) times dt; recorded, it is the time of the next transition.
  double robotTime();

  const MachineOptions& options;
  Record& record;
  const std::string plannerName;                 // "sot/planner", for messages
  std::optional<client::CoshellClient> coshell;  // made by STARTING
  double dt = 0;                                 // s per tick, read by STARTING
  std::unique_ptr<PlannerReference> planner;     // found by STARTING

  // Handed on from one state to the next.
  PlanarPose robotStart, person;  // read by STARTING
  std::string goal;               // where the walk ends, described for messages (PLANNING)
  double walkStart = 0;           // s of robot time once PLANNING has sent the steps
};

}  // namespace sot::decision
