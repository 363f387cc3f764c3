#pragma once
/// @file
/// One persistent helper thread for the two-core FEM step: the caller hands
/// it a task, does its own share, then waits. Started once (FemData), so a
/// step creates no thread and allocates nothing.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace femservo::fem {

/// A second thread that runs one task at a time. Start/Wait must be called
/// from one thread, in pairs. A task must not throw.
class WorkerThread {
 public:
  WorkerThread();
  ~WorkerThread();
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  /// Runs fn(context) on the worker. Precondition: no task is running.
  void Start(void (*fn)(void*), void* context);
  /// Returns once the task given to Start has finished.
  void Wait();
  /// CPU time this thread has spent in tasks, s (for benchmarks).
  double busy_cpu_seconds() const { return busy_cpu_seconds_.load(std::memory_order_relaxed); }

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_cv_;
  void (*fn_)(void*) = nullptr;
  void* context_ = nullptr;
  // Bumped by Start; the worker sets done_ to it when the task is finished.
  std::atomic<unsigned> requested_{0};
  std::atomic<unsigned> done_{0};
  std::atomic<double> busy_cpu_seconds_{0.0};
  bool stop_ = false;
  std::thread thread_;
};

/// An optional WorkerThread that can be copied with its owner (FemData): a
/// copy starts a thread of its own, so copies never share one.
class OptionalWorker {
 public:
  explicit OptionalWorker(bool enabled = false)
      : worker_(enabled ? std::make_unique<WorkerThread>() : nullptr) {}
  OptionalWorker(const OptionalWorker& other) : OptionalWorker(other.get() != nullptr) {}
  OptionalWorker& operator=(const OptionalWorker& other) {
    if ((other.get() != nullptr) != (get() != nullptr)) *this = OptionalWorker(other.get() != nullptr);
    return *this;
  }
  OptionalWorker(OptionalWorker&&) = default;
  OptionalWorker& operator=(OptionalWorker&&) = default;

  /// The thread, or null for a single-threaded owner.
  WorkerThread* get() const { return worker_.get(); }

 private:
  std::unique_ptr<WorkerThread> worker_;
};

}  // namespace femservo::fem
