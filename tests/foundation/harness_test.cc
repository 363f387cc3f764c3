// The test harness itself: a Collector declared after its node is destroyed
// first, while the node's receive thread still delivers what is queued in the
// socket. CI once aborted with "corrupted size vs. prev_size" at the end of
// SimWorld.SaysWhenItCannotKeepUp: the handler wrote into a dead Collector.
#include <string>

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(Harness, ACollectorGoneBeforeItsNodeLeavesTheHeapIntact) {
  TestNode test(UniqueLcmUrl());
  Collector<heartbeat_t> survivor(test.node, "HEARTBEAT");
  auto gone = std::make_unique<Collector<heartbeat_t>>(test.node, "HEARTBEAT");
  const auto receiving = test.node.StartReceiving();
  heartbeat_t h{};
  h.name = "harness";
  h.detail = std::string(2000, 'x');  // each collected copy allocates
  ASSERT_TRUE(test.node.Publish("HEARTBEAT", h));
  ASSERT_TRUE(gone->WaitForCount(1, 10.0));
  gone.reset();
  // Every one of these reaches the handler of the Collector that is gone; the
  // heap it would write into is reused by the allocations around it.
  constexpr int kMessages = 2000;
  for (int i = 0; i < kMessages; ++i) {
    h.header.seq = i;
    ASSERT_TRUE(test.node.Publish("HEARTBEAT", h));
    std::vector<std::string> churn(8, std::string(64 + i % 512, 'y'));
    survivor.WaitForCount(static_cast<size_t>(i) + 2, 0.5);  // paced: a burst overflows the socket
  }
  // UDP multicast may still drop one now and then; nearly all arrive.
  EXPECT_TRUE(survivor.WaitForCount(kMessages / 2, 20.0)) << survivor.messages().size();
  std::vector<std::string> churn(64, std::string(4096, 'z'));
  EXPECT_EQ(churn.back().size(), 4096u);
}

}  // namespace
}  // namespace femservo::testing
