#include "fem_server/physics/fem_model.h"

#include "fem_server/physics/tet_kernels.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace femservo::fem {
namespace {

std::vector<NodeKind> Kinds(int n, const NodePartition& p) {
  std::vector<NodeKind> kind(n, NodeKind::kOther);
  for (int i : p.feature) kind[i] = NodeKind::kFeature;
  for (int i : p.manipulated) kind[i] = NodeKind::kManipulated;
  for (int i : p.fixed) kind[i] = NodeKind::kFixed;
  return kind;
}

bool IsFree(NodeKind k) { return k == NodeKind::kFeature || k == NodeKind::kOther; }

// Validates the inputs, then analyses the free-node graph (free nodes in
// increasing mesh order).
SupernodalSymbolic AnalyzeFree(const TetMesh& mesh, const FemParams& params,
                               const NodePartition& partition, Ordering ordering) {
  params.Validate();
  const int n = mesh.num_nodes();
  if (mesh.nodes.rows() != 3 || mesh.tets.rows() != 4 || mesh.num_tets() == 0) {
    std::ostringstream os;
    os << "FemModel: mesh has " << mesh.num_tets() << " tets (need >= 1)";
    throw std::invalid_argument(os.str());
  }
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int a = 0; a < 4; ++a) {
      if (mesh.tets(a, t) < 0 || mesh.tets(a, t) >= n) {
        std::ostringstream os;
        os << "FemModel: tet " << t << " refers to node " << mesh.tets(a, t) << " outside [0, " << n << ")";
        throw std::invalid_argument(os.str());
      }
    }
  }
  partition.Validate(n);
  const std::vector<NodeKind> kind = Kinds(n, partition);
  std::vector<int> old(n, -1);
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (IsFree(kind[i])) old[i] = nf++;
  }
  std::vector<std::vector<int>> g(nf);
  Eigen::Matrix3Xd coords(3, nf);
  for (int i = 0; i < n; ++i) {
    if (old[i] >= 0) coords.col(old[i]) = mesh.nodes.col(i);
  }
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const int i = old[mesh.tets(a, t)], j = old[mesh.tets(b, t)];
        if (a != b && i >= 0 && j >= 0 && i != j) g[i].push_back(j);
      }
    }
  }
  for (auto& row : g) {
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  }
  return SupernodalSymbolic(g, ordering, coords);
}

// One flag per supernode: on the path from a listed free node's supernode to
// the root (a set closed under parent).
std::vector<char> PathsToRoot(const SupernodalSymbolic& symbolic, const std::vector<int>& free_nodes) {
  const int ns = symbolic.num_supernodes();
  std::vector<int> supernode_of;  // free node -> its supernode (supernodes hold consecutive nodes)
  for (int s = 0; s < ns; ++s) supernode_of.insert(supernode_of.end(), symbolic.num_cols(s) / 3, s);
  std::vector<char> on(std::max(1, ns), 0);
  for (int u : free_nodes) {
    for (int s = supernode_of[u]; s >= 0 && on[s] == 0; s = symbolic.parent(s)) on[s] = 1;
  }
  return on;
}

}  // namespace

