#pragma once
/// @file
/// Starting and stopping the LCM command-line tools femservo wraps.

#include <string>
#include <vector>

namespace femservo::tool {

/// Starts `argv` with `env` added to the environment; returns its pid. With
/// `own_group`, the child gets its own process group, so a Ctrl-C at the
/// terminal reaches only this process, which then stops the child in order.
/// With `output`, the child's stdout and stderr are appended to that file
/// and its stdin is /dev/null: it never shares this process's terminal or
/// pipe (a reader that dies cannot kill it with SIGPIPE). A child gets
/// SIGTERM should this process die without stopping it (PR_SET_PDEATHSIG).
/// Throws std::runtime_error when the program cannot be started.
int Spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env = {}, bool own_group = false,
          const std::string& output = "");

/// Waits for all `pids`. On SIGINT/SIGTERM to this process, or when
/// `duration` s (> 0) have passed, sends SIGINT to them and keeps waiting.
/// Returns the first non-zero exit status (0 if all succeeded).
int WaitForChildren(const std::vector<int>& pids, double duration = 0.0);

/// Whether SIGINT/SIGTERM reached this process during WaitForChildren.
bool InterruptRequested();

/// Full path of `program` on PATH, or "" when absent.
std::string FindOnPath(const std::string& program);

}  // namespace femservo::tool
