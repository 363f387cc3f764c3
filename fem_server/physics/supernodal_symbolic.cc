#include "fem_server/physics/supernodal_symbolic.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

namespace femservo::fem {
namespace {

using Graph = std::vector<std::vector<int>>;

// order[k] = old node eliminated k-th.
std::vector<int> AmdOrder(const Graph& g) {
  const int n = static_cast<int>(g.size());
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 1.0);
    for (int j : g[i]) t.emplace_back(i, j, 1.0);
  }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
  Eigen::AMDOrdering<int>()(a, p);
  // Eigen's convention (SimplicialCholesky): p.indices()[new] = old.
  return std::vector<int>(p.indices().data(), p.indices().data() + n);
}

// Recursive coordinate bisection: the separator (nodes of the lower half
// touching the upper half) is ordered after both halves.
void Dissect(const Graph& g, const Eigen::Matrix3Xd& x, std::vector<int> nodes, std::vector<int>* mark,
             int* stamp, std::vector<int>* order) {
  if (nodes.size() <= 24) {
    order->insert(order->end(), nodes.begin(), nodes.end());
    return;
  }
  Eigen::Vector3d lo = x.col(nodes[0]), hi = lo;
  for (int n : nodes) {
    lo = lo.cwiseMin(x.col(n));
    hi = hi.cwiseMax(x.col(n));
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const size_t mid = nodes.size() / 2;
  std::nth_element(nodes.begin(), nodes.begin() + mid, nodes.end(),
                   [&](int a, int b) { return x(axis, a) < x(axis, b); });
  const double split = x(axis, nodes[mid]);
  const int s_lo = ++*stamp, s_hi = ++*stamp;
  for (int n : nodes) (*mark)[n] = x(axis, n) < split ? s_lo : s_hi;
  std::vector<int> low, high, sep;
  for (int n : nodes) {
    if ((*mark)[n] == s_hi) {
      high.push_back(n);
      continue;
    }
    bool touches = false;
    for (int m : g[n]) touches = touches || (*mark)[m] == s_hi;
    (touches ? sep : low).push_back(n);
  }
  if (low.empty() || high.empty()) {  // cannot split (coincident coordinates)
    order->insert(order->end(), nodes.begin(), nodes.end());
    return;
  }
  Dissect(g, x, std::move(low), mark, stamp, order);
  Dissect(g, x, std::move(high), mark, stamp, order);
  order->insert(order->end(), sep.begin(), sep.end());
}

// Elimination tree of the graph in the new numbering (Liu's algorithm).
std::vector<int> EliminationTree(const Graph& g_new) {
  const int n = static_cast<int>(g_new.size());
  std::vector<int> parent(n, -1), anc(n, -1);
  for (int j = 0; j < n; ++j) {
    for (int i : g_new[j]) {
      if (i >= j) continue;
      int r = i;
      while (anc[r] != -1 && anc[r] != j) {
        const int next = anc[r];
        anc[r] = j;
        r = next;
      }
      if (anc[r] == -1) {
        anc[r] = j;
        parent[r] = j;
      }
    }
  }
  return parent;
}

Graph Renumber(const Graph& g, const std::vector<int>& new_of_old) {
  Graph out(g.size());
  for (size_t i = 0; i < g.size(); ++i) {
    auto& row = out[new_of_old[i]];
    for (int j : g[i]) row.push_back(new_of_old[j]);
    std::sort(row.begin(), row.end());
  }
  return out;
}

}  // namespace

