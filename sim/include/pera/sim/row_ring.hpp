// A bounded single-producer single-consumer ring of rows of doubles: the loop puts each recorded
// row in it and a writer thread takes them out (threaded_row_sink.hpp). Its memory is allocated
// once, when it is made; a row is copied in and out, nothing is allocated per row.
//
// The two sides meet only through two counters (rows put in, rows taken out), each written by
// one side, with release/acquire order: a row's values are visible to the consumer before the
// counter that says they are there. A side with nothing to do sleeps on the other's counter
// (C++20 atomic wait); the producer wakes the consumer only every kWakeEvery rows and at close,
// so that a consumer that keeps up does not cost a system call a row.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pera::sim {

class RowRing {
 public:
  /// `cols` doubles a row, room for `capacity` rows (at least kWakeEvery).
  RowRing(std::size_t cols, std::size_t capacity);

  std::size_t cols() const { return cols_; }
  std::size_t capacity() const { return capacity_; }

  // The producer's side (one thread).

  /// Copies a row in. Waits while the ring is full; returns the seconds it waited (0 when there
  /// was room, the usual case: the clock is read only when it waits).
  double push(const double* row);
  /// No more rows: the consumer's take() returns 0 once it has taken every row put in.
  void close();

  // The consumer's side (one thread).

  /// Waits until there is a row or the ring is closed. Returns how many rows can be read from
  /// `*first` on (contiguous, at least 1), or 0 when the ring is closed and empty.
  std::size_t take(const double** first);
  /// The first `rows` of what take() gave are read: their room goes back to the producer.
  void release(std::size_t rows);

  /// Rows the producer waits for at most before it wakes a sleeping consumer.
  static constexpr std::uint64_t kWakeEvery = 64;

 private:
  // The top bit of tail_ says the ring is closed; the rest counts the rows put in.
  static constexpr std::uint64_t kClosed = std::uint64_t{1} << 63;

  std::size_t cols_, capacity_;
  std::vector<double> values_;
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // written by the producer
  alignas(64) std::atomic<std::uint64_t> head_{0};  // written by the consumer
  alignas(64) std::uint64_t consumer_head_ = 0;     // the consumer's own copy of head_
};

}  // namespace pera::sim
