// Hands finished frames from the render thread to the thread that encodes them (PNG files or the
// video): at most one frame waiting, so memory stays at three frames whatever the sequence
// length. The consumer reports a failure with fail(); the producer then stops pushing.
#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <utility>

namespace pera::render {

template <class Item>
class FrameQueue {
 public:
  /// Blocks while a frame is waiting; drops the item once the consumer failed.
  void push(Item item) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return !slot_ || failed_; });
    if (failed_) return;
    slot_.emplace(std::move(item));
    ready_.notify_one();
  }
  /// No more frames: pop() returns nothing once the waiting one is taken.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }
  /// Blocks until a frame is there or the queue is closed and empty.
  std::optional<Item> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return slot_.has_value() || closed_; });
    if (!slot_) return std::nullopt;
    std::optional<Item> item = std::move(slot_);
    slot_.reset();
    space_.notify_one();
    return item;
  }
  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    failed_ = true;
    error_ = e;
    slot_.reset();
    space_.notify_all();
  }
  std::exception_ptr error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::optional<Item> slot_;
  bool closed_ = false, failed_ = false;
  std::exception_ptr error_;
};

}  // namespace pera::render