SupernodalSymbolic::SupernodalSymbolic(const Graph& adjacency, Ordering ordering,
                                       const Eigen::Matrix3Xd& coords) {
  const int n = static_cast<int>(adjacency.size());
  for (int i = 0; i < n; ++i) {
    for (int j : adjacency[i]) {
      if (j < 0 || j >= n || j == i ||
          std::find(adjacency[j].begin(), adjacency[j].end(), i) == adjacency[j].end()) {
        std::ostringstream os;
        os << "SupernodalSymbolic: bad adjacency " << i << " -> " << j << " (" << n << " nodes)";
        throw std::invalid_argument(os.str());
      }
    }
  }
  std::vector<int> order;
  if (ordering == Ordering::kAuto) ordering = n < 1500 ? Ordering::kAmd : Ordering::kNestedDissection;
  if (ordering == Ordering::kAmd) {
    order = AmdOrder(adjacency);
  } else if (ordering == Ordering::kNestedDissection) {
    if (coords.cols() != n) throw std::invalid_argument("SupernodalSymbolic: coords size mismatch");
    std::vector<int> all(n), mark(n, 0);
    std::iota(all.begin(), all.end(), 0);
    int stamp = 0;
    Dissect(adjacency, coords, all, &mark, &stamp, &order);
  } else {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
  }
  std::vector<int> p0(n);
  for (int k = 0; k < n; ++k) p0[order[k]] = k;

  // Postorder the elimination tree so that supernodes and subtrees are
  // contiguous (the multifrontal update stack relies on it).
  std::vector<int> parent0 = EliminationTree(Renumber(adjacency, p0));
  std::vector<std::vector<int>> kids(n);
  for (int j = 0; j < n; ++j) {
    if (parent0[j] >= 0) kids[parent0[j]].push_back(j);
  }
  std::vector<int> post_of(n);
  int next = 0;
  for (int root = 0; root < n; ++root) {
    if (parent0[root] != -1) continue;
    std::vector<size_t> pos(1, 0);
    std::vector<int> path(1, root);
    while (!path.empty()) {
      const int v = path.back();
      if (pos.back() < kids[v].size()) {
        const int c = kids[v][pos.back()++];
        path.push_back(c);
        pos.push_back(0);
      } else {
        post_of[v] = next++;
        path.pop_back();
        pos.pop_back();
      }
    }
  }
  new_of_old_.resize(n);
  for (int i = 0; i < n; ++i) new_of_old_[i] = post_of[p0[i]];
  const Graph g = Renumber(adjacency, new_of_old_);
  const std::vector<int> parent = EliminationTree(g);

  // Node-level column structures of L (rows > j).
  std::vector<std::vector<int>> st(n);
  std::vector<std::vector<int>> children(n);
  for (int j = 0; j < n; ++j) {
    if (parent[j] >= 0) children[parent[j]].push_back(j);
  }
  std::vector<int> merged;
  for (int j = 0; j < n; ++j) {
    std::vector<int>& s = st[j];
    for (int i : g[j]) {
      if (i > j) s.push_back(i);
    }
    for (int c : children[j]) {
      merged.clear();
      std::set_union(s.begin(), s.end(), st[c].begin(), st[c].end(), std::back_inserter(merged));
      merged.erase(std::remove(merged.begin(), merged.end(), j), merged.end());
      s.swap(merged);
    }
  }

  // Fundamental supernodes, then relaxed amalgamation of a child that
  // immediately precedes its parent (thresholds in nodes, as CHOLMOD's in columns / 3).
  struct Sn {
    int first, last;
    double zeros;
  };
  std::vector<Sn> sns;
  for (int j = 0; j < n; ++j) {
    if (j > 0 && parent[j - 1] == j && st[j - 1].size() == st[j].size() + 1) {
      sns.back().last = j;
    } else {
      sns.push_back({j, j, 0.0});
    }
  }
  std::vector<Sn> out;
  for (Sn p : sns) {
    while (!out.empty() && parent[out.back().last] == p.first) {
      const Sn& c = out.back();
      const double nc = c.last - c.first + 1, np = p.last - p.first + 1;
      const double nb_p = static_cast<double>(st[p.last].size());
      const double nb_c = static_cast<double>(st[c.last].size());
      const double added = nc * (np + nb_p - nb_c);
      const double cols = nc + np;
      const double total = cols * (cols + 1) / 2 + cols * nb_p;
      const double frac = (c.zeros + p.zeros + added) / total;
      const bool merge = cols <= 2 || (cols <= 6 && frac < 0.8) || (cols <= 16 && frac < 0.1) ||
                         frac < 0.05;
      if (!merge) break;
      p.first = c.first;
      p.zeros += c.zeros + added;
      out.pop_back();
    }
    out.push_back(p);
  }

  const int ns = static_cast<int>(out.size());
  first_node_.resize(ns + 1);
  node_to_sn_.resize(n);
  for (int s = 0; s < ns; ++s) {
    first_node_[s] = out[s].first;
    for (int j = out[s].first; j <= out[s].last; ++j) node_to_sn_[j] = s;
  }
  first_node_[ns] = n;
  row_ptr_.assign(1, 0);
  l_offset_.assign(1, 0);
  parent_.assign(ns, -1);
  for (int s = 0; s < ns; ++s) {
    for (int j = out[s].first; j <= out[s].last; ++j) {
      for (int a = 0; a < 3; ++a) rows_.push_back(3 * j + a);
    }
    for (int i : st[out[s].last]) {
      for (int a = 0; a < 3; ++a) rows_.push_back(3 * i + a);
    }
    row_ptr_.push_back(static_cast<int>(rows_.size()));
    l_offset_.push_back(l_offset_.back() + static_cast<long>(num_rows(s)) * num_cols(s));
    const int pj = parent[out[s].last];
    parent_[s] = pj < 0 ? -1 : node_to_sn_[pj];
    max_front_ = std::max(max_front_, num_rows(s));
    max_below_ = std::max(max_below_, num_rows(s) - num_cols(s));
  }
  std::vector<std::vector<int>> sn_kids(ns);
  for (int s = 0; s < ns; ++s) {
    if (parent_[s] >= 0) sn_kids[parent_[s]].push_back(s);
  }
  child_ptr_.assign(1, 0);
  for (int s = 0; s < ns; ++s) {
    children_.insert(children_.end(), sn_kids[s].begin(), sn_kids[s].end());
    child_ptr_.push_back(static_cast<int>(children_.size()));
  }
  rel_ptr_.assign(1, 0);
  for (int c = 0; c < ns; ++c) {
    const int p = parent_[c];
    for (int a = num_cols(c); a < num_rows(c); ++a) {
      const int* r = rows(p);
      const int* it = std::lower_bound(r, r + num_rows(p), rows(c)[a]);
      if (it == r + num_rows(p) || *it != rows(c)[a]) {
        throw std::logic_error("SupernodalSymbolic: child row missing from parent front");
      }
      rel_.push_back(static_cast<int>(it - r));
      // The extend-add relies on node triples staying consecutive.
      if ((a - num_cols(c)) % 3 != 0 && rel_.back() != rel_[rel_.size() - 2] + 1) {
        throw std::logic_error("SupernodalSymbolic: a node's DOFs are not consecutive in its parent front");
      }
    }
    rel_ptr_.push_back(static_cast<int>(rel_.size()));
  }
  SplitLanes();
}

