// femservo plot: the paper-style figures of a recorded session (procs/plots).
#include <cstdio>
#include <filesystem>

#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/session_from_log.h"
#include "procs/plots/session_plots.h"

namespace femservo::tool {
namespace {

/// logs/x.lcmlog -> logs/x_plots
std::string DefaultOut(const std::string& log) {
  std::filesystem::path p(log);
  return (p.parent_path() / (p.stem().string() + "_plots")).string();
}

int Run(const std::string& log, std::string out) {
  try {
    std::vector<std::string> notes;
    const plots::Session session = ReadSessionFromLog(log, &notes);
    if (out.empty()) out = DefaultOut(log);
    std::filesystem::create_directories(out);
    const plots::SessionPlotFiles files = plots::WriteSessionPlots(session, out, "", notes);
    for (const std::string& n : notes) std::fprintf(stderr, "femservo plot: %s\n", n.c_str());
    for (const std::string& f : files.figures) std::printf("%s.svg\n%s.png\n", f.c_str(), f.c_str());
    for (const std::string& c : files.csv) std::printf("%s\n", c.c_str());
    std::printf("%s\n", files.html.c_str());
    return 0;
  } catch (const PlotInputError& e) {
    std::fprintf(stderr, "femservo plot: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {  // cannot write the output
    std::fprintf(stderr, "femservo plot: %s\n", e.what());
    return 2;
  }
}

}  // namespace

void AddPlotCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand(
      "plot", "figures of a recorded session: error, twist, 3D trajectories (SVG, PNG, CSV, one HTML page)");
  auto log = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("LOG", *log, "the .lcmlog file (femservo record)")->required();
  cmd->add_option("--out", *out, "output folder (created; default: LOG without .lcmlog, plus _plots)");
  cmd->callback([=] { *rc = Run(*log, *out); });
}

}  // namespace femservo::tool
