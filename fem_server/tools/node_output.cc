#include "fem_server/tools/node_output.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace femservo::fem {
namespace {

std::ofstream Open(const std::string& path, const TetMesh& mesh, const Eigen::Matrix3Xd& x) {
  if (x.cols() != mesh.num_nodes()) {
    std::ostringstream os;
    os << "node output: " << x.cols() << " positions for a mesh of " << mesh.num_nodes() << " nodes";
    throw std::invalid_argument(os.str());
  }
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out.precision(10);
  return out;
}

}  // namespace

void WriteNodeCsv(const std::string& path, const TetMesh& mesh, const Eigen::Matrix3Xd& x) {
  std::ofstream out = Open(path, mesh, x);
  out << "node,x,y,z,ux,uy,uz\n";
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const Eigen::Vector3d u = x.col(i) - mesh.nodes.col(i);
    out << i << "," << x(0, i) << "," << x(1, i) << "," << x(2, i) << "," << u.x() << "," << u.y() << "," << u.z()
        << "\n";
  }
  if (!out) throw std::runtime_error("error writing '" + path + "'");
}

void WriteVtk(const std::string& path, const TetMesh& mesh, const Eigen::Matrix3Xd& x,
              const std::vector<NodeField>& extra) {
  std::ofstream out = Open(path, mesh, x);
  const int n = mesh.num_nodes(), e = mesh.num_tets();
  out << "# vtk DataFile Version 3.0\nfemservo fem_solve\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << n << " double\n";
  for (int i = 0; i < n; ++i) out << x(0, i) << " " << x(1, i) << " " << x(2, i) << "\n";
  out << "CELLS " << e << " " << 5 * e << "\n";
  for (int t = 0; t < e; ++t) {
    out << "4 " << mesh.tets(0, t) << " " << mesh.tets(1, t) << " " << mesh.tets(2, t) << " " << mesh.tets(3, t)
        << "\n";
  }
  out << "CELL_TYPES " << e << "\n";
  for (int t = 0; t < e; ++t) out << "10\n";  // VTK_TETRA
  out << "POINT_DATA " << n << "\nVECTORS displacement double\n";
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = x.col(i) - mesh.nodes.col(i);
    out << u.x() << " " << u.y() << " " << u.z() << "\n";
  }
  for (const NodeField& f : extra) {
    if (f.values.cols() != n) throw std::invalid_argument("WriteVtk: field '" + f.name + "' has the wrong size");
    out << "VECTORS " << f.name << " double\n";
    for (int i = 0; i < n; ++i) out << f.values(0, i) << " " << f.values(1, i) << " " << f.values(2, i) << "\n";
  }
  if (!out) throw std::runtime_error("error writing '" + path + "'");
}

}  // namespace femservo::fem
