#pragma once
/// @file
/// The command key of the operator's tools (femservo arm, femservo task).

#include <optional>
#include <string>

#include "procs/runtime/command_key.h"

namespace femservo::tool {

/// Loads the key of FindToolKeyFile(`cli_key_file`). With none found,
/// prints to stderr that the command goes unsigned (only an unauthenticated
/// system takes it) and returns nullopt. Throws ConfigError for a key file
/// that is named but unusable.
std::optional<CommandKey> LoadOperatorKey(const std::string& cli_key_file, const char* tool);

}  // namespace femservo::tool
