/// femservo: the command-line side of a femservo system — status, record,
/// replay, dump, spy (and, as they arrive, arm/disarm, task, launch).
#include <iostream>

#include "procs/femservo_tool/commands.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/version.h"

namespace femservo::tool {

std::string Url(const std::string& cli) { return ResolveLcmUrl(cli); }

int DoMain(int argc, char** argv) {
  CLI::App app{"femservo: run, watch, record and replay a femservo system (see README.md)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", VersionString());
  int rc = 0;
  AddStatusCommand(app, &rc);
  AddRecordCommand(app, &rc);
  AddReplayCommand(app, &rc);
  AddDumpCommand(app, &rc);
  AddSpyCommand(app, &rc);
#ifdef FEMSERVO_WITH_PERCEPTION
  AddCalibrateCommand(app, &rc);
  AddExportFramesCommand(app, &rc);
#endif
  AddTaskCommand(app, &rc);
  AddArmCommands(app, &rc);
  AddLaunchCommand(app, &rc);
  AddKeygenCommand(app, &rc);
  AddPushCommand(app, &rc);
  AddSimClockCommand(app, &rc);
  AddDoctorCommand(app, &rc);
  AddViewCommand(app, &rc);
#ifdef FEMSERVO_WITH_PLOTS
  AddPlotCommand(app, &rc);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "femservo: " << e.what() << std::endl;
    return 1;
  }
  return rc;
}

}  // namespace femservo::tool

int main(int argc, char** argv) { return femservo::tool::DoMain(argc, argv); }
