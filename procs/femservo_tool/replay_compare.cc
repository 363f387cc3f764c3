#include "procs/femservo_tool/replay_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>

#include <Eigen/Core>
#include <lcm/lcm-cpp.hpp>

#include "femservo/control_status_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/wire_schema.h"

namespace femservo::tool {
namespace {

template <class Msg>
bool Decode(const void* data, size_t size, Msg* msg) {
  const wire::TypeSchema* schema = wire::FindTypeByFingerprint(static_cast<uint64_t>(Msg::getHash()));
  if (schema == nullptr || wire::CheckEncoded(*schema, data, size)) return false;
  return msg->decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
}

double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

void Summarise(const std::vector<double>& dev, ChannelComparison* c) {
  c->p50 = Quantile(dev, 0.5);
  c->p95 = Quantile(dev, 0.95);
  c->max = Quantile(dev, 1.0);
}

bool SameBits(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

// The task step of each command, from the CONTROL_STATUS published with it (same seq).
int StepOf(const std::map<int64_t, int32_t>& steps, int64_t seq) {
  const auto it = steps.find(seq);
  return it == steps.end() ? -1 : it->second;
}

// Integral of the commanded linear velocity up to the last command answering
// each FEATURE_POINTS seq; each command lasts until the next (at most 0.1 s).
std::map<int64_t, Eigen::Vector3d> CommandedPath(const std::vector<gripper_cmd_t>& commands) {
  std::map<int64_t, Eigen::Vector3d> path;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t k = 0; k + 1 < commands.size(); ++k) {
    const gripper_cmd_t& m = commands[k];
    const double dt = std::clamp(1e-6 * static_cast<double>(commands[k + 1].header.utime - m.header.utime), 0.0, 0.1);
    if (!m.stop) p += dt * Eigen::Vector3d(m.v[0], m.v[1], m.v[2]);
    if (m.source_seq > 0) path[m.source_seq] = p;
  }
  return path;
}

std::string Fraction(int a, int b) { return std::to_string(a) + " of " + std::to_string(b); }

}  // namespace

void ReplayOutputs::Add(const std::string& channel, const void* data, size_t size) {
  if (channel == channels::kGripperCmd) {
    gripper_cmd_t m;
    if (Decode(data, size, &m)) {
      commands.push_back(std::move(m));
    } else {
      ++rejected;
    }
  } else if (channel == channels::kDeformationModel) {
    deformation_model_t m;
    if (Decode(data, size, &m)) {
      models.push_back(std::move(m));
    } else {
      ++rejected;
    }
  } else if (channel == channels::kControlStatus) {
    control_status_t m;
    if (Decode(data, size, &m)) {
      steps[m.header.seq] = m.step;
    } else {
      ++rejected;
    }
  }
}

std::string ReadReplayOutputs(const std::string& path, ReplayOutputs* out) {
  lcm::LogFile log(path, "r");
  if (!log.good()) return "cannot open the log " + path;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    out->Add(e->channel, e->data, static_cast<size_t>(e->datalen));
  }
  return "";
}

