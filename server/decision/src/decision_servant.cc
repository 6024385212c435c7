#include "decision_servant.hh"

namespace sot::decision {
namespace {

Decision::MachineState idlState(StateId s) {
  switch (s) {
    case StateId::Starting: return Decision::STARTING;
    case StateId::Planning: return Decision::PLANNING;
    case StateId::Walking: return Decision::WALKING;
    case StateId::Switching: return Decision::SWITCHING;
    case StateId::Interacting: return Decision::INTERACTING;
    case StateId::Joining: return Decision::JOINING;
    case StateId::WalkingTogether: return Decision::WALKING_TOGETHER;
    case StateId::Standing: return Decision::STANDING;
    case StateId::Failed: return Decision::FAILED;
  }
  return Decision::FAILED;
}

}  // namespace

Decision::StatusReport* DecisionServant::status() {
  const Snapshot now = record_.snapshot();
  auto* report = new Decision::StatusReport;
  report->state = idlState(now.state);
  report->stateName = CORBA::string_dup(stateName(now.state));
  report->robotTime = now.robotTime;
  report->message = CORBA::string_dup(now.message.c_str());
  report->stepseq = CORBA::string_dup(now.stepseq.c_str());
  report->polls = now.polls;
  return report;
}

Decision::TransitionSequence* DecisionServant::history() {
  const Snapshot now = record_.snapshot();
  auto* history = new Decision::TransitionSequence;
  history->length(static_cast<CORBA::ULong>(now.history.size()));
  for (std::size_t i = 0; i < now.history.size(); ++i) {
    const Transition& t = now.history[i];
    Decision::Transition& out = (*history)[static_cast<CORBA::ULong>(i)];
    out.from = idlState(t.from);
    out.to = idlState(t.to);
    out.robotTime = t.robotTime;
    out.reason = CORBA::string_dup(t.reason.c_str());
  }
  return history;
}

}  // namespace sot::decision
