// femservo plot on the shipped sample session: the figures exist, show
// something, and plot exactly what `femservo dump` decodes from the log.
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "procs/plots/test/png_stats.h"
#include "procs/plots/test/svg_reader.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

const std::string kLog = std::string(FEMSERVO_SOURCE_DIR) + "/logs/sample_task.lcmlog";

struct ToolRun {
  int code;
  std::string output;
};

ToolRun Femservo(const std::vector<std::string>& args) {
  std::vector<std::string> argv{BinaryPath("femservo")};
  argv.insert(argv.end(), args.begin(), args.end());
  TestProcess p(argv);
  const int code = p.Wait(60);
  return {code, p.output()};
}

/// The text dump's CONTROL_STATUS lines as field -> value, with the log time.
std::vector<std::map<std::string, std::string>> DumpStatus() {
  const ToolRun dump = Femservo({"dump", kLog, "--channel", "CONTROL_STATUS"});
  EXPECT_EQ(dump.code, 0) << dump.output;
  std::vector<std::map<std::string, std::string>> rows;
  std::istringstream in(dump.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w, utime, channel;
    words >> utime >> channel;
    if (channel != "CONTROL_STATUS") continue;
    std::map<std::string, std::string> row{{"log_utime", utime}};
    while (words >> w) {
      const size_t eq = w.find('=');
      if (eq != std::string::npos) row[w.substr(0, eq)] = w.substr(eq + 1);
    }
    if (std::stoi(row.at("n3")) > 0) rows.push_back(row);
  }
  return rows;
}

/// A CSV file as rows of name -> cell (one header; `femservo dump --csv` of one channel too).
std::vector<std::map<std::string, std::string>> ReadCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(FemservoPlot, PlotsTheSampleSessionAsTheDumpDecodesIt) {
  TempDir out;
  const ToolRun plot = Femservo({"plot", kLog, "--out", out.path()});
  ASSERT_EQ(plot.code, 0) << plot.output;
  for (const char* f : {"error", "twist", "trajectory"}) {
    const plots::testing::PngStats png = plots::testing::ReadPngStats(out.File(std::string(f) + ".png"));
    EXPECT_GE(png.width, 900) << f;
    EXPECT_GE(png.height, 280) << f;
    EXPECT_GT(png.non_white_fraction, 0.01) << f << ": a blank figure";
    EXPECT_GT(ReadFile(out.File(std::string(f) + ".svg")).size(), 2000u) << f;
  }
  const std::string html = ReadFile(out.File("plots.html"));
  EXPECT_NE(html.find("<img src=\"trajectory.svg\""), std::string::npos);

  // The errors: every CONTROL_STATUS of the task, numbers as the dump decodes them.
  const auto status = DumpStatus();
  ASSERT_GT(status.size(), 100u);
  const auto errors = ReadCsv(ReadFile(out.File("error.csv")));
  ASSERT_EQ(errors.size(), status.size());  // one feature in the sample's task
  for (size_t i = 0; i < status.size(); ++i) {
    ASSERT_EQ(errors[i].at("log_utime"), status[i].at("log_utime")) << i;
    EXPECT_EQ(errors[i].at("feature_id"), "1");
    for (int k = 0; k < 3; ++k) {
      const std::string axis = std::string("e_") + "xyz"[k] + "_m";
      EXPECT_NEAR(std::stod(errors[i].at(axis)), std::stod(status[i].at("error[" + std::to_string(k) + "]")), 1e-12)
          << i << " " << axis;
    }
  }
  // The drawn line: the SVG's e_y points, mapped back through the panel's axes.
  const auto panels = plots::testing::ReadSvgGroups(ReadFile(out.File("error.svg")));
  ASSERT_EQ(panels.size(), 1u);
  const auto e_y = panels[0].Series("e_y");
  ASSERT_EQ(e_y.size(), 1u);
  ASSERT_EQ(e_y[0]->points.size(), status.size());
  const double y0 = panels[0].Number("y-min"), y1 = panels[0].Number("y-max");
  const double top = panels[0].Number("top"), bottom = panels[0].Number("bottom");
  for (size_t i = 0; i < status.size(); ++i) {
    const double y_mm = y0 + (bottom - e_y[0]->points[i].y) / (bottom - top) * (y1 - y0);
    EXPECT_NEAR(y_mm, 1e3 * std::stod(status[i].at("error[1]")), 0.006 * (y1 - y0) / (bottom - top)) << i;
  }

  // The twist against `femservo dump --csv` (fixed-size V_G_C columns).
  const ToolRun dump_csv = Femservo({"dump", kLog, "--channel", "CONTROL_STATUS", "--csv"});
  ASSERT_EQ(dump_csv.code, 0);
  std::map<std::string, std::map<std::string, std::string>> by_time;
  for (auto& row : ReadCsv(dump_csv.output)) by_time[row["log_utime"]] = row;
  const auto twists = ReadCsv(ReadFile(out.File("twist.csv")));
  ASSERT_EQ(twists.size(), status.size());
  const char* names[6] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
  for (const auto& tw : twists) {
    const auto& d = by_time.at(tw.at("log_utime"));
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(std::stod(tw.at(names[k])), std::stod(d.at("V_G_C[" + std::to_string(k) + "]")), 1e-12);
    }
  }

  // The trajectory of feature 1: one line, its start, its one target, its end.
  const auto traj = plots::testing::ReadSvgGroups(ReadFile(out.File("trajectory.svg")));
  ASSERT_EQ(traj.size(), 1u);
  EXPECT_EQ(traj[0].Series("feature 1").size(), 1u);
  std::map<std::string, int> roles;
  for (const auto& m : traj[0].markers) ++roles[m.role];
  EXPECT_EQ(roles["start"], 1);
  EXPECT_EQ(roles["target"], 1);
  EXPECT_EQ(roles["end"], 1);
}

TEST(FemservoPlot, SaysWhyItCannotPlotAndExitsNonZero) {
  TempDir dir;
  ToolRun r = Femservo({"plot", dir.File("missing.lcmlog"), "--out", dir.File("o1")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("no such log file"), std::string::npos) << r.output;

  std::ofstream(dir.File("empty.lcmlog")).close();
  r = Femservo({"plot", dir.File("empty.lcmlog"), "--out", dir.File("o2")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("is empty"), std::string::npos) << r.output;

  std::ofstream(dir.File("text.lcmlog")) << "this is not an LCM log\n";
  r = Femservo({"plot", dir.File("text.lcmlog"), "--out", dir.File("o3")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("holds no LCM messages"), std::string::npos) << r.output;

  {
    lcm::LogFile log(dir.File("heartbeats.lcmlog"), "w");
    lcm::LogEvent ev{};
    std::string bytes = "not really a heartbeat";
    ev.eventnum = 0;
    ev.timestamp = 1;
    ev.channel = "HEARTBEAT";
    ev.datalen = static_cast<int32_t>(bytes.size());
    ev.data = bytes.data();
    log.writeEvent(&ev);
  }
  r = Femservo({"plot", dir.File("heartbeats.lcmlog"), "--out", dir.File("o4")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("no CONTROL_STATUS of a running task"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("channels in it: HEARTBEAT"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace femservo::testing
