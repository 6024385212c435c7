// Counts heap allocations of the whole process (operator new is replaced when this library is
// linked), so tests and benchmarks can assert that a code path allocates nothing.
#pragma once

namespace sot::test {

long allocationCount();

// Allocations made while one of these lives.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  long allocations() const { return allocationCount() - start_; }

 private:
  long start_;
};

}  // namespace sot::test
