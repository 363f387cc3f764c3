#include "fem_server/mesh/mesh_validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/mesh_geometry.h"
#include "fem_server/mesh/surface.h"

namespace femservo::fem {
namespace {

std::string Num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

// Names nodes and elements in messages by their file tags when known.
class Namer {
 public:
  explicit Namer(const MeshValidationOptions& options) : options_(options) {}

  std::string Node(int i) const {
    if (!options_.node_tags.empty()) {
      return "node " + std::to_string(options_.node_tags[static_cast<size_t>(i)]);
    }
    return "node " + std::to_string(i + 1) + " (index " + std::to_string(i) + ")";
  }
  std::string Element(int e) const {
    if (!options_.tet_tags.empty()) {
      return "element " + std::to_string(options_.tet_tags[static_cast<size_t>(e)]);
    }
    return "element " + std::to_string(e + 1) + " (index " + std::to_string(e) + ")";
  }
  // The file tag of node i, or i + 1: for lists of several nodes.
  std::string NodeNumber(int i) const {
    return std::to_string(options_.node_tags.empty() ? static_cast<size_t>(i) + 1
                                                     : options_.node_tags[static_cast<size_t>(i)]);
  }
  std::string TetNodes(const TetMesh& mesh, int e) const {
    return "(nodes " + NodeNumber(mesh.tets(0, e)) + ", " + NodeNumber(mesh.tets(1, e)) + ", " +
           NodeNumber(mesh.tets(2, e)) + ", " + NodeNumber(mesh.tets(3, e)) + ")";
  }
  [[noreturn]] void Fail(MeshDefect defect, const std::string& what) const {
    throw MeshValidationError(
        defect, (options_.source.empty() ? std::string("TetMesh") : options_.source) + ": " + what);
  }

 private:
  const MeshValidationOptions& options_;
};

void CheckOptions(const TetMesh& mesh, const MeshValidationOptions& options) {
  if (!options.node_tags.empty() &&
      options.node_tags.size() != static_cast<size_t>(mesh.num_nodes())) {
    throw std::invalid_argument("MeshValidationOptions::node_tags has " +
                                std::to_string(options.node_tags.size()) + " entries, the mesh " +
                                std::to_string(mesh.num_nodes()) + " nodes");
  }
  if (!options.tet_tags.empty() &&
      options.tet_tags.size() != static_cast<size_t>(mesh.num_tets())) {
    throw std::invalid_argument("MeshValidationOptions::tet_tags has " +
                                std::to_string(options.tet_tags.size()) + " entries, the mesh " +
                                std::to_string(mesh.num_tets()) + " tets");
  }
  if (!(options.min_tet_quality >= 0.0 && options.min_tet_quality < 1.0)) {
    throw std::invalid_argument("MeshValidationOptions::min_tet_quality = " +
                                Num(options.min_tet_quality) + ", must be in [0, 1)");
  }
}

void CheckElements(const TetMesh& mesh, const MeshValidationOptions& options, const Namer& name) {
  if (mesh.num_tets() == 0) name.Fail(MeshDefect::kNoTetrahedra, "the mesh has no tetrahedra");
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int k = 0; k < 4; ++k) {
      const int v = mesh.tets(k, e);
      if (v < 0 || v >= mesh.num_nodes()) {
        name.Fail(MeshDefect::kBadNodeIndex, name.Element(e) + ": node index " + std::to_string(v) +
                                                 " (local node " + std::to_string(k + 1) +
                                                 ") does not exist; the mesh has " +
                                                 std::to_string(mesh.num_nodes()) + " nodes");
      }
    }
  }
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    if (!mesh.nodes.col(i).allFinite()) {
      name.Fail(MeshDefect::kNonFiniteNode, name.Node(i) + ": coordinates are not finite");
    }
  }
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int k = 0; k < 4; ++k) {
      for (int l = k + 1; l < 4; ++l) {
        if (mesh.tets(k, e) == mesh.tets(l, e)) {
          name.Fail(MeshDefect::kDuplicateNode, name.Element(e) + ": uses " +
                                                    name.Node(mesh.tets(k, e)) + " twice " +
                                                    name.TetNodes(mesh, e));
        }
      }
    }
    const double quality =
        TetQuality(mesh.nodes.col(mesh.tets(0, e)), mesh.nodes.col(mesh.tets(1, e)),
                   mesh.nodes.col(mesh.tets(2, e)), mesh.nodes.col(mesh.tets(3, e)));
    if (std::abs(quality) < options.min_tet_quality) {
      name.Fail(MeshDefect::kDegenerateTet,
                name.Element(e) + ": degenerate tetrahedron " + name.TetNodes(mesh, e) +
                    ", volume " + Num(TetSignedVolume(mesh.nodes, mesh, e)) + " m^3, quality " +
                    Num(quality) + " < " + Num(options.min_tet_quality));
    }
    if (quality < 0.0) {
      name.Fail(MeshDefect::kInvertedTet, name.Element(e) + ": inverted tetrahedron " +
                                              name.TetNodes(mesh, e) + ", signed volume " +
                                              Num(TetSignedVolume(mesh.nodes, mesh, e)) +
                                              " m^3 (swap two of its nodes)");
    }
  }
  std::vector<char> used(static_cast<size_t>(mesh.num_nodes()), 0);
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int k = 0; k < 4; ++k) used[static_cast<size_t>(mesh.tets(k, e))] = 1;
  }
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    if (!used[static_cast<size_t>(i)]) {
      name.Fail(MeshDefect::kUnusedNode, name.Node(i) + ": not used by any tetrahedron");
    }
  }
}

