#include "tests/viewer/synthetic_session.h"

#include <cmath>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

namespace femservo::testing {
namespace {

constexpr int kNx = 9, kNy = 10, kNz = 5;  // 450 nodes
constexpr double kH = 0.01;                // m between nodes

int Node(int i, int j, int k) { return i + kNx * (j + kNy * k); }

// Node position in C at time t: a box 0.5 m in front of the camera, bending in y.
void Position(int i, int j, int k, double t, float* p) {
  const double x = (i - kNx / 2) * kH, z = 0.5 + (k - kNz / 2) * kH;
  const double y = (j - kNy / 2) * kH + 0.01 * std::sin(t) * (x / 0.04) * (x / 0.04);
  p[0] = static_cast<float>(x);
  p[1] = static_cast<float>(y);
  p[2] = static_cast<float>(z);
}

header_t Header(int64_t utime, int64_t seq, const char* frame) {
  header_t h;
  h.utime = utime;
  h.seq = seq;
  h.frame = frame;
  return h;
}

const double kFeature[2][3] = {{-0.03, -0.05, 0.49}, {0.03, -0.05, 0.49}};
const double kTarget[2][3] = {{-0.03, -0.065, 0.49}, {0.03, -0.06, 0.495}};

}  // namespace

fem_state_t SyntheticSession::FemState(int64_t utime, int64_t seq, bool with_tets) const {
  fem_state_t m;
  m.header = Header(utime, seq, "C");
  m.step = seq;
  m.n_nodes = kNodes;
  m.n3 = 3 * kNodes;
  m.x.resize(static_cast<size_t>(m.n3));
  m.v.assign(static_cast<size_t>(m.n3), 0.f);
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) Position(i, j, k, utime * 1e-6, &m.x[3 * static_cast<size_t>(Node(i, j, k))]);
  if (with_tets) {
    for (int k = 0; k + 1 < kNz; ++k)
      for (int j = 0; j + 1 < kNy; ++j)
        for (int i = 0; i + 1 < kNx; ++i) {
          const int c[8] = {Node(i, j, k),     Node(i + 1, j, k),     Node(i + 1, j + 1, k),     Node(i, j + 1, k),
                            Node(i, j, k + 1), Node(i + 1, j, k + 1), Node(i + 1, j + 1, k + 1), Node(i, j + 1, k + 1)};
          // Six tetrahedra around the diagonal 0-6: conforming across cells.
          const int t[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
          for (const auto& tet : t)
            for (int v : tet) m.tets.push_back(c[v]);
        }
  }
  m.n_tets = static_cast<int32_t>(m.tets.size() / 4);
  m.n4 = static_cast<int32_t>(m.tets.size());
  return m;
}

point_cloud_t SyntheticSession::Cloud(int64_t utime, int64_t seq) const {
  point_cloud_t m;
  m.header = Header(utime, seq, "C");
  m.source_seq = seq;
  m.source_utime = utime;
  m.n = cloud_points;
  m.n3 = 3 * cloud_points;
  m.xyz.resize(static_cast<size_t>(m.n3));
  const int side = static_cast<int>(std::ceil(std::sqrt(cloud_points)));
  for (int p = 0; p < cloud_points; ++p) {
    const double u = (p % side) / double(side - 1), w = (p / side) / double(side - 1);
    float pos[3];
    Position(0, 0, 0, utime * 1e-6, pos);
    m.xyz[3 * p] = static_cast<float>(-0.04 + 0.08 * u);
    m.xyz[3 * p + 1] =
        static_cast<float>(-0.05 + 0.01 * std::sin(utime * 1e-6) * std::pow((-0.04 + 0.08 * u) / 0.04, 2));
    m.xyz[3 * p + 2] = static_cast<float>(0.48 + 0.04 * w);
  }
  return m;
}

feature_points_t SyntheticSession::Features(int64_t utime, int64_t seq) const {
  feature_points_t m;
  m.header = Header(utime, seq, "C");
  m.source_seq = seq;
  m.source_utime = utime;
  m.n = 2;
  m.ids = {1, 2};
  m.n3 = 6;
  for (const auto& f : kFeature) m.p_C.insert(m.p_C.end(), f, f + 3);
  m.valid = {true, true};
  m.quality = {1.f, 1.f};
  return m;
}

task_t SyntheticSession::Task(int64_t utime) const {
  task_t m;
  m.header = Header(utime, 0, "C");
  m.task_id = 7;
  m.action = task_t::ACTION_START;
  m.n_features = 2;
  m.feature_ids = {1, 2};
  m.n_steps = 1;
  m.n_targets = 6;
  for (const auto& f : kTarget) m.targets_C.insert(m.targets_C.end(), f, f + 3);
  m.tolerance = 0.002;
  m.hold = 0.3;
  m.timeout = 0;
  m.mac_size = 0;
  return m;
}

deformation_model_t SyntheticSession::Model(int64_t utime, int64_t seq) const {
  deformation_model_t m{};
  m.header = Header(utime, seq, "C");
  m.source_seq = seq;
  m.source_utime = utime;
  m.cloud_seq = seq;
  m.cloud_utime = utime;
  m.n_features = 2;
  m.feature_ids = {1, 2};
  m.n3 = 6;
  m.J_D.assign(6, std::vector<double>(6, 0.0));
  m.J_S.assign(6, std::vector<double>(6, 0.0));
  m.gamma.assign(6, 0.0);
  for (const auto& f : kFeature) m.x_f.insert(m.x_f.end(), {f[0] + 0.002, f[1], f[2]});
  const double X[16] = {1, 0, 0, 0, 0, 1, 0, -0.1, 0, 0, 1, 0.5, 0, 0, 0, 1};
  std::copy(X, X + 16, m.X_CG);
  m.h = 1.0 / 30;
  m.status = deformation_model_t::STATUS_TRACKED;
  m.valid = true;
  m.tracking_residual = 0.0012;
  return m;
}

control_status_t SyntheticSession::Status(int64_t utime, int64_t seq) const {
  control_status_t m{};
  m.header = Header(utime, seq, "C");
  m.task_id = 7;
  m.state = control_status_t::STATE_RUNNING;
  m.n3 = 6;
  const double decay = std::exp(-std::fmod(utime * 1e-6, 20.0) / 3);  // converging, again every 20 s
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) m.error.push_back((kFeature[f][k] - kTarget[f][k]) * decay);
  double s = 0;
  for (double e : m.error) s += e * e;
  m.error_norm = std::sqrt(s);
  m.max_feature_error = m.error_norm;
  m.V_G_C[1] = -0.01 * decay;
  m.V_G_C[3] = 0.02 * decay;
  m.law = "dynamic";
  return m;
}

