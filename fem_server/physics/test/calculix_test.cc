// Cross-check of the linear static solution against CalculiX (ccx, Debian
// package calculix-ccx) on the same tetrahedral mesh: C3D4 elements, the same
// clamp and nodal loads. The only test of this library that does I/O (in a
// temporary directory); skipped when ccx is not installed.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fem_server/physics/static_solver.h"
#include "fem_server/physics/test/cantilever.h"

namespace femservo::fem {
namespace {

namespace fs = std::filesystem;

bool HaveCcx() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

void WriteInp(const FemModel& model, const FemData& data, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "*NODE, NSET=NALL\n";
  for (int i = 0; i < model.num_nodes(); ++i) {
    const Eigen::Vector3d p = model.mesh().nodes.col(i);
    out << i + 1 << ", " << p.x() << ", " << p.y() << ", " << p.z() << "\n";
  }
  // C3D4 node order: (x2 - x1) x (x3 - x1) . (x4 - x1) > 0, as TetMesh.
  out << "*ELEMENT, TYPE=C3D4, ELSET=EALL\n";
  for (int t = 0; t < model.num_tets(); ++t) {
    out << t + 1;
    for (int a = 0; a < 4; ++a) out << ", " << model.mesh().tets(a, t) + 1;
    out << "\n";
  }
  out << "*NSET, NSET=FIX\n";
  for (int i : model.partition().fixed) out << i + 1 << ",\n";
  out << "*BOUNDARY\nFIX, 1, 3, 0.0\n";
  out << "*MATERIAL, NAME=M\n*ELASTIC\n" << model.params().young_modulus << ", " << model.params().poisson_ratio
      << "\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n";
  out << "*STEP\n*STATIC\n*CLOAD\n";
  for (int i = 0; i < model.num_nodes(); ++i) {
    for (int a = 0; a < 3; ++a) {
      if (data.f_ext(a, i) != 0.0) out << i + 1 << ", " << a + 1 << ", " << data.f_ext(a, i) << "\n";
    }
  }
  out << "*NODE PRINT, NSET=NALL\nU\n*END STEP\n";
}

// Node displacements from the .dat file of *NODE PRINT.
std::map<int, Eigen::Vector3d> ReadDat(const std::string& path) {
  std::ifstream in(path);
  std::map<int, Eigen::Vector3d> u;
  std::string line;
  bool table = false;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      table = true;
      continue;
    }
    if (!table) continue;
    std::istringstream row(line);
    int id;
    Eigen::Vector3d v;
    if (row >> id >> v.x() >> v.y() >> v.z()) u[id] = v;
  }
  return u;
}

TEST(CalculiX, LinearStaticMatchesCcxOnSameMesh) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) not found on PATH";
  const FemModel model = test::MakeCantilever(2, 0.0);
  FemData data(model);
  test::ApplyTipLoad(model, test::kTipLoad, &data);
  SolveStatic(model, &data, {1, 1e-12, true});
  const Eigen::Matrix3Xd u = data.x - model.mesh().nodes;

  const fs::path dir = fs::temp_directory_path() / ("femservo_ccx_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WriteInp(model, data, (dir / "beam.inp").string());
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx -i beam > ccx.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "ccx failed, see " << dir / "ccx.log";
  const std::map<int, Eigen::Vector3d> ref = ReadDat((dir / "beam.dat").string());
  ASSERT_EQ(static_cast<int>(ref.size()), model.num_nodes());
  double max_diff = 0.0, max_u = 0.0;
  for (const auto& [id, v] : ref) {
    max_diff = std::max(max_diff, (v - u.col(id - 1)).cwiseAbs().maxCoeff());
    max_u = std::max(max_u, v.cwiseAbs().maxCoeff());
  }
  std::cout << "ccx vs femservo linear static, " << model.num_nodes() << " nodes: max |u| " << max_u
            << " m, max difference " << max_diff << " m (" << max_diff / max_u << " relative)\n";
  // ccx prints 7 significant digits in the .dat file.
  EXPECT_LT(max_diff / max_u, 2e-6);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace femservo::fem
