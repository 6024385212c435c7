// The decision machine's transition table: one next state per (state, outcome), every state
// reachable from STARTING, FAILED reachable from every state that runs, and an object for each
// state that is not final.
#include <sot/decision/state_table.hh>

#include <sot/decision/context.hh>
#include <sot/decision/interacting_state.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sot::decision {
namespace {

constexpr StateId kAllStates[] = {StateId::Starting,        StateId::Planning,    StateId::Walking,
                                  StateId::Switching,       StateId::Interacting, StateId::Joining,
                                  StateId::WalkingTogether, StateId::Standing,    StateId::Failed};

TEST(DecisionStateTableTest, EachStateAndOutcomeHasOneNextState) {
  std::map<std::pair<StateId, Outcome>, int> rows;
  for (const TransitionRow& row : transitionTable()) ++rows[{row.from, row.outcome}];
  for (const auto& [key, count] : rows) {
    EXPECT_EQ(count, 1) << stateName(key.first) << " outcome " << static_cast<int>(key.second);
  }
  EXPECT_EQ(rows.size(), transitionTable().size());
}

TEST(DecisionStateTableTest, TheCaseStudyGoesFromStartingToInteracting) {
  EXPECT_EQ(nextState(StateId::Starting, Outcome::Ready), StateId::Planning);
  EXPECT_EQ(nextState(StateId::Planning, Outcome::StepsSent), StateId::Walking);
  EXPECT_EQ(nextState(StateId::Planning, Outcome::NoStepToMake), StateId::Switching);
  EXPECT_EQ(nextState(StateId::Walking, Outcome::WalkOver), StateId::Switching);
  EXPECT_EQ(nextState(StateId::Switching, Outcome::ScriptRan), StateId::Interacting);
  EXPECT_EQ(transitionTable().size(), 18u);
}

// A decision server started again mid-run carries on from where the robot is.
TEST(DecisionStateTableTest, AStartInTheMiddleOfTheRunCarriesOn) {
  EXPECT_EQ(nextState(StateId::Starting, Outcome::WalkUnderWay), StateId::Walking);
  EXPECT_EQ(nextState(StateId::Starting, Outcome::AlreadyInteracting), StateId::Interacting);
}

// What STARTING looks for in the stack to tell the interaction is in place already.
TEST(DecisionStateTableTest, TheTasksAScriptPushesAreFoundInIt) {
  EXPECT_EQ(pushedTasks("sot.clear\nsot.push taskJl  # the limits\n  sot.push taskForce\n# sot.push old\n"
                        "sot.push a b\nsot2.push taskB\nsot.pushed x\n"),
            (std::vector<std::string>{"taskJl", "taskForce", "taskB"}));
  EXPECT_TRUE(pushedTasks("").empty());
  const std::string display =
      "sot: 3 tasks, highest priority first (36 joints, fast solver)\n  1. taskJl: 36 rows, |e| = 0\n"
      "  2. taskForce: 6 rows, |e| = 0.25\n  10. taskPosture: 30 rows, |e| not computed yet\n";
  EXPECT_EQ(stackTasks(display), (std::vector<std::string>{"taskJl", "taskForce", "taskPosture"}));
  EXPECT_TRUE(stackTasks("sot: 0 tasks\n").empty());
  EXPECT_TRUE(stackHas(display, {"taskForce", "taskJl"}));
  EXPECT_FALSE(stackHas(display, {"taskForce", "taskForceLH"}));
  EXPECT_FALSE(stackHas(display, {}));
}

TEST(DecisionStateTableTest, EveryStateIsReachableFromStarting) {
  std::set<StateId> reached{StateId::Starting};
  std::vector<StateId> toVisit{StateId::Starting};
  while (!toVisit.empty()) {
    const StateId from = toVisit.back();
    toVisit.pop_back();
    for (const TransitionRow& row : transitionTable()) {
      if (row.from == from && reached.insert(row.to).second) toVisit.push_back(row.to);
    }
  }
  for (StateId state : kAllStates) EXPECT_TRUE(reached.contains(state)) << stateName(state);
}

TEST(DecisionStateTableTest, EveryRunningStateCanFail) {
  for (StateId state : kAllStates) {
    if (isFinal(state)) continue;
    EXPECT_EQ(nextState(state, Outcome::Failed), StateId::Failed) << stateName(state);
  }
}

TEST(DecisionStateTableTest, StandingAndFailedAreTheFinalStates) {
  std::vector<StateId> finals;
  std::ranges::copy_if(kAllStates, std::back_inserter(finals), isFinal);
  EXPECT_EQ(finals, (std::vector<StateId>{StateId::Standing, StateId::Failed}));
  EXPECT_THROW(nextState(StateId::Failed, Outcome::Failed), std::logic_error);
  EXPECT_THROW(nextState(StateId::Interacting, Outcome::Ready), std::logic_error);
}

TEST(DecisionStateTableTest, WithoutAWalkingTogetherScriptTheMachineStopsInInteracting) {
  MachineOptions alone, together;
  together.togetherText = "pg.parsecmd :velocity on\n";
  EXPECT_TRUE(stopsIn(StateId::Interacting, alone));
  EXPECT_FALSE(stopsIn(StateId::Interacting, together));
  for (StateId state : kAllStates) {
    if (state != StateId::Interacting) {
      EXPECT_EQ(stopsIn(state, alone), isFinal(state)) << stateName(state);
    }
    EXPECT_EQ(stopsIn(state, together), isFinal(state)) << stateName(state);
  }
  EXPECT_EQ(nextState(StateId::Interacting, Outcome::PersonLeads), StateId::Joining);
  EXPECT_EQ(nextState(StateId::Joining, Outcome::ScriptRan), StateId::WalkingTogether);
  EXPECT_EQ(nextState(StateId::WalkingTogether, Outcome::WalkOver), StateId::Standing);
  EXPECT_EQ(nextState(StateId::Starting, Outcome::TogetherUnderWay), StateId::WalkingTogether);
}

TEST(DecisionStateTableTest, ThePullIsTheLargestHorizontalForce) {
  EXPECT_DOUBLE_EQ(horizontalPull({{3, 4, 100, 9, 9, 9}, {0, -2, 0, 0, 0, 0}}), 5.0);  // vertical ignored
  EXPECT_DOUBLE_EQ(horizontalPull({}), 0.0);
}

TEST(DecisionStateTableTest, AStateThatRunsHasAnObjectAndAFinalOneHasNone) {
  const MachineOptions options;
  for (StateId state : kAllStates) {
    EXPECT_EQ(makeState(state, options) == nullptr, isFinal(state)) << stateName(state);
  }
}

TEST(DecisionStateTableTest, AnOutcomeWithoutARowIsALogicError) {
  EXPECT_THROW(nextState(StateId::Walking, Outcome::ScriptRan), std::logic_error);
  EXPECT_THROW(nextState(StateId::Starting, Outcome::WalkOver), std::logic_error);
}

}  // namespace
}  // namespace sot::decision