// Two-core split of the supernode tree: walk down from the roots, expanding
// the largest subtree (it joins the top lane) until the remaining subtrees
// can be dealt to two lanes with at most 55 % of their flops in one. Lanes 0
// and 1 are then independent (no front of one updates a front of the other).
void SupernodalSymbolic::SplitLanes() {
  const int ns = num_supernodes();
  std::vector<double> sub(ns, 0.0);
  std::vector<int> first(ns);
  for (int s = 0; s < ns; ++s) {
    const double nc = num_cols(s), nb = num_rows(s) - num_cols(s);
    sub[s] += nc * nc * nc / 3.0 + nb * nc * nc + nb * nb * nc;
    first[s] = s;
  }
  for (int s = 0; s < ns; ++s) {
    if (parent_[s] >= 0) {
      sub[parent_[s]] += sub[s];
      first[parent_[s]] = std::min(first[parent_[s]], first[s]);
    }
  }
  lane_.assign(ns, kTopLane);
  std::vector<int> candidates;
  for (int s = 0; s < ns; ++s) {
    if (parent_[s] < 0) candidates.push_back(s);
  }
  std::vector<int> bin_of;
  for (int round = 0; round < 64 && !candidates.empty(); ++round) {
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return sub[a] > sub[b]; });
    double bins[2] = {0.0, 0.0}, total = 0.0;
    bin_of.assign(candidates.size(), 0);
    for (size_t k = 0; k < candidates.size(); ++k) {
      const int b = bins[0] <= bins[1] ? 0 : 1;
      bins[b] += sub[candidates[k]];
      bin_of[k] = b;
      total += sub[candidates[k]];
    }
    const int c = candidates.front();
    const bool balanced = candidates.size() >= 2 && std::max(bins[0], bins[1]) <= 0.55 * total;
    if (balanced || children_begin(c) == children_end(c)) break;
    candidates.erase(candidates.begin());
    candidates.insert(candidates.end(), children_begin(c), children_end(c));
    bin_of.clear();
  }
  if (candidates.size() >= 2 && bin_of.size() == candidates.size()) {
    for (size_t k = 0; k < candidates.size(); ++k) {
      for (int s = first[candidates[k]]; s <= candidates[k]; ++s) lane_[s] = bin_of[k];
    }
  }
  for (int s = 0; s < ns; ++s) {
    if (parent_[s] >= 0 && lane_[s] != lane_[parent_[s]] && lane_[parent_[s]] != kTopLane) {
      throw std::logic_error("SupernodalSymbolic: lanes are not closed subtrees");
    }
  }
  for (auto& l : lane_supernodes_) l.clear();
  for (int s = 0; s < ns; ++s) lane_supernodes_[lane_[s]].push_back(s);

  // Update matrices: one stack per lane (postorder within a lane keeps its
  // children on top), the lanes one after the other in one buffer.
  update_offset_.assign(ns, 0);
  long base = 0;
  for (int l = 0; l < 3; ++l) {
    long top = 0, peak = 0;
    for (int s : lane_supernodes_[l]) {
      for (const int* c = children_begin(s); c != children_end(s); ++c) {
        if (lane_[*c] == l) top -= static_cast<long>(num_rows(*c) - num_cols(*c)) * (num_rows(*c) - num_cols(*c));
      }
      update_offset_[s] = base + top;
      top += static_cast<long>(num_rows(s) - num_cols(s)) * (num_rows(s) - num_cols(s));
      peak = std::max(peak, top);
    }
    base += peak;
  }
  update_size_ = base;
  top_index_.assign(num_dofs(), -1);
  num_top_dofs_ = 0;
  for (int s : lane_supernodes_[kTopLane]) {
    for (int d = first_dof(s); d < first_dof(s) + num_cols(s); ++d) top_index_[d] = num_top_dofs_++;
  }
}

