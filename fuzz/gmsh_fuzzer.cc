// libFuzzer target: the Gmsh loader (fem_server/mesh/gmsh_loader.h). libgmsh
// reads files only, so each input goes through a file in $TMPDIR. Property:
// LoadGmsh returns a mesh or throws MeshError (MeshFileError,
// MeshValidationError); another exception, a crash or an exit is a bug.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "fem_server/mesh/gmsh_loader.h"
#include "fem_server/mesh/mesh_error.h"

namespace {

std::string InputPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/femservo_gmsh_fuzz_" + std::to_string(getpid()) + ".msh";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 65536) return 0;
  static const std::string path = InputPath();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)femservo::fem::LoadGmsh(path);
  } catch (const femservo::fem::MeshError&) {
    // expected for bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gmsh_fuzzer: not a MeshError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
