// The writer thread and its ring: every row arrives, once, in order, whatever the two sides'
// speeds (a ring of the least size, so that the loop waits for room over and over); a
// downstream sink that refuses or throws stops the loop's side without a deadlock.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "pera/sim/row_ring.hpp"
#include "pera/sim/threaded_row_sink.hpp"

namespace pera::sim {
namespace {

constexpr std::size_t kCols = 3;

// Row r holds (r, r + 0.5, -r): which row it is can be read back from any value.
std::vector<double> row_of(long r) {
  const double x = static_cast<double>(r);
  return {x, x + 0.5, -x};
}

// Keeps what it gets; `refuse_at`: the row it says no to; `throw_at`: the row it throws at;
// `slow`: sleeps a little every 50 rows, so that the ring fills up.
class Collector final : public RowSink {
 public:
  long refuse_at = -1, throw_at = -1;
  bool slow = false;
  std::vector<double> values;
  bool add_row(const double* row, std::size_t cols) override {
    const long r = static_cast<long>(values.size() / cols);
    if (r == throw_at) throw std::runtime_error("the disk went away");
    if (r == refuse_at) return false;
    if (slow && r % 50 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    values.insert(values.end(), row, row + cols);
    return true;
  }
};

// The smallest ring (RowRing's least capacity, 64 rows): the producer fills it within a few
// microseconds, so both the full-ring wait and the consumer's sleep are taken many times.
constexpr std::size_t kSmallRing = 1;

TEST(ThreadedRowSink, EveryRowArrivesInOrderThroughASmallRing) {
  for (const bool slow : {false, true}) {
    Collector downstream;
    downstream.slow = slow;
    const long rows = 20000;
    {
      ThreadedRowSink sink(downstream, kCols, kSmallRing);
      for (long r = 0; r < rows; ++r) ASSERT_TRUE(sink.add_row(row_of(r).data(), kCols));
      sink.finish();
      EXPECT_FALSE(sink.failed());
      EXPECT_EQ(sink.timing().rows, rows);
      EXPECT_GE(sink.timing().writer_cpu_s, 0.0);
      // The slow consumer makes the loop wait: the wait is measured, not zero.
      if (slow) {
        EXPECT_GT(sink.timing().loop_waited_s, 0.0);
      }
    }
    ASSERT_EQ(downstream.values.size(), static_cast<std::size_t>(rows) * kCols);
    for (long r = 0; r < rows; ++r) {
      const std::vector<double> want = row_of(r);
      for (std::size_t c = 0; c < kCols; ++c) {
        ASSERT_EQ(downstream.values[static_cast<std::size_t>(r) * kCols + c], want[c])
            << "row " << r << " column " << c << (slow ? " (slow writer)" : "");
      }
    }
  }
}

// A refusal (the file writer's answer to a full disk) comes back to the loop as false, a
// bounded number of rows later: at most what the ring held then, plus the row being handed.
TEST(ThreadedRowSink, ARefusalStopsTheLoopSideWithoutADeadlock) {
  Collector downstream;
  downstream.refuse_at = 1000;
  ThreadedRowSink sink(downstream, kCols, kSmallRing);
  long accepted = 0;
  for (long r = 0; r < 100000; ++r) {
    if (!sink.add_row(row_of(r).data(), kCols)) break;
    ++accepted;
  }
  sink.finish();
  EXPECT_TRUE(sink.failed());
  EXPECT_EQ(downstream.values.size(), 1000u * kCols);  // nothing handed after the refusal
  EXPECT_LT(accepted, 100000);
  EXPECT_GE(accepted, 1000);
}

TEST(ThreadedRowSink, AnExceptionInTheWriterIsKeptAndStopsTheLoopSide) {
  Collector downstream;
  downstream.throw_at = 10;
  ThreadedRowSink sink(downstream, kCols, kSmallRing);
  bool refused = false;
  for (long r = 0; r < 100000 && !refused; ++r) refused = !sink.add_row(row_of(r).data(), kCols);
  sink.finish();
  EXPECT_TRUE(refused);
  EXPECT_TRUE(sink.failed());
  EXPECT_EQ(sink.error(), "the disk went away");
}

TEST(ThreadedRowSink, ARowOfAnotherWidthIsAProgrammersError) {
  Collector downstream;
  ThreadedRowSink sink(downstream, kCols);
  const double row[4] = {1, 2, 3, 4};
  EXPECT_THROW(sink.add_row(row, 4), std::invalid_argument);
  sink.finish();
  sink.finish();  // idempotent
  EXPECT_TRUE(downstream.values.empty());
}

// The ring alone, across a wrap: take() gives contiguous stretches that end at the ring's end.
TEST(RowRing, TakesContiguousStretchesAcrossTheWrap) {
  RowRing ring(kCols, 64);
  ASSERT_EQ(ring.capacity(), 64u);
  for (long r = 0; r < 50; ++r) ring.push(row_of(r).data());
  const double* first = nullptr;
  ASSERT_EQ(ring.take(&first), 50u);
  ring.release(50);
  for (long r = 50; r < 100; ++r) ring.push(row_of(r).data());  // 14 before the end, 36 after
  ASSERT_EQ(ring.take(&first), 14u);
  EXPECT_EQ(first[0], 50.0);
  ring.release(14);
  ASSERT_EQ(ring.take(&first), 36u);
  EXPECT_EQ(first[0], 64.0);
  ring.release(36);
  ring.close();
  EXPECT_EQ(ring.take(&first), 0u);
}

}  // namespace
}  // namespace pera::sim
