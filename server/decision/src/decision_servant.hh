// The Decision::DecisionServer servant: the machine's record, as IDL types.
#pragma once

#include <sot/decision/record.hh>

#include "Decision.hh"

namespace sot::decision {

class DecisionServant final : public POA_Decision::DecisionServer {
 public:
  explicit DecisionServant(const Record& record) : record_(record) {}
  Decision::StatusReport* status() override;
  Decision::TransitionSequence* history() override;

 private:
  const Record& record_;
};

}  // namespace sot::decision
