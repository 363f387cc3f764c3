// femservo_segmenter's config: the shipped config/segmenter.yaml starts the
// process, and outlier-filter keys that do not fit their window are refused
// at start (exit code 2, the key named).
#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

TEST(SegmenterConfig, ShippedConfigStartsAndBadOutlierKeysAreRefused) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess seg({BinaryPath("femservo_segmenter"), "--config", std::string(FEMSERVO_SOURCE_DIR) + "/config/segmenter.yaml",
                   "--lcm-url", url});
  EXPECT_TRUE(WaitForHeartbeat(heartbeats, "segmenter", 20.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << seg.output();
  EXPECT_EQ(seg.Stop(), 0) << seg.output();

  TempDir dir;
  // A 3 x 3 window holds 8 neighbours, not 9.
  const std::string too_many = WriteFile(dir.File("k.yaml"), "outlier_window_px: 1\noutlier_neighbours: 9\n");
  TestProcess bad_k({BinaryPath("femservo_segmenter"), "--config", too_many, "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(bad_k.Wait(20.0), 2) << bad_k.output();
  EXPECT_NE(bad_k.output().find("outlier_neighbours"), std::string::npos) << bad_k.output();
  const std::string wide = WriteFile(dir.File("w.yaml"), "outlier_window_px: 5\n");
  TestProcess bad_w({BinaryPath("femservo_segmenter"), "--config", wide, "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(bad_w.Wait(20.0), 2) << bad_w.output();
  EXPECT_NE(bad_w.output().find("outlier_window_px"), std::string::npos) << bad_w.output();
}

}  // namespace
}  // namespace femservo::testing
