// CheckDepthRange: a depth scale that does not fit the working range.
#include "procs/camera_capture/depth_range_check.h"

#include <gtest/gtest.h>

namespace femservo {
namespace {

TEST(DepthRangeCheck, AWrongScaleIsCaughtAndTheFittingOneNamed) {
  // A surface 0.45 m away seen by a camera with 0.125 mm units (3600).
  const cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(3600));
  EXPECT_FALSE(CheckDepthRange(depth, 0.000125, 0.1, 1.5));
  const std::optional<std::string> p = CheckDepthRange(depth, 0.001, 0.1, 1.5);  // 1 mm read: 3.6 m
  ASSERT_TRUE(p);
  EXPECT_NE(p->find("median depth 3.60 m (depth_scale 0.001 m per unit) is outside the working range [0.10, 1.50] m"),
            std::string::npos)
      << *p;
  EXPECT_NE(p->find("a wrong depth_scale? 0.00025 gives 0.90 m, 0.0002 gives 0.72 m, 0.000125 gives 0.45 m"),
            std::string::npos)
      << *p;
}

TEST(DepthRangeCheck, JudgesTheMedianOfMeasuredPixelsOnly) {
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(0));
  EXPECT_FALSE(CheckDepthRange(depth, 0.001, 0.1, 1.5));  // nothing measured: no verdict
  depth(cv::Rect(0, 0, 640, 300)).setTo(600);             // 0.6 m on most of it
  depth(cv::Rect(0, 300, 640, 100)).setTo(9000);          // a far wall on less
  EXPECT_FALSE(CheckDepthRange(depth, 0.001, 0.1, 1.5));
  EXPECT_TRUE(CheckDepthRange(depth, 0.001, 0.7, 1.5));
}

}  // namespace
}  // namespace femservo
