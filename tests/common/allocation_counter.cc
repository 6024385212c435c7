#include "allocation_counter.hh"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> counter{0};
}

namespace sot::test {
long allocationCount() { return counter.load(std::memory_order_relaxed); }
}  // namespace sot::test

// Kept out of line in their own file so that no caller sees malloc/free behind new/delete.
void* operator new(std::size_t size) {
  counter.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
