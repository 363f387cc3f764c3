#include "fem_server/physics/element_pass.h"

#include <algorithm>

#include "fem_server/physics/tet_kernels.h"

namespace femservo::fem {
namespace {

// Adds the forces and K blocks of the listed tets (eq. 4, 14) into f_el and
// k_values; returns how many are inverted.
int EvaluateTets(const FemModel& model, FemData* data, const int* list, int count) {
  static_assert(sizeof(Eigen::Matrix3d) == 9 * sizeof(double), "rotations are read as 9 doubles each");
  tet_kernels::TetBatch batch;
  batch.list = list;
  batch.count = count;
  batch.tets = model.mesh().tets.data();
  batch.x = data->x.data();
  batch.rest = model.packed_rest();
  batch.slots = &model.tet_slot(0, 0, 0);
  batch.lambda = model.lame()[0];
  batch.mu = model.lame()[1];
  batch.gram_schmidt = model.params().rotation == RotationMethod::kGramSchmidt;
  batch.rotations = data->rotations.front().data();
  batch.inverted = data->inverted.data();
  batch.f_el = data->f_el.data();
  batch.k_values = data->k_values.data();
  return tet_kernels::EvaluateTets(batch);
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
