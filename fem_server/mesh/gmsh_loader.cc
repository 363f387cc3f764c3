#include "fem_server/mesh/gmsh_loader.h"

#include <gmsh.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "fem_server/mesh/gmsh_model_reader.h"
#include "fem_server/mesh/gmsh_probe.h"
#include "fem_server/mesh/gmsh_session.h"
#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/mesh_validation.h"

namespace femservo::fem {
namespace {

void CheckReadable(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file.good()) throw MeshFileError(path + ": cannot open the file for reading");
}

void OpenInGmsh(const std::string& path) {
  // A file that crashes libgmsh is found in a child first (gmsh_probe.h).
  const std::string crash = ProbeGmshOpenInChild(path);
  if (!crash.empty()) throw MeshFileError(path + ": " + crash);
  const std::string error = CatchGmshError([&path] { gmsh::open(path); });
  if (!error.empty()) throw MeshFileError(path + ": gmsh cannot read it: " + error);
}

}  // namespace

void MeshLoadOptions::Validate() const {
  if (!(std::isfinite(length_unit_m) && length_unit_m > 0.0)) {
    throw std::invalid_argument("MeshLoadOptions::length_unit_m = " +
                                std::to_string(length_unit_m) + ", must be finite and > 0");
  }
  if (!(min_tet_quality >= 0.0 && min_tet_quality < 1.0)) {
    throw std::invalid_argument("MeshLoadOptions::min_tet_quality = " +
                                std::to_string(min_tet_quality) + ", must be in [0, 1)");
  }
  if (gmsh_verbosity < 0) {
    throw std::invalid_argument(
        "MeshLoadOptions::gmsh_verbosity = " + std::to_string(gmsh_verbosity) + ", must be >= 0");
  }
}

TetMesh LoadGmsh(const std::string& path, const MeshLoadOptions& options) {
  options.Validate();
  CheckReadable(path);
  internal::GmshMeshRead read;
  {
    const GmshSession session(options.gmsh_verbosity);
    OpenInGmsh(path);
    read = internal::ReadGmshModel(path, options.length_unit_m, false);
  }
  MeshValidationOptions validation;
  validation.source = path;
  validation.node_tags = std::move(read.node_tags);
  validation.tet_tags = std::move(read.tet_tags);
  validation.min_tet_quality = options.min_tet_quality;
  validation.required_groups = options.required_groups;
  ValidateMesh(read.mesh, validation);
  return std::move(read.mesh);
}

void ConvertGmshFile(const std::string& input_path, const std::string& output_path, double version,
                     bool binary) {
  if (version != 2.2 && version != 4.1) {
    throw std::invalid_argument("ConvertGmshFile: version = " + std::to_string(version) +
                                ", must be 2.2 or 4.1");
  }
  CheckReadable(input_path);
  const GmshSession session;
  OpenInGmsh(input_path);
  const std::string error = CatchGmshError([&] {
    gmsh::option::setNumber("Mesh.MshFileVersion", version);
    gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
    gmsh::write(output_path);
  });
  if (!error.empty()) throw MeshFileError(output_path + ": gmsh cannot write it: " + error);
}

}  // namespace femservo::fem
