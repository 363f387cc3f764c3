#include "fem_server/mesh/gmsh_session.h"

#include <gmsh.h>

#include <clocale>

#include "fem_server/mesh/mesh_error.h"

namespace femservo::fem {

std::mutex& GmshSession::Mutex() {
  static std::mutex mutex;
  return mutex;
}

GmshSession::GmshSession(int verbosity) : lock_(Mutex()) {
  const char* locale = std::setlocale(LC_ALL, nullptr);
  locale_ = locale != nullptr ? locale : "C";
  const std::string error = CatchGmshError([verbosity] {
    // No argv (gmsh's "-noenv" is an option of its app, not of the API) and
    // readConfigFiles = false: no gmshrc nor gmsh-options is read.
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbosity > 0 ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbosity);
    // Throw (as std::string) on errors instead of printing them and going on.
    gmsh::option::setNumber("General.AbortOnError", 2);
    gmsh::option::setNumber("General.NumThreads", 1);
  });
  if (!error.empty()) {
    CatchGmshError([] { gmsh::finalize(); });
    std::setlocale(LC_ALL, locale_.c_str());
    throw MeshError("gmsh failed to initialise: " + error);
  }
}

GmshSession::~GmshSession() {
  // A destructor must not throw; finalize only frees gmsh's global state.
  CatchGmshError([] { gmsh::finalize(); });
  std::setlocale(LC_ALL, locale_.c_str());
}

}  // namespace femservo::fem
