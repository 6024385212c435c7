// A steady-state tick of the HRP-2 stack allocates nothing in sot-core: features, tasks and
// the SOT recompute into their buffers, and a started Tracer records into its ring buffer.
// The fast solver's q̇ on that stack is also checked against the reference solver's.
#include "hrp2_stack.hh"

#include <allocation_counter.hh>
#include <sot/core/tools/tracer.hh>

#include <gtest/gtest.h>

namespace sot::core::test {
namespace {

TEST(CoreAllocation, SteadyStateControlAndTracingAllocateNothing) {
  graph::Engine engine;
  Hrp2Stack stack(engine, halfSitting());
  auto& tracer = dynamic_cast<Tracer&>(engine.pool().create("Tracer", "tracer"));
  tracer.runCommand("add", std::vector<std::string>{"sot.control", "qdot"});
  tracer.runCommand("add", std::vector<std::string>{"featureCom.error", "com"});
  tracer.runCommand("add", std::vector<std::string>{"taskFeet.jacobian", "Jfeet"});
  tracer.runCommand("start", {});
  // Warm-up ticks size every buffer.
  for (graph::Time t = 1; t <= 3; ++t) {
    stack.sot.control(t);
    tracer.onTick(t);
  }
  ASSERT_EQ(stack.sot.failure(), "");
  long allocations = 0;
  for (graph::Time t = 4; t <= 50; ++t) {
    sot::test::AllocationScope scope;
    stack.sot.control(t);  // every feature and task is recomputed at a new tick
    tracer.onTick(t);
    allocations += scope.allocations();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(tracer.rowCount(), 50);

  // On this stack the entity's fast solver and its reference solver agree.
  const graph::Vector fast = stack.sot.control(51);
  stack.sot.useSolver(StackOfTasks::SolverKind::Reference);
  EXPECT_LT((stack.sot.control(51) - fast).norm(), 1e-8);
}

}  // namespace
}  // namespace sot::core::test