robot_state_t SyntheticSession::Robot(int64_t utime, int64_t seq) const {
  robot_state_t m{};
  m.header = Header(utime, seq, "B");
  const double X_CG[16] = {1, 0, 0, 0, 0, 1, 0, -0.1, 0, 0, 1, 0.5, 0, 0, 0, 1};
  const double X_BG[16] = {1, 0, 0, 0.5, 0, -1, 0, 0, 0, 0, -1, 0.4, 0, 0, 0, 1};
  std::copy(X_CG, X_CG + 16, m.X_CG);
  std::copy(X_BG, X_BG + 16, m.X_BG);
  m.mode = robot_state_t::MODE_RUNNING;
  m.simulated = true;
  m.twist_scale = 1;
  m.last_cmd_seq = -1;
  return m;
}

void SyntheticSession::WriteLog(const std::string& path, double seconds) const {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error("cannot write " + path);
  const int64_t t0 = 1700000000000000;
  int64_t n = 0;
  auto write = [&](const std::string& channel, int64_t utime, const std::string& data) {
    lcm::LogEvent ev;
    ev.eventnum = n++;
    ev.timestamp = utime;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(data.size());
    ev.data = const_cast<char*>(data.data());
    if (log.writeEvent(&ev) != 0) throw std::runtime_error("cannot write to " + path);
  };
  write("TASK", t0, EncodeMessage(Task(t0)));
  const int frames = static_cast<int>(seconds * 30);
  for (int i = 0; i < frames; ++i) {
    const int64_t t = t0 + 1000 + static_cast<int64_t>(i * 1e6 / 30);
    write("ROBOT_STATE", t, EncodeMessage(Robot(t, i)));
    write("FEM_STATE", t, EncodeMessage(FemState(t, i, i % 150 == 0)));
    write("OBJECT_CLOUD", t, EncodeMessage(Cloud(t, i)));
    write("FEATURE_POINTS", t, EncodeMessage(Features(t, i)));
    write("DEFORMATION_MODEL", t, EncodeMessage(Model(t, i)));
    write("CONTROL_STATUS", t, EncodeMessage(Status(t, i)));
  }
}

}  // namespace femservo::testing
