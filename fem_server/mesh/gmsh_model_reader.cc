#include "fem_server/mesh/gmsh_model_reader.h"

#include <gmsh.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

#include "fem_server/mesh/gmsh_session.h"
#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/mesh_geometry.h"

namespace femservo::fem::internal {
namespace {

constexpr int kGmshTet4 = 4;  // MSH element type of the 4-node tetrahedron

// Maps gmsh node tags to 0-based indices (tags sorted increasingly).
class TagIndex {
 public:
  explicit TagIndex(std::vector<std::size_t> sorted_tags) : tags_(std::move(sorted_tags)) {}
  // -1 if the tag is unknown.
  int Find(std::size_t tag) const {
    const auto it = std::lower_bound(tags_.begin(), tags_.end(), tag);
    return it != tags_.end() && *it == tag ? static_cast<int>(it - tags_.begin()) : -1;
  }

 private:
  std::vector<std::size_t> tags_;
};

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw MeshFileError(source + ": " + what);
}

// Calls gmsh and turns its error into a MeshFileError naming the source.
template <typename Body>
void Gmsh(const std::string& source, const char* doing, Body&& body) {
  const std::string error = CatchGmshError(std::forward<Body>(body));
  if (!error.empty()) Fail(source, std::string("gmsh failed to ") + doing + ": " + error);
}

std::string ElementTypeName(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
  std::vector<double> local_coords;
  const std::string error = CatchGmshError([&] {
    gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local_coords,
                                            num_primary);
  });
  if (!error.empty()) return "MSH type " + std::to_string(type);
  return "'" + name + "' (MSH type " + std::to_string(type) + ", " + std::to_string(num_nodes) +
         " nodes, order " + std::to_string(order) + ")";
}

// Removes the nodes used by no tet, renumbering tets and groups (the
// renumbering is monotone, so groups stay sorted).
void DropUnusedNodes(GmshMeshRead* read) {
  TetMesh& mesh = read->mesh;
  std::vector<int> new_index(static_cast<size_t>(mesh.num_nodes()), -1);
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int k = 0; k < 4; ++k) new_index[static_cast<size_t>(mesh.tets(k, e))] = 0;
  }
  int kept = 0;
  for (int& i : new_index) {
    if (i == 0) i = kept++;
  }
  Eigen::Matrix3Xd kept_nodes(3, kept);
  std::vector<std::size_t> kept_tags(static_cast<size_t>(kept));
  for (size_t i = 0; i < new_index.size(); ++i) {
    if (new_index[i] < 0) continue;
    kept_nodes.col(new_index[i]) = mesh.nodes.col(static_cast<Eigen::Index>(i));
    kept_tags[static_cast<size_t>(new_index[i])] = read->node_tags[i];
  }
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int k = 0; k < 4; ++k) mesh.tets(k, e) = new_index[static_cast<size_t>(mesh.tets(k, e))];
  }
  for (auto& [name, group] : mesh.node_groups) {
    std::vector<int> kept_group;
    for (const int i : group) {
      if (new_index[static_cast<size_t>(i)] >= 0) {
        kept_group.push_back(new_index[static_cast<size_t>(i)]);
      }
    }
    group = std::move(kept_group);
  }
  mesh.nodes = std::move(kept_nodes);
  read->node_tags = std::move(kept_tags);
}

}  // namespace

