#include <sot/core/tools/tracer_ring.hh>

#include <algorithm>
#include <cstddef>

namespace sot::core {

// A lock-free atomic_ref is a plain load or store: no lock to wait for, nothing allocated.
static_assert(std::atomic_ref<double>::is_always_lock_free);

TracerRing::TracerRing(long width, long capacity)
    : width_(width), capacity_(capacity), values_(static_cast<std::size_t>(width * capacity), 0.0) {}

long TracerRing::rowsKept() const { return std::min(rowsPushed(), capacity_); }

void TracerRing::push(std::span<const double> values) {
  const long row = rowsBegun_.load(std::memory_order_relaxed);
  rowsBegun_.store(row + 1, std::memory_order_relaxed);
  // Orders the store above before the values' stores: a reader that loads one of the values
  // below also sees that this row has begun.
  std::atomic_thread_fence(std::memory_order_release);
  double* slot = values_.data() + (row % capacity_) * width_;
  for (long i = 0; i < width_; ++i) std::atomic_ref<double>(slot[i]).store(values[i], std::memory_order_relaxed);
}

bool TracerRing::read(long row, std::span<double> out) const {
  double* slot = values_.data() + (row % capacity_) * width_;
  for (long i = 0; i < width_; ++i) out[i] = std::atomic_ref<double>(slot[i]).load(std::memory_order_relaxed);
  // Pairs with push's release fence: had a value come from a row pushed onto this one, its
  // rowsBegun_ store is seen below.
  std::atomic_thread_fence(std::memory_order_acquire);
  return rowsBegun_.load(std::memory_order_relaxed) <= row + capacity_;
}

}  // namespace sot::core
