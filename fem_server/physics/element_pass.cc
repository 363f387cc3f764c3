#include "fem_server/physics/element_pass.h"

#include <algorithm>

#include "fem_server/physics/tet_element.h"

namespace femservo::fem {
namespace {

// Adds the forces and K blocks of the listed tets (eq. 4, 14) into f_el and
// k_values; returns how many are inverted.
int EvaluateTets(const FemModel& model, FemData* data, const int* list, int count) {
  const Eigen::Matrix4Xi& tets = model.mesh().tets;
  const Eigen::Vector2d& lame = model.lame();
  const RotationMethod method = model.params().rotation;
  TetState st;
  Eigen::Matrix<double, 3, 4> xe;
  int inverted = 0;
  for (int i = 0; i < count; ++i) {
    const int t = list[i];
    for (int a = 0; a < 4; ++a) xe.col(a) = data->x.col(tets(a, t));
    const TetRest& rest = model.tet_rest(t);
    EvaluateTet(rest, xe, lame, method, &st);
    data->rotations[t] = st.rotation;
    data->inverted[t] = st.inverted;
    inverted += st.inverted;
    for (int a = 0; a < 4; ++a) data->f_el.col(tets(a, t)) += st.force.col(a);
    // K_ab = V (lambda c_a c_b^T + mu c_b c_a^T + mu (c_a . c_b) I), K_ba = K_ab^T.
    const Eigen::Matrix<double, 3, 4>& c = st.rotated_grad;
    const Eigen::Matrix<double, 3, 4> lc = (rest.volume * lame[0]) * c;
    const Eigen::Matrix<double, 3, 4> mc = (rest.volume * lame[1]) * c;
    double* k = data->k_values.data();
    for (int a = 0; a < 4; ++a) {
      for (int b = a; b < 4; ++b) {
        const double d = mc.col(a).dot(c.col(b));
        double* kab = k + 9 * model.tet_slot(t, a, b);
        if (a == b) {
          for (int q = 0; q < 3; ++q) {
            for (int r = 0; r < 3; ++r) kab[r + 3 * q] += lc(r, a) * c(q, a) + c(r, a) * mc(q, a);
            kab[4 * q] += d;
          }
          continue;
        }
        double* kba = k + 9 * model.tet_slot(t, b, a);
        for (int q = 0; q < 3; ++q) {
          for (int r = 0; r < 3; ++r) {
            const double v = lc(r, a) * c(q, b) + c(r, b) * mc(q, a);
            kab[r + 3 * q] += v;
            kba[q + 3 * r] += v;
          }
          kab[4 * q] += d;
          kba[4 * q] += d;
        }
      }
    }
  }
  return inverted;
}

struct Task {
  const FemModel* model;
  FemData* data;
  int phase;     // 0: zero the second halves, 1: tets of group 1
  int inverted;  // of group 1
};

void ZeroHalf(FemData* data, int half) {
  const size_t nk = data->k_values.size(), mid = nk / 2;
  std::fill(data->k_values.begin() + (half == 0 ? 0 : mid), data->k_values.begin() + (half == 0 ? mid : nk), 0.0);
  const Eigen::Index n = data->f_el.cols(), nmid = n / 2;
  data->f_el.middleCols(half == 0 ? 0 : nmid, half == 0 ? nmid : n - nmid).setZero();
}

void WorkerPart(void* p) {
  Task* t = static_cast<Task*>(p);
  if (t->phase == 0) {
    ZeroHalf(t->data, 1);
    return;
  }
  const std::vector<int>& g = t->model->tet_split().groups[1];
  t->inverted = EvaluateTets(*t->model, t->data, g.data(), static_cast<int>(g.size()));
}

}  // namespace

bool EvaluateElasticForcesIfMoved(const FemModel& model, FemData* data) {
  if (data->elements_current && data->x_elements == data->x) return false;
  EvaluateElasticForces(model, data);
  return true;
}

void EvaluateElasticForces(const FemModel& model, FemData* data) {
  data->x_elements = data->x;
  data->elements_current = true;
  WorkerThread* worker = data->worker.get();
  const TetSplit& split = model.tet_split();
  if (worker == nullptr || split.groups[0].empty() || split.groups[1].empty()) {
    std::fill(data->k_values.begin(), data->k_values.end(), 0.0);
    data->f_el.setZero();
    data->num_inverted = EvaluateTets(model, data, model.tet_order().data(), model.num_tets());
    return;
  }
  // Two threads: zero the halves, then the two groups that share no node,
  // then the tets between them on this thread.
  Task task{&model, data, 0, 0};
  worker->Start(WorkerPart, &task);
  ZeroHalf(data, 0);
  worker->Wait();
  task.phase = 1;
  worker->Start(WorkerPart, &task);
  const std::vector<int>& g0 = split.groups[0];
  int inverted = EvaluateTets(model, data, g0.data(), static_cast<int>(g0.size()));
  worker->Wait();
  const std::vector<int>& g2 = split.groups[2];
  inverted += EvaluateTets(model, data, g2.data(), static_cast<int>(g2.size()));
  data->num_inverted = inverted + task.inverted;
}

}  // namespace femservo::fem
