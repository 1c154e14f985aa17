// A row sink that hands each row to another sink on a thread of its own, through a bounded ring
// of raw doubles (row_ring.hpp): the loop copies the row in and goes on; the writer thread
// formats and writes it (trajectory.csv, trajectory.npy, the rows kept for the pictures). The
// loop waits only when the ring is full, and allocates nothing a row.
//
// The downstream sink is called on the writer thread only, and only until finish() returns: after
// that the caller may read it (its file, its error) on its own thread. When the downstream
// refuses a row (a full disk), the thread drops the rows that follow, and add_row says false
// from then on, so the run stops as it would with the sink called directly, a few hundred rows
// later at most.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <thread>

#include "pera/sim/row_ring.hpp"
#include "pera/sim/row_sink.hpp"

namespace pera::sim {

/// Where a run's recording spent its time (timing.yaml's loop and writer sections).
struct RowWriterTiming {
  long rows = 0;               ///< rows handed to the downstream sink
  double writer_wall_s = 0.0;  ///< the writer thread's time at work (not waiting for rows)
  double writer_cpu_s = 0.0;   ///< the writer thread's CPU time
  double loop_waited_s = 0.0;  ///< the loop's time waiting for room in a full ring
  double after_loop_s = 0.0;   ///< finish()'s wait for the writer to write what was left
};

class ThreadedRowSink final : public RowSink {
 public:
  /// The ring's size: 1 MiB of rows (4096 rows of 32 values), a few ms of a 3-joint loop.
  static constexpr std::size_t kRingBytes = std::size_t{1} << 20;

  /// Starts the writer thread. `downstream` must outlive finish(). Rows of `cols` values.
  ThreadedRowSink(RowSink& downstream, std::size_t cols, std::size_t ring_bytes = kRingBytes);
  ~ThreadedRowSink() override;
  ThreadedRowSink(const ThreadedRowSink&) = delete;
  ThreadedRowSink& operator=(const ThreadedRowSink&) = delete;

  /// The loop's side: copies the row into the ring (waiting if it is full). False once the
  /// downstream sink has refused a row or thrown. Throws std::invalid_argument for a row of
  /// another width.
  bool add_row(const double* row, std::size_t cols) override;

  /// No more rows: waits until the thread has handed every row to the downstream sink (or
  /// dropped it after a refusal) and ends it. Idempotent.
  void finish();

  /// After finish(): whether the downstream sink refused a row or threw, and what it threw.
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  const std::string& error() const { return error_; }
  /// After finish().
  const RowWriterTiming& timing() const { return timing_; }

 private:
  void run();

  RowSink& downstream_;
  RowRing ring_;
  std::atomic<bool> failed_{false};
  std::string error_;  // written by the thread before failed_, read after finish()
  RowWriterTiming timing_;
  double loop_waited_s_ = 0.0;  // the producer's
  std::thread thread_;
};

}  // namespace pera::sim