ChannelComparison CompareCommands(const ReplayOutputs& recorded, const ReplayOutputs& fresh, bool exact,
                                  const ReplayTolerance& tol) {
  ChannelComparison c;
  c.channel = channels::kGripperCmd;
  c.recorded = static_cast<int>(recorded.commands.size());
  c.fresh = static_cast<int>(fresh.commands.size());
  c.exact_expected = exact;
  // Key: the inputs. Recorded commands with the same key are used in order.
  using Key = std::tuple<int64_t, int64_t, int32_t>;
  auto key = [exact](const gripper_cmd_t& m, int32_t step) {
    return exact ? Key{m.source_seq, m.model_seq, step} : Key{m.source_seq, -1, step};
  };
  std::map<Key, std::vector<size_t>> by_key;
  for (size_t i = 0; i < recorded.commands.size(); ++i) {
    const gripper_cmd_t& m = recorded.commands[i];
    by_key[key(m, StepOf(recorded.steps, m.header.seq))].push_back(i);
  }
  std::map<Key, size_t> used;
  std::vector<double> dev;

  std::string first_difference;
  for (const gripper_cmd_t& f : fresh.commands) {
    const Key k = key(f, StepOf(fresh.steps, f.header.seq));
    const auto it = by_key.find(k);
    if (it == by_key.end() || used[k] >= it->second.size()) continue;
    const gripper_cmd_t& r = recorded.commands[it->second[used[k]++]];
    ++c.paired;
    if (f.stop != r.stop) {
      ++c.flag_mismatch;
      continue;
    }
    if (f.stop) continue;  // both stopped: nothing to compare
    const double dv = std::sqrt(std::pow(f.v[0] - r.v[0], 2) + std::pow(f.v[1] - r.v[1], 2) +
                                std::pow(f.v[2] - r.v[2], 2));
    dev.push_back(dv);
    if (!exact) continue;
    ++c.same_inputs;
    if (SameBits(f.v, r.v, 3) && SameBits(f.w, r.w, 3)) {
      ++c.identical;
    } else if (first_difference.empty()) {
      char buf[200];
      std::snprintf(buf, sizeof(buf), "first difference: frame seq %lld, model seq %lld, |dv| %.3g m/s",
                    static_cast<long long>(f.source_seq), static_cast<long long>(f.model_seq), dv);
      first_difference = buf;
    }
  }
  Summarise(dev, &c);
  // The commanded gripper path of each run, by camera frame: where each run
  // would have taken the gripper by the time it answered that frame.
  const std::map<int64_t, Eigen::Vector3d> path_r = CommandedPath(recorded.commands);
  const std::map<int64_t, Eigen::Vector3d> path_f = CommandedPath(fresh.commands);
  if (!path_r.empty()) c.path_length = path_r.rbegin()->second.norm();
  for (const auto& [seq, p] : path_r) {
    const auto it = path_f.find(seq);
    if (it != path_f.end()) c.path_max = std::max(c.path_max, (it->second - p).norm());
  }
  if (c.fresh == 0) c.failures.push_back("the fresh controller published no GRIPPER_CMD");
  // The fresh controller also runs before and after the playback: the
  // recorded commands are the ones that must be answered.
  if (c.fresh > 0 && c.paired < tol.min_paired * c.recorded) {
    c.failures.push_back("only " + Fraction(c.paired, c.recorded) + " recorded commands have a fresh counterpart");
  }
  if (dev.empty() && c.fresh > 0) c.failures.push_back("no motion command to compare");
  if (exact && c.identical < c.same_inputs) {
    c.failures.push_back(Fraction(c.same_inputs - c.identical, c.same_inputs) +
                         " commands with the same inputs differ; " + first_difference);
  }
  if (!exact && c.path_max > tol.path_m) {
    char buf[120];
    std::snprintf(buf, sizeof(buf), "commanded gripper path deviation %.2f mm > %.2f mm", 1e3 * c.path_max,
                  1e3 * tol.path_m);
    c.failures.push_back(buf);
  }
  return c;
}

