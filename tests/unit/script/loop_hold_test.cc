// While a control loop owns the engine, one call may compute at most 3 ms: the limit counts the
// thread's computation, so a call that waits (as a preempted one does) is not stopped half-way,
// and one that computes is stopped at the line it reached.
#include "script_fixture.hh"

#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <chrono>

namespace sot::script::test {
namespace {

class LoopHoldTest : public ScriptTest {};

TEST_F(LoopHoldTest, WaitingIsNotComputingButComputingIsStopped) {
  interpreter.runText("loadPlugin sot-test-entities\nnew AllTypes a");
  graph::Engine::LoopOwnership owner(engine);
  // 12 ms of waiting in one call: four times the limit of wall time, none of computation.
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(interpreter.runText("a.pause 4\na.pause 4\na.pause 4\na.echo done"), "done\n");
  EXPECT_GE(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(12));
  // Some 100 ms of multiplications: the next line is not run.
  try {
    interpreter.runText("a.scale 1 200000000\na.echo not reached");
    ADD_FAILURE() << "a call computing 100 ms was let through";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("held the control loop for more than 3 ms"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("not reached"), std::string::npos);
  }
}

}  // namespace
}  // namespace sot::script::test
