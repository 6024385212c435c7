// The decision machine's record: which state it is in, its transitions with the robot's time, and
// what it is doing. Written by the machine's thread, read by the CORBA servant's threads.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace sot::decision {

// Which state the machine is in (Decision::MachineState); each one not final is run by a State.
enum class StateId { Starting, Planning, Walking, Switching, Interacting, Joining, WalkingTogether, Standing, Failed };
const char* stateName(StateId state);

struct Transition {
  StateId from = StateId::Starting, to = StateId::Starting;
  double robotTime = -1;  // s; -1 before the robot's clock was read
  std::string reason;
};

struct Snapshot {
  StateId state = StateId::Starting;
  double robotTime = -1;
  std::string message, stepseq;
  unsigned polls = 0;
  std::vector<Transition> history;
};

class Record {
 public:
  // Records the transition from the current state and prints it.
  void enter(StateId to, std::string reason);
  void setRobotTime(double seconds);
  void setMessage(std::string message);
  void setStepseq(std::string stepseq);
  void countPoll();
  Snapshot snapshot() const;
  // "  t = 1.000 s  STARTING -> PLANNING: …" per transition.
  std::string report() const;

 private:
  mutable std::mutex mutex_;
  Snapshot now_;
};

}  // namespace sot::decision
