// TracerRing alone: it keeps the last `capacity` rows, tells a reader whether the pusher came
// round onto the row it read, and pushes without allocating.
#include <sot/core/tools/tracer_ring.hh>

#include <allocation_counter.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace sot::core::test {
namespace {

// Row k as these tests push it: (k, -k).
void pushRow(TracerRing& ring, long k) {
  const double values[] = {static_cast<double>(k), static_cast<double>(-k)};
  ring.push(values);
}

TEST(TracerRing, KeepsTheLastCapacityRows) {
  TracerRing ring(2, 3);
  EXPECT_EQ(ring.width(), 2);
  EXPECT_EQ(ring.capacity(), 3);
  EXPECT_EQ(ring.rowsKept(), 0);
  pushRow(ring, 0);
  pushRow(ring, 1);
  EXPECT_EQ(ring.rowsPushed(), 2);
  EXPECT_EQ(ring.rowsKept(), 2);
  for (long k = 2; k < 5; ++k) pushRow(ring, k);
  EXPECT_EQ(ring.rowsPushed(), 5);
  EXPECT_EQ(ring.rowsKept(), 3);

  std::vector<double> row(2);
  for (long k = 2; k < 5; ++k) {
    ASSERT_TRUE(ring.read(k, row)) << "row " << k;
    EXPECT_EQ(row, (std::vector<double>{static_cast<double>(k), static_cast<double>(-k)}));
  }
}

TEST(TracerRing, AReadOfARowThePusherCameRoundOntoFails) {
  TracerRing ring(2, 2);
  pushRow(ring, 0);
  pushRow(ring, 1);
  std::vector<double> row(2);
  EXPECT_TRUE(ring.read(0, row));
  pushRow(ring, 2);  // into row 0's slot
  EXPECT_FALSE(ring.read(0, row));
  EXPECT_TRUE(ring.read(1, row));
  EXPECT_TRUE(ring.read(2, row));
  EXPECT_EQ(row, (std::vector<double>{2, -2}));
  for (long k = 3; k < 5; ++k) pushRow(ring, k);
  EXPECT_FALSE(ring.read(1, row));
  EXPECT_FALSE(ring.read(2, row));
}

// A reader copying the oldest row kept, the slot the pusher writes next, while rows are pushed:
// every read that succeeds holds one row whole, never part of the row pushed onto it.
TEST(TracerRing, AReadThatSucceedsWhilePushingHoldsOneWholeRow) {
  constexpr long kWidth = 64, kCapacity = 4, kRows = 200000;
  TracerRing ring(kWidth, kCapacity);
  std::atomic<long> published{0};  // rows pushed, as the reader may know them
  std::thread pusher([&] {
    std::vector<double> values(kWidth);
    for (long k = 0; k < kRows; ++k) {
      std::fill(values.begin(), values.end(), static_cast<double>(k));
      ring.push(values);
      published.store(k + 1, std::memory_order_release);
    }
  });
  std::vector<double> row(kWidth);
  long wholeReads = 0, failedReads = 0;
  std::string tornRead;  // the first read that succeeded without holding one whole row
  for (long pushed; tornRead.empty() && (pushed = published.load(std::memory_order_acquire)) < kRows;) {
    if (pushed < kCapacity) continue;
    const long oldest = pushed - kCapacity;
    if (!ring.read(oldest, row)) {
      ++failedReads;
      continue;
    }
    ++wholeReads;
    const auto wrong = std::find_if(row.begin(), row.end(), [&](double v) { return v != static_cast<double>(oldest); });
    if (wrong != row.end()) {
      tornRead = "row " + std::to_string(oldest) + " holds " + std::to_string(*wrong) + " at " +
                 std::to_string(wrong - row.begin());
    }
  }
  pusher.join();
  EXPECT_EQ(tornRead, "");
  std::cout << wholeReads << " whole reads, " << failedReads << " reads overtaken by the pusher\n";
}

TEST(TracerRing, PushingAndReadingAllocateNothing) {
  TracerRing ring(61, 100);
  std::vector<double> values(61, 1.0), row(61);
  sot::test::AllocationScope scope;
  for (long k = 0; k < 1000; ++k) {  // ten times round
    values[0] = static_cast<double>(k);
    ring.push(values);
  }
  ASSERT_TRUE(ring.read(999, row));
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_EQ(row[0], 999);
}

}  // namespace
}  // namespace sot::core::test