void CheckFaces(const TetMesh& mesh, const Namer& name) {
  std::vector<std::pair<std::array<int, 3>, int>> faces;  // sorted nodes, tet
  faces.reserve(4 * static_cast<size_t>(mesh.num_tets()));
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> key{};
      for (int k = 0, n = 0; k < 4; ++k) {
        if (k != skip) key[static_cast<size_t>(n++)] = mesh.tets(k, e);
      }
      std::sort(key.begin(), key.end());
      faces.emplace_back(key, e);
    }
  }
  std::sort(faces.begin(), faces.end());
  for (size_t i = 0; i < faces.size();) {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].first == faces[i].first) ++j;
    if (j - i > 2) {
      std::string tets;
      for (size_t k = i; k < j; ++k) tets += (k > i ? ", " : "") + name.Element(faces[k].second);
      const std::array<int, 3>& f = faces[i].first;
      name.Fail(MeshDefect::kOversharedFace, "face (nodes " + name.NodeNumber(f[0]) + ", " +
                                                 name.NodeNumber(f[1]) + ", " +
                                                 name.NodeNumber(f[2]) + ") is shared by " +
                                                 std::to_string(j - i) + " tetrahedra: " + tets);
    }
    i = j;
  }
}

void CheckSurface(const TetMesh& mesh, const Namer& name) {
  const SurfaceMesh surface = ExtractSurface(mesh);
  const Eigen::Index num_tris = surface.triangles.cols();
  std::vector<std::pair<std::pair<int, int>, int>> edges;  // (lo, hi), triangle
  edges.reserve(3 * static_cast<size_t>(num_tris));
  for (int t = 0; t < num_tris; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = surface.triangles(k, t);
      const int b = surface.triangles((k + 1) % 3, t);
      edges.push_back({{std::min(a, b), std::max(a, b)}, t});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    if (j - i != 2) {
      const std::string what = "boundary edge (nodes " + name.NodeNumber(edges[i].first.first) +
                               ", " + name.NodeNumber(edges[i].first.second) + ") is used by " +
                               std::to_string(j - i) + " boundary triangles, expected 2: ";
      if (j - i == 1) name.Fail(MeshDefect::kOpenSurface, what + "the surface is open");
      name.Fail(MeshDefect::kNonManifoldSurface,
                what + "the surface is non-manifold (tetrahedra touching along an edge)");
    }
    i = j;
  }
  // Every edge has two triangles, so the link of each vertex is a union of
  // cycles; the surface is manifold at the vertex iff there is one cycle,
  // i.e. its triangles form one fan. Count the fans with a union-find over
  // the link's vertices.
  std::map<int, std::vector<std::pair<int, int>>> links;  // vertex -> link edges
  for (int t = 0; t < num_tris; ++t) {
    for (int k = 0; k < 3; ++k) {
      links[surface.triangles(k, t)].push_back(
          {surface.triangles((k + 1) % 3, t), surface.triangles((k + 2) % 3, t)});
    }
  }
  for (const auto& [vertex, link] : links) {
    std::map<int, int> parent;
    for (const auto& [a, b] : link) {
      parent[a] = a;
      parent[b] = b;
    }
    auto find = [&parent](int x) {
      while (parent[x] != x) {
        parent[x] = parent[parent[x]];  // path halving
        x = parent[x];
      }
      return x;
    };
    size_t components = parent.size();
    for (const auto& [a, b] : link) {
      const int ra = find(a);
      const int rb = find(b);
      if (ra != rb) {
        parent[ra] = rb;
        --components;
      }
    }
    if (components != 1) {
      name.Fail(MeshDefect::kNonManifoldSurface,
                name.Node(vertex) + ": " + std::to_string(components) +
                    " separate fans of boundary triangles meet at this node: the surface is "
                    "non-manifold (tetrahedra touching at a vertex)");
    }
  }
}

