#include <sot/decision/record.hh>

#include <cstdio>
#include <iostream>

namespace sot::decision {
namespace {

std::string line(const Transition& t) {
  char time[32];
  std::snprintf(time, sizeof time, "%.3f s", t.robotTime);
  return std::string("t = ") + time + "  " + stateName(t.from) + " -> " + stateName(t.to) + ": " + t.reason;
}

}  // namespace

const char* stateName(StateId state) {
  switch (state) {
    case StateId::Starting: return "STARTING";
    case StateId::Planning: return "PLANNING";
    case StateId::Walking: return "WALKING";
    case StateId::Switching: return "SWITCHING";
    case StateId::Interacting: return "INTERACTING";
    case StateId::Joining: return "JOINING";
    case StateId::WalkingTogether: return "WALKING_TOGETHER";
    case StateId::Standing: return "STANDING";
    case StateId::Failed: return "FAILED";
  }
  return "?";
}

void Record::enter(StateId to, std::string reason) {
  std::lock_guard lock(mutex_);
  Transition t{now_.state, to, now_.robotTime, std::move(reason)};
  std::cout << "sot-decision: " << line(t) << std::endl;
  now_.state = to;
  now_.message = t.reason;
  now_.history.push_back(std::move(t));
}

void Record::setRobotTime(double seconds) {
  std::lock_guard lock(mutex_);
  now_.robotTime = seconds;
}

void Record::setMessage(std::string message) {
  std::lock_guard lock(mutex_);
  now_.message = std::move(message);
}

void Record::setStepseq(std::string stepseq) {
  std::lock_guard lock(mutex_);
  now_.stepseq = std::move(stepseq);
}

void Record::countPoll() {
  std::lock_guard lock(mutex_);
  ++now_.polls;
}

Snapshot Record::snapshot() const {
  std::lock_guard lock(mutex_);
  return now_;
}

std::string Record::report() const {
  std::lock_guard lock(mutex_);
  std::string text;
  for (const Transition& t : now_.history) text += "  " + line(t) + "\n";
  return text;
}

}  // namespace sot::decision
