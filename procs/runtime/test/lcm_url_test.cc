#include "procs/runtime/lcm_url.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace femservo {
namespace {

TEST(LcmUrl, CommandLineThenEnvironmentThenDefault) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(ResolveLcmUrl(""), kDefaultLcmUrl);
  ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7700?ttl=1", 1);
  EXPECT_EQ(ResolveLcmUrl(""), "udpm://239.255.76.67:7700?ttl=1");
  EXPECT_EQ(ResolveLcmUrl("memq://"), "memq://");
  ::unsetenv("LCM_DEFAULT_URL");
}

TEST(LcmUrl, ImageUrlUsesNextPortALargeBufferAndStaysOnTheHost) {
  EXPECT_EQ(ImageLcmUrl("udpm://239.255.76.67:7667?ttl=0"),
            "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=4194304");
  // The main URL reaches the lab network; the images still do not.
  EXPECT_EQ(ImageLcmUrl("udpm://239.255.76.67:7667?ttl=1&recv_buf_size=8388608"),
            "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=8388608");
  EXPECT_EQ(ImageLcmUrl("udpm://239.255.76.67:7667"), "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=4194304");
  EXPECT_EQ(ImageLcmUrl("memq://"), "memq://");
}

TEST(LcmUrl, OptionsAreSetAndRead) {
  EXPECT_EQ(WithUrlOption("udpm://1.2.3.4:5", "ttl", "0"), "udpm://1.2.3.4:5?ttl=0");
  EXPECT_EQ(WithUrlOption("udpm://1.2.3.4:5?ttl=1", "ttl", "0"), "udpm://1.2.3.4:5?ttl=0");
  EXPECT_EQ(UrlOption("udpm://1.2.3.4:5?ttl=1&recv_buf_size=9", "recv_buf_size"), "9");
  EXPECT_EQ(UrlOption("udpm://1.2.3.4:5", "ttl"), "");
}

}  // namespace
}  // namespace femservo
