#include "fem_server/mesh/node_selection.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "fem_server/mesh/surface.h"

namespace femservo::fem {
namespace {

std::string Vec(const Eigen::Vector3d& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

void SortUnique(std::vector<int>* ids) {
  std::sort(ids->begin(), ids->end());
  ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
}

std::vector<int> Intersect(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

void NodeSelection::Validate() const {
  switch (kind) {
    case Kind::kBox:
      if (!(box_min.array() <= box_max.array()).all()) {
        throw std::invalid_argument("NodeSelection: box_min " + Vec(box_min) +
                                    " is not <= box_max " + Vec(box_max));
      }
      break;
    case Kind::kPlane:
      if (!(plane_normal.norm() > 0.0) || !plane_normal.allFinite()) {
        throw std::invalid_argument("NodeSelection: plane_normal " + Vec(plane_normal) +
                                    " must be finite and non-zero");
      }
      if (!(plane_tolerance >= 0.0)) {
        throw std::invalid_argument("NodeSelection: plane_tolerance = " +
                                    std::to_string(plane_tolerance) + " m, must be >= 0");
      }
      break;
    case Kind::kNearest:
      if (points.cols() == 0) {
        throw std::invalid_argument("NodeSelection: kind nearest needs at least one point");
      }
      break;
    case Kind::kIds:
      break;
  }
}

std::vector<int> SelectNodesInBox(const TetMesh& mesh,
                                  const Eigen::Ref<const Eigen::Vector3d>& box_min,
                                  const Eigen::Ref<const Eigen::Vector3d>& box_max) {
  if (!(box_min.array() <= box_max.array()).all()) {
    throw std::invalid_argument("SelectNodesInBox: box_min " + Vec(box_min) +
                                " is not <= box_max " + Vec(box_max));
  }
  std::vector<int> ids;
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    if ((mesh.nodes.col(i).array() >= box_min.array()).all() &&
        (mesh.nodes.col(i).array() <= box_max.array()).all()) {
      ids.push_back(i);
    }
  }
  return ids;
}

std::vector<int> SelectNodesOnPlane(const TetMesh& mesh,
                                    const Eigen::Ref<const Eigen::Vector3d>& point,
                                    const Eigen::Ref<const Eigen::Vector3d>& normal,
                                    double tolerance) {
  const double norm = normal.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("SelectNodesOnPlane: normal " + Vec(normal) +
                                " must be finite and non-zero");
  }
  if (!(tolerance >= 0.0)) {
    throw std::invalid_argument("SelectNodesOnPlane: tolerance = " + std::to_string(tolerance) +
                                " m, must be >= 0");
  }
  const Eigen::Vector3d n = normal / norm;
  std::vector<int> ids;
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const double distance = n.dot(mesh.nodes.col(i) - point);
    if (std::abs(distance) <= tolerance) ids.push_back(i);
  }
  return ids;
}

std::vector<int> SelectNearestNodes(const TetMesh& mesh,
                                    const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                    const std::vector<int>& candidates) {
  if (mesh.num_nodes() == 0)
    throw std::invalid_argument("SelectNearestNodes: the mesh has no node");
  for (const int c : candidates) {
    if (c < 0 || c >= mesh.num_nodes()) {
      throw std::invalid_argument("SelectNearestNodes: candidate node index " + std::to_string(c) +
                                  " outside [0, " + std::to_string(mesh.num_nodes()) + ")");
    }
  }
  const int num_candidates =
      candidates.empty() ? mesh.num_nodes() : static_cast<int>(candidates.size());
  std::vector<int> ids;
  for (Eigen::Index p = 0; p < points.cols(); ++p) {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int c = 0; c < num_candidates; ++c) {
      const int i = candidates.empty() ? c : candidates[static_cast<size_t>(c)];
      const double d2 = (mesh.nodes.col(i) - points.col(p)).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
        best = i;
        best_d2 = d2;
      }
    }
    ids.push_back(best);
  }
  SortUnique(&ids);
  return ids;
}

std::vector<int> SelectNodes(const TetMesh& mesh, const NodeSelection& selection) {
  selection.Validate();
  std::vector<int> surface_nodes;
  if (selection.surface_only) surface_nodes = ExtractSurface(mesh).surface_nodes;
  std::vector<int> ids;
  switch (selection.kind) {
    case NodeSelection::Kind::kBox:
      ids = SelectNodesInBox(mesh, selection.box_min, selection.box_max);
      break;
    case NodeSelection::Kind::kPlane:
      ids = SelectNodesOnPlane(mesh, selection.plane_point, selection.plane_normal,
                               selection.plane_tolerance);
      break;
    case NodeSelection::Kind::kNearest:
      return SelectNearestNodes(mesh, selection.points,
                                selection.surface_only ? surface_nodes : std::vector<int>{});
    case NodeSelection::Kind::kIds:
      for (const int id : selection.ids) {
        if (id < 0 || id >= mesh.num_nodes()) {
          throw std::invalid_argument("NodeSelection: id " + std::to_string(id) + " outside [0, " +
                                      std::to_string(mesh.num_nodes()) +
                                      ") (ids are 0-based node indices)");
        }
      }
      ids = selection.ids;
      SortUnique(&ids);
      break;
  }
  return selection.surface_only ? Intersect(ids, surface_nodes) : ids;
}

void AddNodeGroups(const std::vector<NodeGroupSpec>& specs, TetMesh* mesh) {
  if (mesh == nullptr) throw std::invalid_argument("AddNodeGroups: mesh is null");
  for (const NodeGroupSpec& spec : specs) {
    if (spec.name.empty()) throw std::invalid_argument("AddNodeGroups: a group has no name");
    std::vector<int> group;
    for (size_t r = 0; r < spec.selections.size(); ++r) {
      try {
        const std::vector<int> ids = SelectNodes(*mesh, spec.selections[r]);
        group.insert(group.end(), ids.begin(), ids.end());
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("group '" + spec.name + "', selection " + std::to_string(r) +
                                    ": " + e.what());
      }
    }
    SortUnique(&group);
    mesh->node_groups[spec.name] = std::move(group);
  }
}

}  // namespace femservo::fem
