#pragma once
/// @file
/// Which key a process or a tool signs and checks commands with
/// (docs/SECURITY.md). Every deployment authenticates: a process that sends
/// or checks commands takes, in order,
///   1. `--key-file FILE`,
///   2. the `key_file` of its config,
///   3. `$FEMSERVO_KEY_FILE`,
///   4. the host key: `$XDG_STATE_HOME/femservo/command.key` (else
///      `~/.local/state/femservo/command.key`), created (mode 0600, folder
///      0700) on first use — never in the checkout.
/// Running without a key is an explicit choice (`--unauthenticated`, from a
/// deployment's `unauthenticated: true`), logged as a warning at start.

#include <optional>
#include <string>

#include "procs/runtime/command_key.h"

namespace femservo {

/// The per-user state folder of femservo ($XDG_STATE_HOME/femservo, else
/// $HOME/.local/state/femservo). Throws std::runtime_error when neither
/// variable is set.
std::string StateDir();

/// StateDir()/command.key.
std::string HostKeyPath();

/// The host key's path, after creating a new random key there if there is
/// none (safe when several processes race to create it). Throws
/// std::runtime_error naming the file when it cannot be created.
std::string EnsureHostKey();

/// For the operator's tools (femservo arm, task): `cli_key_file`, else
/// $FEMSERVO_KEY_FILE, else the host key if it exists; "" when there is none
/// (a tool does not create a key nobody else has).
std::string FindToolKeyFile(const std::string& cli_key_file);

/// The key file by the order above ("" never: the host key is the last resort).
std::string ResolveKeyFile(const std::string& cli_key_file, const std::string& config_key_file);

/// How commands are authenticated in a process.
struct CommandAuthority {
  std::optional<CommandKey> key;  ///< nullopt: unauthenticated, by explicit choice
  std::string key_file;           ///< the file the key came from ("" when unauthenticated)
  /// For the start-up log line: "commands authenticated with FILE" or the warning.
  std::string Describe() const;
};

/// Loads the key by the order above, or none when `unauthenticated`
/// (logging a warning). Throws ConfigError (key "key_file") for a missing,
/// unreadable, open-to-others or malformed key file.
CommandAuthority LoadCommandAuthority(const std::string& cli_key_file, const std::string& config_key_file,
                                      bool unauthenticated);

}  // namespace femservo
