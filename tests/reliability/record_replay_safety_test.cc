// Issue 20: the recorder never loses data silently — a full disk stops it
// with an error and a non-zero exit, and what it wrote stays a log that
// lcm-logplayer plays; and a replay never commands — a recorded session
// replayed onto the live system it came from moves nothing, with or without
// its command channels, and --commands is refused while a real robot's
// bridge is heard.
#include <sys/mount.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/robot_state_t.hpp"
#include "femservo/sim_push_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

std::vector<std::string> LogsIn(const std::string& dir) {
  std::vector<std::string> logs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) logs.push_back(e.path().string());
  return logs;
}

// A 1 MB tmpfs at `dir` (root), or nullptr where mounting is not allowed.
struct SmallDisk {
  explicit SmallDisk(const std::string& dir) : path(dir) {
    mounted = geteuid() == 0 && mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1m") == 0;
  }
  ~SmallDisk() {
    if (mounted) umount2(path.c_str(), MNT_DETACH);
  }
  std::string path;
  bool mounted = false;
};

TEST(RecordSafety, AFullDiskStopsTheRecordingWithAnErrorAndKeepsAValidLog) {
  TempDir dir;
  const std::string disk = dir.File("disk");
  std::filesystem::create_directories(disk);
  SmallDisk small(disk);
  const std::string url = UniqueLcmUrl();
  std::vector<std::string> argv = {BinaryPath("femservo"), "record", "--lcm-url", url, "--dir", disk, "--tag", "full"};
  if (!small.mounted) {
    // Not root: a 1 MB file size limit makes the same write error (EFBIG).
    argv.insert(argv.begin(), {"/usr/bin/prlimit", "--fsize=1048576", "--"});
  }
  TestProcess recorder(argv);
  TestNode pub(url);
  pub.node.Start();
  Sleep(1.0);
  // ~2 MB/s of ROBOT_STATEs (~500 bytes each) until the recorder gives up.
  robot_state_t rs{};
  rs.header.frame = "B";
  rs.last_cmd_seq = -1;
  int64_t sent = 0;
  for (const double end = MonotonicSeconds() + 30.0; recorder.running() && MonotonicSeconds() < end;) {
    for (int i = 0; i < 40; ++i) {
      rs.header.seq = sent++;
      rs.header.utime = WallUtime();
      pub.node.Publish("ROBOT_STATE", rs);
    }
    Sleep(0.01);
  }
  const int rc = recorder.Wait(20.0);
  EXPECT_EQ(rc, 1) << recorder.output();
  EXPECT_NE(recorder.output().find("recording STOPPED: cannot write"), std::string::npos) << recorder.output();
  EXPECT_NE(recorder.output().find(small.mounted ? "No space left on device" : "File too large"), std::string::npos)
      << recorder.output();
  EXPECT_NE(recorder.output().find("kept as a valid log"), std::string::npos) << recorder.output();
  EXPECT_EQ(recorder.output().find("wrote "), std::string::npos) << "a failed recording must not say 'wrote'";
  const std::vector<std::string> logs = LogsIn(disk);
  ASSERT_EQ(logs.size(), 1u);
  const uintmax_t size = std::filesystem::file_size(logs[0]);
  EXPECT_GT(size, 100000u);
  std::printf("recording into a full %s stopped after %.2f MB of %.2f MB sent\n",
              small.mounted ? "1 MB tmpfs" : "1 MB file limit", static_cast<double>(size) / 1e6,
              static_cast<double>(sent) * rs.getEncodedSize() / 1e6);
  // What it kept plays to its end, and decodes event by event.
  const std::string copy = dir.File("kept.lcmlog");
  std::filesystem::copy_file(logs[0], copy);
  TestProcess player({"/usr/bin/lcm-logplayer", "-s", "1000", "-l", UniqueLcmUrl(), copy});
  EXPECT_EQ(player.Wait(60.0), 0) << player.output();
  TestProcess dump({BinaryPath("femservo"), "dump", copy, "--csv", "--channel", "ROBOT_STATE"});
  EXPECT_EQ(dump.Wait(60.0), 0) << dump.output().substr(0, 2000);
  const std::string csv = dump.output();
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

TEST(RecordSafety, ItSaysWhatItRecordsAndLeavesImagesOutUnlessAsked) {
  TempDir dir;
  const std::string url = UniqueLcmUrl();
  TestProcess recorder({BinaryPath("femservo"), "record", "--lcm-url", url, "--dir", dir.path(), "--duration", "2.5"});
  EXPECT_EQ(recorder.Wait(30.0), 0) << recorder.output();
  EXPECT_NE(recorder.output().find("images off"), std::string::npos) << recorder.output();
  EXPECT_NE(recorder.output().find("MB/s"), std::string::npos) << recorder.output();
  EXPECT_NE(recorder.output().find("GB free"), std::string::npos) << recorder.output();
  TestProcess with_images({BinaryPath("femservo"), "record", "--lcm-url", url, "--dir", dir.path(), "--duration", "0.5",
                           "--images"});
  EXPECT_EQ(with_images.Wait(30.0), 0) << with_images.output();
  EXPECT_NE(with_images.output().find("IMAGES ON"), std::string::npos) << with_images.output();
}

// Live ROBOT_STATEs of the bridge (stamped after `since`, us), not replayed ones.
std::vector<robot_state_t> LiveSince(Collector<robot_state_t>& states, int64_t since) {
  std::vector<robot_state_t> live;
  for (const robot_state_t& s : states.messages()) {
    if (s.header.utime >= since) live.push_back(s);
  }
  return live;
}

TEST(ReplaySafety, ARecordedSessionReplayedOntoTheLiveSystemMovesNothing) {
  BridgeRig rig("");
  FakeServoInputs inputs(rig.test.node);
  std::unique_ptr<TestProcess> controller = rig.StartController("");
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "controller", 20.0)) << controller->output();
  // A session with every command in it: ARM, TASK start and stop, motion, a push.
  TempDir logs;
  TestProcess recorder({BinaryPath("femservo"), "record", "--lcm-url", rig.url, "--dir", logs.path(), "--tag", "cmds"});
  Sleep(1.5);
  TestProcess arm({BinaryPath("femservo"), "arm", "--lcm-url", rig.url});
  ASSERT_EQ(arm.Wait(20.0), 0) << arm.output();
  TestProcess task({BinaryPath("femservo"), "task", "--lcm-url", rig.url, "--features", "5", "--target", "0,0,0.5",
                    "--wait", "3"});
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && MaxDqCmd(all.back()) > 1e-4;
  }, 20.0)) << task.output() << controller->output();
  sim_push_t push{};
  push.header = {WallUtime(), 0, "C"};
  push.feature_id = 1;
  push.radius = 0.02;
  push.duration = 0.1;
  rig.test.node.Publish("SIM_PUSH", push);
  EXPECT_EQ(task.Wait(30.0), 1) << task.output();  // gives up after 3 s and stops the task
  TestProcess disarm({BinaryPath("femservo"), "disarm", "--lcm-url", rig.url});
  ASSERT_EQ(disarm.Wait(20.0), 0) << disarm.output();
  Sleep(0.5);
  recorder.Signal(SIGINT);
  ASSERT_EQ(recorder.Wait(20.0), 0) << recorder.output();
  const std::vector<std::string> files = LogsIn(logs.path());
  ASSERT_EQ(files.size(), 1u);
  TestProcess count({BinaryPath("femservo"), "dump", files[0], "--csv", "--channel", "BRIDGE_CMD"});
  ASSERT_EQ(count.Wait(30.0), 0);
  const std::string bridge_cmds = count.output();
  ASSERT_GE(std::count(bridge_cmds.begin(), bridge_cmds.end(), '\n'), 3) << "ARM and DISARM in the log";

  for (const bool commands : {false, true}) {
    SCOPED_TRACE(commands ? "--commands" : "default");
    const robot_state_t before = rig.states.messages().back();
    ASSERT_EQ(before.mode, robot_state_t::MODE_IDLE);
    auto fresh = [](const heartbeat_t& h) { return h.header.utime > WallUtime() - 600'000; };  // live, not replayed
    const heartbeat_t controller_before = *WaitForHeartbeat(rig.heartbeats, "controller", 10.0, fresh);
    const int64_t since = WallUtime();
    std::vector<std::string> argv = {BinaryPath("femservo"), "replay", files[0], "--lcm-url", rig.url};
    if (commands) argv.push_back("--commands");
    TestProcess replay(argv);
    EXPECT_EQ(replay.Wait(60.0), 0) << replay.output();
    EXPECT_NE(replay.output().find(commands ? "COMMANDS INCLUDED" : "command channels left out"), std::string::npos)
        << replay.output();
    Sleep(0.5);
    const std::vector<robot_state_t> live = LiveSince(rig.states, since);
    ASSERT_GT(live.size(), 500u);
    for (const robot_state_t& s : live) {
      ASSERT_EQ(s.mode, robot_state_t::MODE_IDLE) << "the replay armed the bridge";
      ASSERT_EQ(MaxDqCmd(s), 0.0) << "the replay moved the robot";
      ASSERT_EQ(s.session, 0);
    }
    const robot_state_t after = live.back();
    const heartbeat_t controller_after = *WaitForHeartbeat(rig.heartbeats, "controller", 10.0, fresh);
    if (commands) {
      EXPECT_GE(after.arms_refused, before.arms_refused + 1) << "the recorded ARM was played and refused";
      EXPECT_GE(controller_after.rejected, controller_before.rejected + 1) << "the recorded TASK was refused";
    } else {
      EXPECT_EQ(after.arms_refused, before.arms_refused) << "an ARM was played";
    }
    std::printf("replay %s: %zu live ROBOT_STATEs, all idle at rest; ARMs refused %lld\n",
                commands ? "--commands" : "(default)", live.size(),
                static_cast<long long>(after.arms_refused - before.arms_refused));
  }
  EXPECT_EQ(controller->Stop(), 0) << controller->output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(ReplaySafety, CommandsAreRefusedWhileARealRobotsBridgeIsHeard) {
  const std::string url = UniqueLcmUrl();
  TestNode robot(url);
  robot.node.Start();
  std::atomic<bool> stop{false};
  std::thread real_bridge([&] {
    robot_state_t s{};
    s.header.frame = "B";
    s.simulated = false;
    s.mode = robot_state_t::MODE_ARMED;
    s.session = 77;
    s.last_cmd_seq = -1;
    while (!stop) {
      s.header.utime = WallUtime();
      robot.node.Publish("ROBOT_STATE", s);
      Sleep(0.01);
    }
  });
  TempDir dir;
  const std::string log = std::string(FEMSERVO_SOURCE_DIR) + "/logs/sample_task.lcmlog";
  TestProcess replay({BinaryPath("femservo"), "replay", log, "--lcm-url", url, "--commands"});
  const int rc = replay.Wait(30.0);
  stop = true;
  real_bridge.join();
  EXPECT_EQ(rc, 2) << replay.output();
  EXPECT_NE(replay.output().find("refused: --commands would play recorded commands to a robot_bridge with a real robot"),
            std::string::npos)
      << replay.output();
}

}  // namespace
}  // namespace femservo::testing