SupernodalSymbolic::BlockTarget SupernodalSymbolic::Target(int row_node, int col_node) const {
  const int s = node_to_sn_[col_node];
  const int* r = rows(s);
  const int* it = std::lower_bound(r, r + num_rows(s), 3 * row_node);
  if (row_node < col_node || it == r + num_rows(s) || *it != 3 * row_node) {
    std::ostringstream os;
    os << "SupernodalSymbolic::Target: block (" << row_node << ", " << col_node << ") not in the pattern";
    throw std::logic_error(os.str());
  }
  const int local_row = static_cast<int>(it - r);
  const int local_col = 3 * col_node - first_dof(s);
  return {s, local_row + local_col * num_rows(s)};
}

long SupernodalSymbolic::nnz_l() const {
  long nnz = 0;
  for (int s = 0; s < num_supernodes(); ++s) {
    const long nc = num_cols(s), nr = num_rows(s);
    nnz += nc * (nc + 1) / 2 + (nr - nc) * nc;
  }
  return nnz;
}

double SupernodalSymbolic::factor_flops() const {
  double flops = 0.0;
  for (int s = 0; s < num_supernodes(); ++s) {
    const double nc = num_cols(s), nb = num_rows(s) - num_cols(s);
    flops += nc * nc * nc / 3.0 + nb * nc * nc + nb * nb * nc;
  }
  return flops;
}

}  // namespace femservo::fem
