// The launcher's console limits each child's lines in rate and keeps their
// order; the recorder's log writer keeps a valid log when a write fails.
#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "procs/femservo_tool/child_console.h"
#include "procs/femservo_tool/log_writer.h"

namespace femservo::tool {
namespace {

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(ChildConsole, PrefixesLinesAndLimitsTheirRate) {
  const std::string path = TempPath("child_console.log");
  std::remove(path.c_str());
  std::ofstream(path) << "before start, not shown\n";
  std::vector<std::string> shown;
  ChildConsole console([&](const std::string& line) { shown.push_back(line); }, /*lines_per_second=*/10.0,
                       /*burst=*/5.0);
  console.Follow("bridge", path);
  {
    std::ofstream out(path, std::ios::app);
    for (int i = 0; i < 100; ++i) out << "line " << i << "\n";
    out << "partial";
  }
  console.Poll(0.0);
  ASSERT_EQ(shown.size(), 5u) << "a burst of 5";
  EXPECT_EQ(shown[0], "[bridge] line 0\n");
  EXPECT_EQ(shown[4], "[bridge] line 4\n");
  {
    std::ofstream out(path, std::ios::app);
    out << " end\n";
  }
  console.Poll(1.0);  // 10 more lines allowed; the first says what was left out
  ASSERT_GE(shown.size(), 7u);
  EXPECT_EQ(shown[5].rfind("[bridge] (95 lines not shown: see " + path, 0), 0u) << shown[5];
  EXPECT_EQ(shown[6], "[bridge] partial end\n");
  EXPECT_NE(console.Tail("bridge", 2).find("[bridge] partial end"), std::string::npos);
}

std::vector<std::string> ReadChannels(const std::string& path) {
  std::vector<std::string> channels;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good());
  while (const lcm::LogEvent* e = log.readNextEvent()) channels.push_back(e->channel);
  return channels;
}

TEST(LogWriter, WritesWhatLcmReads) {
  const std::string path = TempPath("writer_ok.lcmlog");
  {
    LogWriter w(path);
    const std::string data(100, 'x');
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(w.Append(1000 + i, "CH" + std::to_string(i), data.data(), data.size()));
    ASSERT_TRUE(w.Flush());
    EXPECT_EQ(w.events(), 10);
  }
  const std::vector<std::string> channels = ReadChannels(path);
  ASSERT_EQ(channels.size(), 10u);
  EXPECT_EQ(channels[9], "CH9");
}

TEST(LogWriter, AFailedWriteStopsItAndKeepsOnlyWholeEvents) {
  const std::string path = TempPath("writer_full.lcmlog");
  // A file size limit stands in for a full disk (EFBIG instead of ENOSPC).
  struct rlimit old {};
  getrlimit(RLIMIT_FSIZE, &old);
  struct rlimit small = old;
  small.rlim_cur = 100000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  int64_t events = 0, bytes = 0;
  {
    LogWriter w(path);
    const std::string data(3000, 'y');
    bool ok = true;
    for (int i = 0; i < 1000 && ok; ++i) ok = w.Append(i, "BIG", data.data(), data.size()) && w.Flush();
    EXPECT_FALSE(ok);
    EXPECT_TRUE(w.failed());
    EXPECT_FALSE(w.Append(0, "BIG", data.data(), data.size())) << "nothing more after a failure";
    error = w.error();
    events = w.events();
    bytes = w.bytes();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_NE(error.find("kept as a valid log"), std::string::npos) << error;
  EXPECT_GT(events, 10);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  EXPECT_EQ(static_cast<int64_t>(in.tellg()), bytes) << "the partial event is cut off";
  EXPECT_EQ(static_cast<int64_t>(ReadChannels(path).size()), events);
}

}  // namespace
}  // namespace femservo::tool