FemModel::FemModel(TetMesh mesh, const FemParams& params, NodePartition partition, Ordering ordering)
    : mesh_(std::move(mesh)),
      params_(params),
      partition_(std::move(partition)),
      symbolic_(AnalyzeFree(mesh_, params_, partition_, ordering)) {
  const int n = mesh_.num_nodes();
  lame_ = LameParameters(params_.young_modulus, params_.poisson_ratio);
  kind_ = Kinds(n, partition_);
  free_index_.assign(n, -1);
  manip_index_.assign(n, -1);
  int old = 0;
  for (int i = 0; i < n; ++i) {
    if (IsFree(kind_[i])) free_index_[i] = symbolic_.new_of_old()[old++];
  }
  free_nodes_.assign(old, -1);
  for (int i = 0; i < n; ++i) {
    if (free_index_[i] >= 0) free_nodes_[free_index_[i]] = i;
  }
  for (int i : partition_.feature) feature_free_.push_back(free_index_[i]);
  feature_paths_ = PathsToRoot(symbolic_, feature_free_);
  for (size_t k = 0; k < partition_.manipulated.size(); ++k) {
    manip_index_[partition_.manipulated[k]] = static_cast<int>(k);
  }

  // Rest data and masses.
  const int ne = mesh_.num_tets();
  rest_.reserve(ne);
  lumped_mass_.assign(n, 0.0);
  for (int t = 0; t < ne; ++t) {
    Eigen::Matrix<double, 3, 4> x;
    for (int a = 0; a < 4; ++a) x.col(a) = mesh_.nodes.col(mesh_.tets(a, t));
    try {
      rest_.push_back(MakeTetRest(x));
    } catch (const std::invalid_argument& e) {
      std::ostringstream os;
      os << "FemModel: tet " << t << ": " << e.what();
      throw std::invalid_argument(os.str());
    }
    const double m = params_.density * rest_.back().volume;
    total_mass_ += m;
    for (int a = 0; a < 4; ++a) lumped_mass_[mesh_.tets(a, t)] += m / 4.0;
  }

  packed_rest_.reserve(static_cast<size_t>(tet_kernels::kPackedRest) * ne);
  for (const TetRest& r : rest_) {
    packed_rest_.insert(packed_rest_.end(), r.dm_inv.data(), r.dm_inv.data() + 9);
    packed_rest_.insert(packed_rest_.end(), r.grad.data(), r.grad.data() + 12);
    packed_rest_.insert(packed_rest_.end(), r.dm.data(), r.dm.data() + 9);
    packed_rest_.push_back(r.volume);
  }
  tet_split_ = SplitTets(mesh_);
  tet_order_.resize(ne);
  for (int t = 0; t < ne; ++t) tet_order_[t] = t;

  // Full symmetric block pattern.
  std::vector<std::vector<int>> adj(n);
  for (int t = 0; t < ne; ++t) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) adj[mesh_.tets(a, t)].push_back(mesh_.tets(b, t));
    }
  }
  row_ptr_.assign(1, 0);
  for (int i = 0; i < n; ++i) {
    auto& row = adj[i];
    row.push_back(i);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    col_.insert(col_.end(), row.begin(), row.end());
    row_ptr_.push_back(static_cast<int>(col_.size()));
  }
  auto slot = [&](int i, int j) {
    const auto begin = col_.begin() + row_ptr_[i], end = col_.begin() + row_ptr_[i + 1];
    return static_cast<int>(std::lower_bound(begin, end, j) - col_.begin());
  };
  diag_slot_.resize(n);
  for (int i = 0; i < n; ++i) diag_slot_[i] = slot(i, i);
  tet_slots_.resize(16 * static_cast<size_t>(ne));
  mass_coef_.assign(col_.size(), 0.0);
  for (int t = 0; t < ne; ++t) {
    const double m = params_.density * rest_[t].volume;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const int s = slot(mesh_.tets(a, t), mesh_.tets(b, t));
        tet_slots_[16 * t + 4 * a + b] = s;
        if (params_.mass_type == MassType::kConsistent) mass_coef_[s] += m / 20.0 * (a == b ? 2.0 : 1.0);
      }
    }
  }
  if (params_.mass_type == MassType::kLumped) {
    for (int i = 0; i < n; ++i) mass_coef_[diag_slot_[i]] = lumped_mass_[i];
  }

  // Front assembly lists and the free-manipulated coupling.
  std::vector<std::vector<FrontEntry>> per_sn(symbolic_.num_supernodes());
  for (int i = 0; i < n; ++i) {
    const int fi = free_index_[i];
    if (fi < 0) continue;
    for (int s = row_ptr_[i]; s < row_ptr_[i + 1]; ++s) {
      const int j = col_[s];
      const int fj = free_index_[j];
      if (fj >= 0 && fi >= fj) {
        const SupernodalSymbolic::BlockTarget target = symbolic_.Target(fi, fj);
        per_sn[target.supernode].push_back({s, target.offset, i == j ? i : -1});
      } else if (manip_index_[j] >= 0) {
        coupling_.push_back({s, 3 * fi, manip_index_[j]});
      }
    }
  }
  std::vector<int> coupled;
  for (const CouplingEntry& e : coupling_) coupled.push_back(e.free_dof / 3);
  coupling_paths_ = PathsToRoot(symbolic_, coupled);
  front_ptr_.assign(1, 0);
  for (auto& entries : per_sn) {
    front_entries_.insert(front_entries_.end(), entries.begin(), entries.end());
    front_ptr_.push_back(static_cast<int>(front_entries_.size()));
  }
}

}  // namespace femservo::fem
