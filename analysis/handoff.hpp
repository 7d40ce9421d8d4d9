#pragma once
// A bounded hand-off from a producer (the engine) to one worker thread (architecture.md: snapshot
// -> bounded hand-off -> analysis thread). push() returns at once while there is room and blocks
// only when `capacity` items are waiting; every such wait is counted and timed, so a run can report
// whether the analysis kept up. The worker applies a callable to each item in order and keeps the
// results. close() lets it drain what is queued; join() waits for it and rethrows the first
// exception the callable threw (after which push() rethrows too, so the producer stops early).
// Processed items can be taken back with take_spare(), so a producer can reuse their buffers.
// Generic on purpose: no engine or analysis types here.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace thicken::analysis {

struct HandoffStats {
  std::int64_t pushed = 0;
  std::int64_t processed = 0;
  std::int64_t waits = 0;     // pushes that found the queue full
  double wait_seconds = 0.0;  // total time the producer spent blocked
  double max_wait_seconds = 0.0;
  double work_seconds = 0.0;  // time the worker spent in the callable
  std::size_t max_depth = 0;  // most items queued at once
};

template <class Item, class Result>
class Handoff {
 public:
  using Fn = std::function<Result(Item&)>;

  Handoff(std::size_t capacity, Fn fn, std::size_t max_spares = 2)
      : capacity_(capacity ? capacity : 1), max_spares_(max_spares), fn_(std::move(fn)) {
    worker_ = std::thread([this] { run(); });
  }
  Handoff(const Handoff&) = delete;
  Handoff& operator=(const Handoff&) = delete;
  ~Handoff() {
    close();
    if (worker_.joinable()) worker_.join();
  }

  void push(Item item) {
    std::unique_lock<std::mutex> lock(m_);
    if (closed_) throw std::logic_error("Handoff::push after close");
    if (error_) std::rethrow_exception(error_);
    if (queue_.size() >= capacity_) {
      const auto t0 = std::chrono::steady_clock::now();
      not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++stats_.waits;
      stats_.wait_seconds += dt;
      if (dt > stats_.max_wait_seconds) stats_.max_wait_seconds = dt;
      if (error_) std::rethrow_exception(error_);
    }
    queue_.push_back(std::move(item));
    ++stats_.pushed;
    if (queue_.size() > stats_.max_depth) stats_.max_depth = queue_.size();
    not_empty_.notify_one();
  }

  // A processed item to refill, if one is left over (its vectors keep their capacity).
  std::optional<Item> take_spare() {
    const std::lock_guard<std::mutex> lock(m_);
    if (spares_.empty()) return std::nullopt;
    Item it = std::move(spares_.back());
    spares_.pop_back();
    return it;
  }

  void close() {
    const std::lock_guard<std::mutex> lock(m_);
    closed_ = true;
    not_empty_.notify_one();
  }

  // Drains, waits for the worker and rethrows its exception, if any. Idempotent.
  void join() {
    close();
    if (worker_.joinable()) worker_.join();
    const std::lock_guard<std::mutex> lock(m_);
    if (error_) std::rethrow_exception(error_);
  }

  // Waits until every pushed item is processed (a checkpoint needs all results so far on disk);
  // rethrows the worker's exception, if any.
  void drain() {
    std::unique_lock<std::mutex> lock(m_);
    idle_.wait(lock, [&] { return stats_.processed == stats_.pushed || error_; });
    if (error_) std::rethrow_exception(error_);
  }
  // Results so far, in push order; moves them out.
  std::vector<Result> take_results() {
    const std::lock_guard<std::mutex> lock(m_);
    return std::exchange(results_, {});
  }

  HandoffStats stats() const {
    const std::lock_guard<std::mutex> lock(m_);
    return stats_;
  }
  std::size_t capacity() const { return capacity_; }

 private:
  void run() {
    for (;;) {
      Item item;
      {
        std::unique_lock<std::mutex> lock(m_);
        not_empty_.wait(lock, [&] { return !queue_.empty() || closed_; });
        if (queue_.empty()) return;  // closed and drained
        item = std::move(queue_.front());
        queue_.pop_front();
        not_full_.notify_one();
      }
      try {
        const auto t0 = std::chrono::steady_clock::now();
        Result r = fn_(item);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::lock_guard<std::mutex> lock(m_);
        results_.push_back(std::move(r));
        ++stats_.processed;
        stats_.work_seconds += dt;
        if (spares_.size() < max_spares_) spares_.push_back(std::move(item));
        idle_.notify_all();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m_);
        error_ = std::current_exception();
        queue_.clear();
        not_full_.notify_all();
        idle_.notify_all();
        return;
      }
    }
  }

  const std::size_t capacity_, max_spares_;
  Fn fn_;
  mutable std::mutex m_;
  std::condition_variable not_empty_, not_full_, idle_;
  std::deque<Item> queue_;
  std::vector<Item> spares_;
  std::vector<Result> results_;
  HandoffStats stats_;
  std::exception_ptr error_;
  bool closed_ = false;
  std::thread worker_;  // last: started after everything it uses exists
};

}  // namespace thicken::analysis
