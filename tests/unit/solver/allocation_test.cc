#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <random>

#include "sample_stacks.hh"
#include "sot/solver/hierarchical_solver.hh"
#include "sot/solver/reference_solver.hh"

// Eigen allocates with malloc, not operator new, so the count is taken at malloc: every heap
// allocation of the process (operator new included) goes through these, then on to glibc.
#if defined(__SANITIZE_ADDRESS__)
#define SOT_COUNTS_ALLOCATIONS 0
#else
#define SOT_COUNTS_ALLOCATIONS 1
namespace {
std::atomic<long> allocationCount{0};
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* memory);

void* malloc(std::size_t size) noexcept {
  ++allocationCount;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  ++allocationCount;
  return __libc_calloc(count, size);
}
void* realloc(void* memory, std::size_t size) noexcept {
  ++allocationCount;
  return __libc_realloc(memory, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  ++allocationCount;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memory, std::size_t alignment, std::size_t size) noexcept {
  ++allocationCount;
  *memory = __libc_memalign(alignment, size);
  return *memory ? 0 : ENOMEM;
}
void free(void* memory) noexcept { __libc_free(memory); }
}
#endif

namespace sot::solver {
namespace {

TEST(SolverAllocation, CounterSeesAllocations) {
  if (!SOT_COUNTS_ALLOCATIONS) GTEST_SKIP() << "the sanitizer owns malloc";
  const long before = allocationCount;
  const Eigen::VectorXd vector = Eigen::VectorXd::Zero(100);
  const auto* number = new int(3);
  EXPECT_GE(allocationCount - before, 2) << vector.size() << *number;
  delete number;
}

// The reference solver allocates its projectors: proof that allocations made inside the
// solver library are seen.
TEST(SolverAllocation, CounterSeesTheLibrarysAllocations) {
  if (!SOT_COUNTS_ALLOCATIONS) GTEST_SKIP() << "the sanitizer owns malloc";
  std::mt19937 rng(1);
  const test::SampleStack stack = test::hrp2WalkingStack(rng);
  ReferenceSolver solver;
  solver.reserve(36, 36, 4);
  solver.solve(stack.levels(), 0.0);
  const auto levels = stack.levels();
  const long before = allocationCount;
  solver.solve(levels, 0.0);
  EXPECT_GT(allocationCount - before, 4);
}

TEST(SolverAllocation, ReservedSolveAllocatesNothing) {
  if (!SOT_COUNTS_ALLOCATIONS) GTEST_SKIP() << "the sanitizer owns malloc";
  std::mt19937 rng(1);
  const test::SampleStack interaction = test::hrp2InteractionStack(rng);
  const test::SampleStack walking = test::hrp2WalkingStack(rng);
  const auto interactionLevels = interaction.levels();
  const auto walkingLevels = walking.levels();
  const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(36, rng);
  HierarchicalSolver solver;
  solver.reserve(36, 36, 5);
  for (const double damping : {0.0, 1e-3}) {
    for (const Eigen::MatrixXd* w : {static_cast<const Eigen::MatrixXd*>(nullptr), &weight}) {
      for (const auto* levels : {&interactionLevels, &walkingLevels}) {
        const long before = allocationCount;
        const Eigen::VectorXd& velocity = solver.solve(*levels, damping, w);
        const long allocations = allocationCount - before;
        EXPECT_EQ(allocations, 0) << "damping " << damping << (w ? " weighted" : "");
        EXPECT_TRUE(velocity.allFinite());
      }
    }
  }
}

}  // namespace
}  // namespace sot::solver