void CheckGroups(const TetMesh& mesh, const MeshValidationOptions& options, const Namer& name) {
  for (const auto& [group, nodes] : mesh.node_groups) {
    for (size_t k = 0; k < nodes.size(); ++k) {
      if (nodes[k] < 0 || nodes[k] >= mesh.num_nodes()) {
        name.Fail(MeshDefect::kBadGroup, "group '" + group + "': node index " +
                                             std::to_string(nodes[k]) + " does not exist");
      }
      if (k > 0 && nodes[k] <= nodes[k - 1]) {
        name.Fail(MeshDefect::kBadGroup, "group '" + group +
                                             "': node indices are not sorted and unique at " +
                                             name.Node(nodes[k]));
      }
    }
  }
  for (size_t g = 0; g < options.exclusive_groups.size(); ++g) {
    for (size_t h = g + 1; h < options.exclusive_groups.size(); ++h) {
      const auto a = mesh.node_groups.find(options.exclusive_groups[g]);
      const auto b = mesh.node_groups.find(options.exclusive_groups[h]);
      if (a == mesh.node_groups.end() || b == mesh.node_groups.end()) continue;
      std::vector<int> common;
      std::set_intersection(a->second.begin(), a->second.end(), b->second.begin(), b->second.end(),
                            std::back_inserter(common));
      if (!common.empty()) {
        name.Fail(MeshDefect::kOverlappingGroups,
                  name.Node(common.front()) + " is in both groups '" + a->first + "' and '" +
                      b->first + "' (" + std::to_string(common.size()) + " nodes in common)");
      }
    }
  }
  for (const std::string& group : options.required_groups) {
    const auto it = mesh.node_groups.find(group);
    if (it == mesh.node_groups.end()) {
      name.Fail(MeshDefect::kEmptyGroup, "required group '" + group + "' is missing");
    }
    if (it->second.empty()) {
      name.Fail(MeshDefect::kEmptyGroup, "required group '" + group + "' is empty");
    }
  }
}

}  // namespace

void ValidateMesh(const TetMesh& mesh, const MeshValidationOptions& options) {
  CheckOptions(mesh, options);
  const Namer name(options);
  CheckElements(mesh, options, name);
  CheckFaces(mesh, name);
  if (options.check_surface) CheckSurface(mesh, name);
  CheckGroups(mesh, options, name);
}

}  // namespace femservo::fem
