#include "fem_server/physics/worker_thread.h"

#include <time.h>

#include <chrono>

namespace femservo::fem {
namespace {

// Spin this long before sleeping on the condition variable: a step hands out
// tasks a few hundred microseconds apart, and a futex wake-up costs tens of
// microseconds on this kind of VM; a longer spin would steal the core from
// other processes when the FEM is idle.
constexpr std::chrono::microseconds kSpin{100};

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

inline void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

WorkerThread::WorkerThread() : thread_([this] { Loop(); }) {}

WorkerThread::~WorkerThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void WorkerThread::Start(void (*fn)(void*), void* context) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn_ = fn;
    context_ = context;
    requested_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_one();
}

void WorkerThread::Wait() {
  const unsigned want = requested_.load(std::memory_order_relaxed);
  const auto until = std::chrono::steady_clock::now() + kSpin;
  while (done_.load(std::memory_order_acquire) != want) {
    if (std::chrono::steady_clock::now() > until) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_cv_.wait(lock, [&] { return done_.load(std::memory_order_acquire) == want; });
      return;
    }
    CpuRelax();
  }
}

void WorkerThread::Loop() {
  unsigned seen = 0;
  for (;;) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    while (requested_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < until) {
      CpuRelax();
    }
    void (*fn)(void*) = nullptr;
    void* context = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || requested_.load(std::memory_order_relaxed) != seen; });
      if (stop_) return;
      seen = requested_.load(std::memory_order_relaxed);
      fn = fn_;
      context = context_;
    }
    const double t0 = ThreadCpuSeconds();
    fn(context);
    busy_cpu_seconds_.store(busy_cpu_seconds_.load(std::memory_order_relaxed) + ThreadCpuSeconds() - t0,
                            std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.store(seen, std::memory_order_release);
    }
    done_cv_.notify_one();
  }
}

}  // namespace femservo::fem
