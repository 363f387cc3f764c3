#pragma once
/// @file
/// Exclusive, quiet use of libgmsh.
///
/// gmsh::initialize / finalize and the gmsh model are process-global and not
/// thread-safe. Every use of the gmsh API in femservo goes through a
/// GmshSession, which serialises the users with one mutex.

#include <mutex>
#include <string>

namespace femservo::fem {

/// While alive, this thread owns libgmsh: the constructor takes the process
/// mutex, initialises gmsh without reading any user configuration file and
/// with terminal output off, and the destructor finalises it (dropping all
/// models and options), restores the process locale that gmsh::initialize
/// changes (it calls setlocale(LC_ALL, "")) and releases the mutex.
///
/// Do not nest sessions, and do not call LoadGmsh, MeshFromSurface or
/// ConvertGmshFile while holding one: they open their own (deadlock).
class GmshSession {
 public:
  /// `verbosity` is gmsh's General.Verbosity (0 silent ... 99 debug); when
  /// `verbosity` > 0, gmsh prints to the terminal (General.Terminal = 1).
  /// Throws MeshError if gmsh fails to initialise.
  explicit GmshSession(int verbosity = 0);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& Mutex();
  std::lock_guard<std::mutex> lock_;
  std::string locale_;  // setlocale(LC_ALL) before gmsh::initialize
};

/// Runs `body` (a callable) and turns the std::string that gmsh throws on an
/// error into a string returned to the caller: empty when `body` succeeded.
/// Other exceptions pass through.
template <typename Body>
std::string CatchGmshError(Body&& body) {
  try {
    body();
  } catch (const std::string& gmsh_error) {
    const size_t end = gmsh_error.find_last_not_of(" \n");
    return end == std::string::npos ? std::string("unknown gmsh error")
                                    : gmsh_error.substr(0, end + 1);
  }
  return {};
}

}  // namespace femservo::fem