ChannelComparison CompareModels(const std::vector<deformation_model_t>& recorded,
                                const std::vector<deformation_model_t>& fresh, const ReplayTolerance& tol) {
  ChannelComparison c;
  c.channel = channels::kDeformationModel;
  c.recorded = static_cast<int>(recorded.size());
  c.fresh = static_cast<int>(fresh.size());
  // Tracked models from one second after the first tracked one (ROBOT_STATE stamps).
  auto settled_from = [](const std::vector<deformation_model_t>& v) {
    for (const deformation_model_t& m : v) {
      if (m.valid && m.status == deformation_model_t::STATUS_TRACKED) return m.source_utime + 1000000;
    }
    return INT64_MAX;
  };
  const int64_t start = std::max(settled_from(recorded), settled_from(fresh));
  std::map<int64_t, std::vector<const deformation_model_t*>> by_cloud;
  for (const deformation_model_t& m : recorded) {
    if (m.source_utime >= start) by_cloud[m.cloud_seq].push_back(&m);
  }
  int considered = 0;
  for (const deformation_model_t& m : recorded) considered += m.source_utime >= start ? 1 : 0;
  std::vector<double> dev, jac;
  for (const deformation_model_t& f : fresh) {
    if (f.source_utime < start) continue;
    const auto it = by_cloud.find(f.cloud_seq);
    if (it == by_cloud.end()) continue;
    const deformation_model_t* r = nullptr;
    for (const deformation_model_t* m : it->second) {
      if (r == nullptr || std::llabs(m->source_utime - f.source_utime) < std::llabs(r->source_utime - f.source_utime)) {
        r = m;
      }
    }
    if (r->n3 != f.n3 || std::llabs(r->source_utime - f.source_utime) > 50000) continue;
    ++c.paired;
    if (r->status != f.status || r->valid != f.valid) ++c.flag_mismatch;
    if (!r->valid || !f.valid) continue;
    if (r->source_seq == f.source_seq) ++c.same_inputs;
    double worst = 0, dj = 0, nj = 0;
    for (int k = 0; k < f.n3; k += 3) {
      worst = std::max(worst, std::sqrt(std::pow(f.x_f[k] - r->x_f[k], 2) + std::pow(f.x_f[k + 1] - r->x_f[k + 1], 2) +
                                        std::pow(f.x_f[k + 2] - r->x_f[k + 2], 2)));
    }
    for (int i = 0; i < f.n3; ++i) {
      for (int j = 0; j < 6; ++j) {
        dj += std::pow(f.J_D[i][j] - r->J_D[i][j], 2);
        nj += std::pow(r->J_D[i][j], 2);
      }
    }
    dev.push_back(worst);
    jac.push_back(nj > 0 ? std::sqrt(dj / nj) : 0.0);
    if (SameBits(f.x_f.data(), r->x_f.data(), f.n3)) ++c.identical;
  }
  Summarise(dev, &c);
  c.jacobian_p95 = Quantile(jac, 0.95);
  if (considered == 0) c.failures.push_back("no tracked model to compare (fresh fem_server never tracked)");
  if (considered > 0 && c.paired < tol.min_paired * considered) {
    c.failures.push_back("only " + Fraction(c.paired, considered) + " recorded models have a fresh counterpart");
  }
  char buf[120];
  if (c.p95 > tol.feature_m) {
    std::snprintf(buf, sizeof(buf), "feature deviation p95 %.2f mm > %.2f mm", 1e3 * c.p95, 1e3 * tol.feature_m);
    c.failures.push_back(buf);
  }
  if (c.jacobian_p95 > tol.jacobian_rel) {
    std::snprintf(buf, sizeof(buf), "J_D deviation p95 %.1f %% > %.1f %%", 1e2 * c.jacobian_p95, 1e2 * tol.jacobian_rel);
    c.failures.push_back(buf);
  }
  return c;
}

bool PrintComparisons(const std::vector<ChannelComparison>& comparisons) {
  bool ok = true;
  for (const ChannelComparison& c : comparisons) {
    const bool model = c.channel == channels::kDeformationModel;
    std::printf("%-18s recorded %5d  fresh %5d  paired %5d", c.channel.c_str(), c.recorded, c.fresh, c.paired);
    if (c.exact_expected) {
      std::printf("  same inputs %5d  identical %5d", c.same_inputs, c.identical);
    }
    if (model) {
      std::printf("  x_f deviation p50 %.2f p95 %.2f max %.2f mm  J_D p95 %.1f %%", 1e3 * c.p50, 1e3 * c.p95,
                  1e3 * c.max, 1e2 * c.jacobian_p95);
    } else {
      std::printf("  twist deviation p50 %.1f p95 %.1f mm/s  path deviation max %.2f mm (net path %.1f mm)", 1e3 * c.p50,
                  1e3 * c.p95, 1e3 * c.path_max, 1e3 * c.path_length);
    }
    std::printf("  status/stop differ %d\n", c.flag_mismatch);
    for (const std::string& f : c.failures) std::printf("  FAIL %s: %s\n", c.channel.c_str(), f.c_str());
    ok = ok && c.failures.empty();
  }
  std::printf("replay check: %s\n", ok ? "PASS" : "FAIL");
  std::fflush(stdout);
  return ok;
}

}  // namespace femservo::tool
