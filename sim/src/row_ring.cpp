#include "pera/sim/row_ring.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace pera::sim {

RowRing::RowRing(std::size_t cols, std::size_t capacity)
    : cols_(cols), capacity_(std::max<std::size_t>(capacity, kWakeEvery)) {
  if (cols == 0) throw std::invalid_argument("RowRing: a row needs at least one value");
  values_.resize(cols_ * capacity_);
}

double RowRing::push(const double* row) {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed) & ~kClosed;
  double waited = 0.0;
  std::uint64_t head = head_.load(std::memory_order_acquire);
  if (tail - head == capacity_) {
    // Full: the consumer is behind. Wake it in case it sleeps between two wake-ups, and wait.
    const auto start = std::chrono::steady_clock::now();
    tail_.notify_one();
    while (tail - head == capacity_) {
      head_.wait(head, std::memory_order_acquire);
      head = head_.load(std::memory_order_acquire);
    }
    waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::memcpy(values_.data() + (tail % capacity_) * cols_, row, cols_ * sizeof(double));
  tail_.store(tail + 1, std::memory_order_release);
  if ((tail + 1) % kWakeEvery == 0) tail_.notify_one();
  return waited;
}

void RowRing::close() {
  tail_.fetch_or(kClosed, std::memory_order_release);
  tail_.notify_one();
}

std::size_t RowRing::take(const double** first) {
  const std::uint64_t head = consumer_head_;
  std::uint64_t tail = tail_.load(std::memory_order_acquire);
  while ((tail & ~kClosed) == head) {
    if (tail & kClosed) return 0;
    tail_.wait(tail, std::memory_order_acquire);
    tail = tail_.load(std::memory_order_acquire);
  }
  const std::uint64_t available = (tail & ~kClosed) - head;
  const std::size_t at = static_cast<std::size_t>(head % capacity_);
  *first = values_.data() + at * cols_;
  return static_cast<std::size_t>(std::min<std::uint64_t>(available, capacity_ - at));
}

void RowRing::release(std::size_t rows) {
  consumer_head_ += rows;
  head_.store(consumer_head_, std::memory_order_release);
  head_.notify_one();
}

}  // namespace pera::sim
