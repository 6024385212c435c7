// TracerRing: the Tracer's recorded rows, a ring of `capacity` rows of `width` doubles that keeps
// the last rows pushed. Row k (counting every row ever pushed from 0) is kept in slot
// k % capacity until row k + capacity is pushed onto it.
//
// Thread safety: one thread pushes (the tick), any number read at the same time (the dump
// writers). The values are stored and loaded through std::atomic_ref, so that reading while a
// row is pushed is no data race, and `read` tells, seqlock-style, whether the pusher has come
// round onto the row while it was copied: a reader never waits for the pusher nor the pusher for
// a reader. `push` allocates nothing: the storage is allocated and zeroed (its pages touched) by
// the constructor. `rowsPushed` and `rowsKept` are for the pushing thread, or one synchronised
// with it.
#pragma once

#include <atomic>
#include <span>
#include <vector>

namespace sot::core {

class TracerRing {
 public:
  // width ≥ 1, capacity ≥ 1.
  TracerRing(long width, long capacity);

  long width() const { return width_; }
  long capacity() const { return capacity_; }
  long rowsPushed() const { return rowsBegun_.load(std::memory_order_relaxed); }
  // The rows still in the ring: the last min(rowsPushed, capacity).
  long rowsKept() const;

  // Pushes row number rowsPushed(): `values` holds `width` of them.
  void push(std::span<const double> values);
  // Copies row `row` (one already pushed) into `out`, which holds `width` values; false if the
  // pusher has come round onto it, before or during the copy, so that `out` may not be that row.
  bool read(long row, std::span<double> out) const;

 private:
  long width_;
  long capacity_;
  // Slot after slot, `width_` values each. Mutable because atomic_ref needs a non-const object
  // even to load.
  mutable std::vector<double> values_;
  // 1 + the number of the last row whose push has begun: once a reader's copy of row k is done,
  // rowsBegun_ ≤ k + capacity means that row k + capacity had not begun to overwrite it.
  std::atomic<long> rowsBegun_{0};
};

}  // namespace sot::core
