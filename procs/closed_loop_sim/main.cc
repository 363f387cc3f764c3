/// femservo_sim: the closed-loop simulator. Runs a scenario (the processes'
/// cores on a simulated clock), writes <out>/<name>.csv, plots and a summary.
///
///   femservo_sim config/scenarios/exp2.yaml --out runs/exp2 [--law quasi_static]
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>

#include "procs/closed_loop_sim/closed_loop.h"
#include "procs/closed_loop_sim/plots.h"
#include "procs/runtime/config_archive.h"
#include "procs/runtime/version.h"

int main(int argc, char** argv) {
  CLI::App app{"femservo_sim: closed-loop simulation of a scenario (sim world, camera, model, controller, robot)"};
  std::string scenario_path, out = "runs", law;
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required();
  app.add_option("--out", out, "output folder (created)");
  app.add_option("--law", law, "control law: dynamic | quasi_static | broyden (default: the scenario's)");
  int save_frames = 0;
  app.add_option("--save-frames", save_frames, "save every N-th rendered colour frame to OUT/frames (0: none)");
  bool print_config = false;
  app.add_flag("--print-config", print_config, "print the scenario as loaded (YAML) and exit");
  app.set_version_flag("--version", femservo::VersionString());
  CLI11_PARSE(app, argc, argv);
  try {
    femservo::Scenario scenario = femservo::LoadScenario(scenario_path);
    if (!law.empty()) scenario.law = law;
    if (print_config) {
      std::fputs(femservo::PrintConfig(scenario, "scenario " + scenario_path).c_str(), stdout);
      return 0;
    }
    std::filesystem::create_directories(out);
    femservo::ClosedLoop loop(scenario);
    if (save_frames > 0) {
      std::filesystem::create_directories(out + "/frames");
      loop.SaveFrames(out + "/frames", save_frames);
    }
    const std::string stem = scenario.name + (law.empty() ? "" : "_" + law);
    std::ofstream csv(out + "/" + stem + ".csv");
    std::fprintf(stderr, "femservo_sim: %s, %.1f s simulated\n", scenario.name.c_str(), scenario.duration);
    const femservo::SimSummary s = loop.Run(&csv, [](double t, double e) {
      std::fprintf(stderr, "  t = %5.1f s  largest feature error %7.2f mm\n", t, 1e3 * e);
    });
    csv.close();
    const std::string plots = femservo::WritePlots(out, stem, scenario.feature_ids, {s.Line()});
    if (!plots.empty()) std::fprintf(stderr, "femservo_sim: no plots: %s\n", plots.c_str());
    std::ofstream(out + "/" + stem + ".summary.txt") << s.Line() << "\n";
    std::printf("%s\n", s.Line().c_str());
    return s.converged && !s.left_workspace ? 0 : 1;
  } catch (const femservo::ConfigError& e) {
    std::fprintf(stderr, "femservo_sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femservo_sim: %s\n", e.what());
    return 2;
  }
}
