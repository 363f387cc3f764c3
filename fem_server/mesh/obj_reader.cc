#include "fem_server/mesh/obj_reader.h"

#include <array>
#include <fstream>
#include <sstream>
#include <vector>

#include "fem_server/mesh/mesh_error.h"

namespace femservo::fem {
namespace {

// Parses the vertex index of a face corner ("7", "7/2", "7//3", "-1/2/3"):
// returns the 0-based index, or -1 if malformed or out of [0, num_vertices).
int CornerIndex(const std::string& corner, int num_vertices) {
  const std::string head = corner.substr(0, corner.find('/'));
  size_t used = 0;
  int index = 0;
  try {
    index = std::stoi(head, &used);
  } catch (const std::exception&) {
    return -1;
  }
  if (used != head.size() || index == 0) return -1;
  const int zero_based = index > 0 ? index - 1 : num_vertices + index;
  return zero_based >= 0 && zero_based < num_vertices ? zero_based : -1;
}

}  // namespace

TriangleSoup ReadObj(const std::string& path) {
  std::ifstream file(path);
  if (!file.good()) throw MeshFileError(path + ": cannot open the file for reading");
  std::vector<double> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::string line;
  for (int line_number = 1; std::getline(file, line); ++line_number) {
    std::istringstream in(line);
    std::string keyword;
    in >> keyword;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (keyword == "v") {
      double x = 0.0, y = 0.0, z = 0.0;
      if (!(in >> x >> y >> z)) throw MeshFileError(where + "malformed vertex line '" + line + "'");
      vertices.insert(vertices.end(), {x, y, z});
    } else if (keyword == "f") {
      const int num_vertices = static_cast<int>(vertices.size() / 3);
      std::vector<int> polygon;
      std::string corner;
      while (in >> corner) {
        const int index = CornerIndex(corner, num_vertices);
        if (index < 0) {
          throw MeshFileError(where + "face vertex '" + corner + "' is malformed or not in [1, " +
                              std::to_string(num_vertices) + "]");
        }
        polygon.push_back(index);
      }
      if (polygon.size() < 3) throw MeshFileError(where + "a face needs at least 3 vertices");
      for (size_t k = 1; k + 1 < polygon.size(); ++k) {
        triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
      }
    }
  }
  if (triangles.empty()) throw MeshFileError(path + ": no faces ('f' lines) in the OBJ file");
  TriangleSoup soup;
  soup.vertices = Eigen::Map<const Eigen::Matrix3Xd>(
      vertices.data(), 3, static_cast<Eigen::Index>(vertices.size() / 3));
  soup.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) soup.triangles(k, static_cast<Eigen::Index>(t)) = triangles[t][k];
  }
  return soup;
}

}  // namespace femservo::fem
