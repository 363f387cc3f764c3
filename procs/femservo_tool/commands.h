#pragma once
/// @file
/// Subcommands of the `femservo` tool. Each Add*Command registers one
/// subcommand on `app`; its callback stores the exit code in *rc.

#include <string>

#include <CLI/CLI.hpp>

namespace femservo::tool {

void AddStatusCommand(CLI::App& app, int* rc);
void AddRecordCommand(CLI::App& app, int* rc);
void AddReplayCommand(CLI::App& app, int* rc);
void AddDumpCommand(CLI::App& app, int* rc);
void AddSpyCommand(CLI::App& app, int* rc);
void AddCalibrateCommand(CLI::App& app, int* rc);
void AddExportFramesCommand(CLI::App& app, int* rc);
void AddTaskCommand(CLI::App& app, int* rc);
void AddArmCommands(CLI::App& app, int* rc);
void AddLaunchCommand(CLI::App& app, int* rc);
void AddKeygenCommand(CLI::App& app, int* rc);
void AddPushCommand(CLI::App& app, int* rc);
void AddSimClockCommand(CLI::App& app, int* rc);
void AddViewCommand(CLI::App& app, int* rc);
void AddPlotCommand(CLI::App& app, int* rc);
void AddDoctorCommand(CLI::App& app, int* rc);

/// The resolved LCM URL (option, $LCM_DEFAULT_URL, default) of a subcommand.
std::string Url(const std::string& cli);

}  // namespace femservo::tool
