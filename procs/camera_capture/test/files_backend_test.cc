// FilesRgbdSource: pace, stamps, loop, end, and frames that cannot be read.
#include "procs/camera_capture/files_rgbd_source.h"

#include <fstream>

#include <gtest/gtest.h>

#include "procs/camera_capture/test/test_sequences.h"
#include "procs/camera_capture/tum_sequence_writer.h"
#include "procs/runtime/config.h"

namespace femservo {
namespace {

using testing::RenderedFrames;
using testing::ScratchDir;

constexpr int64_t kRec0 = 1'600'000'000'000'000;  // recorded stamps
constexpr int64_t kNow0 = 1'700'000'000'000'000;  // the loop's time

// Three frames recorded 100 ms apart.
std::string WriteSequence(const ScratchDir& dir) {
  TumSequenceWriter writer(dir.File("seq"));
  for (const perception::RgbdImage& f : RenderedFrames(3, kRec0, 100'000)) writer.Write(f);
  return dir.File("seq");
}

TEST(FilesBackend, PlaysAtTheRecordedPaceWithTheRecordedStampsAndLoops) {
  ScratchDir dir;
  FilesOptions o;
  o.dir = WriteSequence(dir);
  o.loop = true;
  FilesRgbdSource source(o, 30.0);
  EXPECT_EQ(source.Grab(0, kNow0)->utime, kRec0);
  EXPECT_FALSE(source.Grab(1, kNow0 + 50'000));
  const std::optional<perception::RgbdImage> second = source.Grab(1, kNow0 + 100'000);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->utime, kRec0 + 100'000);
  EXPECT_EQ(second->seq, 1);
  EXPECT_EQ(source.Grab(2, kNow0 + 260'000)->utime, kRec0 + 200'000);
  // The loop adds the length (200 ms) and one period (100 ms): stamps keep increasing.
  EXPECT_FALSE(source.Grab(3, kNow0 + 290'000));
  EXPECT_EQ(source.Grab(3, kNow0 + 300'000)->utime, kRec0 + 300'000);
  EXPECT_EQ(source.status().problem, "");
}

TEST(FilesBackend, LateTicksPlayEveryFrameInOrder) {
  ScratchDir dir;
  FilesOptions o;
  o.dir = WriteSequence(dir);
  FilesRgbdSource source(o, 30.0);
  ASSERT_TRUE(source.Grab(0, kNow0));
  EXPECT_EQ(source.Grab(1, kNow0 + 900'000)->utime, kRec0 + 100'000);  // a stall: none skipped
  EXPECT_EQ(source.Grab(2, kNow0 + 900'001)->utime, kRec0 + 200'000);
}

TEST(FilesBackend, AtTheChosenRateWithStampsNowAndAnEnd) {
  ScratchDir dir;
  FilesOptions o;
  o.dir = WriteSequence(dir);
  o.pace = "rate";
  o.stamps = "now";
  FilesRgbdSource source(o, 30.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(source.Grab(i, kNow0 + i)->utime, kNow0 + i);
  EXPECT_NE(source.status().problem.find("end of the sequence: 3 of 3 frames played"), std::string::npos)
      << source.status().problem;
  EXPECT_FALSE(source.Grab(3, kNow0 + 10'000'000));
}

TEST(FilesBackend, AFrameThatCannotBeReadIsSkippedAndCounted) {
  ScratchDir dir;
  FilesOptions o;
  o.dir = WriteSequence(dir);
  o.pace = "rate";
  FilesRgbdSource source(o, 30.0);
  const std::string broken = o.dir + "/" + source.sequence().frames[1].color_path;
  std::ofstream(broken) << "not a png";
  EXPECT_TRUE(source.Grab(0, kNow0));
  EXPECT_FALSE(source.Grab(1, kNow0));
  EXPECT_EQ(source.status().rejected, 1);
  EXPECT_NE(source.status().problem.find(broken + ": not a readable image"), std::string::npos)
      << source.status().problem;
  EXPECT_EQ(source.Grab(1, kNow0)->utime, kRec0 + 200'000);
}

TEST(FilesBackend, AFolderThatIsNoSequenceIsAConfigErrorOfFilesDir) {
  ScratchDir dir;
  FilesOptions o;
  o.dir = dir.File("nothing");
  try {
    FilesRgbdSource source(o, 30.0);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "files.dir");
    EXPECT_NE(std::string(e.what()).find("nothing: no such folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace femservo
