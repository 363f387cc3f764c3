#pragma once
/// @file
/// Lock-free hand-off between exactly one producer thread and one consumer
/// thread, for real-time loops that must neither lock nor allocate.

#include <array>
#include <atomic>
#include <cstddef>

namespace femservo {

/// Bounded FIFO. Push fails (returns false) when full: the caller counts the drop.
template <class T, size_t kCapacity>
class SpscQueue {
  static_assert((kCapacity & (kCapacity - 1)) == 0, "capacity must be a power of two");

 public:
  /// Producer thread only.
  bool Push(const T& value) {
    const size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == kCapacity) return false;
    slots_[head & (kCapacity - 1)] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  /// Consumer thread only.
  bool Pop(T* value) {
    const size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    *value = slots_[tail & (kCapacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

 private:
  std::array<T, kCapacity> slots_{};
  alignas(64) std::atomic<size_t> head_{0};
  alignas(64) std::atomic<size_t> tail_{0};
};

/// Latest-value hand-off (triple buffer): the writer never waits, the reader
/// gets the most recent complete value. T must be copyable without allocating.
template <class T>
class TripleBuffer {
 public:
  /// Writer thread only: publishes a copy of `value`.
  void Write(const T& value) {
    buffers_[back_] = value;
    back_ = ready_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }
  /// Reader thread only: the latest value into *out; false if nothing new.
  bool Read(T* out) {
    if ((ready_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    front_ = ready_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    *out = buffers_[front_];
    return true;
  }

 private:
  static constexpr int kFresh = 4;
  static constexpr int kIndex = 3;
  std::array<T, 3> buffers_{};
  int back_ = 0;                 // writer's
  int front_ = 1;                // reader's
  std::atomic<int> ready_{2};    // the shared one, with the fresh flag
};

}  // namespace femservo
