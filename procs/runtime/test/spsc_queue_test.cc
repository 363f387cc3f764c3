#include "procs/runtime/spsc_queue.h"

#include <thread>

#include <gtest/gtest.h>

namespace femservo {
namespace {

TEST(SpscQueue, DeliversEveryItemInOrderAcrossThreads) {
  SpscQueue<int, 64> q;
  constexpr int kN = 200000;
  std::thread producer([&] {
    for (int i = 0; i < kN;) {
      if (q.Push(i)) ++i;
    }
  });
  int expected = 0;
  while (expected < kN) {
    int v;
    if (q.Pop(&v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  }
  producer.join();
}

TEST(SpscQueue, PushFailsWhenFull) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.Push(i));
  EXPECT_FALSE(q.Push(9));
  int v;
  EXPECT_TRUE(q.Pop(&v));
  EXPECT_EQ(v, 0);
  EXPECT_TRUE(q.Push(9));
}

struct Pair {
  long a = 0;
  long b = 0;
};

TEST(TripleBuffer, ReaderSeesOnlyCompleteRecentValues) {
  TripleBuffer<Pair> buf;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (long i = 1; i <= 300000; ++i) buf.Write(Pair{i, -i});
    done = true;
  });
  long last = 0;
  Pair p;
  for (;;) {
    const bool finished = done.load();  // read before Read(): a value written before it is still seen
    if (buf.Read(&p)) {
      ASSERT_EQ(p.a, -p.b) << "torn value";
      ASSERT_GE(p.a, last) << "older value after a newer one";
      last = p.a;
    } else if (finished) {
      break;
    }
  }
  writer.join();
  EXPECT_EQ(last, 300000);
  EXPECT_FALSE(buf.Read(&p));
}

}  // namespace
}  // namespace femservo
