// What the decision machine did: its state, its transitions with the robot's time, and what it
// is doing. Written by the machine's thread, read by the CORBA servant's threads.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace sot::decision {

enum class State { Starting, Planning, Walking, Switching, Interacting, Failed };
const char* stateName(State state);

struct Transition {
  State from = State::Starting, to = State::Starting;
  double robotTime = -1;  // s; -1 before the robot's clock was read
  std::string reason;
};

struct Snapshot {
  State state = State::Starting;
  double robotTime = -1;
  std::string message, stepseq;
  unsigned polls = 0;
  std::vector<Transition> history;
};

class Record {
 public:
  // Records the transition from the current state and prints it.
  void enter(State to, std::string reason);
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