GmshMeshRead ReadGmshModel(const std::string& source, double length_unit_m,
                           bool drop_unused_nodes) {
  // Nodes, sorted by tag.
  std::vector<std::size_t> raw_tags;
  std::vector<double> raw_coords, raw_params;
  Gmsh(source, "read the nodes", [&] {
    gmsh::model::mesh::getNodes(raw_tags, raw_coords, raw_params, -1, -1, false, false);
  });
  std::vector<size_t> order(raw_tags.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&raw_tags](size_t a, size_t b) { return raw_tags[a] < raw_tags[b]; });
  std::vector<std::size_t> node_tags(raw_tags.size());
  Eigen::Matrix3Xd nodes(3, static_cast<Eigen::Index>(raw_tags.size()));
  for (size_t i = 0; i < order.size(); ++i) {
    node_tags[i] = raw_tags[order[i]];
    for (int k = 0; k < 3; ++k) {
      nodes(k, static_cast<Eigen::Index>(i)) = raw_coords[3 * order[i] + k] * length_unit_m;
    }
    if (i > 0 && node_tags[i] == node_tags[i - 1]) {
      Fail(source, "node " + std::to_string(node_tags[i]) + " is defined twice");
    }
  }
  const TagIndex index(node_tags);

  // Volume elements: 4-node tets only.
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  Gmsh(source, "read the elements",
       [&] { gmsh::model::mesh::getElements(types, element_tags, element_nodes, 3, -1); });
  size_t num_tets = 0;
  for (size_t t = 0; t < types.size(); ++t) {
    if (types[t] != kGmshTet4 && !element_tags[t].empty()) {
      Fail(source, "element " + std::to_string(element_tags[t].front()) +
                       " is a volume element of type " + ElementTypeName(types[t]) +
                       ", but only linear 4-node tetrahedra (MSH type 4) are supported (" +
                       std::to_string(element_tags[t].size()) + " such elements)");
    }
    if (types[t] == kGmshTet4) num_tets += element_tags[t].size();
  }
  if (num_tets == 0) {
    Fail(source,
         "no tetrahedra (MSH type 4) in the mesh (does it have a 3D mesh, and, "
         "if it has physical groups, a Physical Volume?)");
  }

  GmshMeshRead read;
  read.tet_tags.reserve(num_tets);
  Eigen::Matrix4Xi tets(4, static_cast<Eigen::Index>(num_tets));
  Eigen::Index e = 0;
  for (size_t t = 0; t < types.size(); ++t) {
    if (types[t] != kGmshTet4) continue;
    for (size_t j = 0; j < element_tags[t].size(); ++j, ++e) {
      read.tet_tags.push_back(element_tags[t][j]);
      for (int k = 0; k < 4; ++k) {
        const std::size_t tag = element_nodes[t][4 * j + k];
        const int i = index.Find(tag);
        if (i < 0) {
          Fail(source, "element " + std::to_string(element_tags[t][j]) + " refers to node " +
                           std::to_string(tag) + ", which does not exist");
        }
        tets(k, e) = i;
      }
      const double volume = TetSignedVolume(nodes.col(tets(0, e)), nodes.col(tets(1, e)),
                                            nodes.col(tets(2, e)), nodes.col(tets(3, e)));
      if (volume < 0.0) std::swap(tets(2, e), tets(3, e));
    }
  }

  // Physical groups of any dimension -> node groups by name.
  std::map<std::string, std::vector<int>> groups;
  gmsh::vectorpair physicals;
  Gmsh(source, "read the physical groups", [&] { gmsh::model::getPhysicalGroups(physicals, -1); });
  for (const auto& [dim, tag] : physicals) {
    std::string name;
    std::vector<std::size_t> tags;
    std::vector<double> coords;
    Gmsh(source, "read a physical group", [&, dim = dim, tag = tag] {
      gmsh::model::getPhysicalName(dim, tag, name);
      gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, tags, coords);
    });
    if (name.empty()) name = "physical_" + std::to_string(dim) + "_" + std::to_string(tag);
    std::vector<int>& group = groups[name];
    for (const std::size_t node_tag : tags) {
      const int i = index.Find(node_tag);
      if (i < 0) {
        Fail(source, "physical group '" + name + "' refers to node " + std::to_string(node_tag) +
                         ", which does not exist");
      }
      group.push_back(i);
    }
  }
  for (auto& [name, group] : groups) {
    std::sort(group.begin(), group.end());
    group.erase(std::unique(group.begin(), group.end()), group.end());
  }

  read.mesh.nodes = std::move(nodes);
  read.mesh.tets = std::move(tets);
  read.mesh.node_groups = std::move(groups);
  read.node_tags = std::move(node_tags);
  if (drop_unused_nodes) DropUnusedNodes(&read);
  return read;
}

}  // namespace femservo::fem::internal
