// The element kernel (plain arrays, built generic and AVX2) against the
// Eigen formulas of tet_element.h, element by element.
#include "fem_server/physics/tet_kernels.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "fem_server/physics/cpu_features.h"
#include "fem_server/physics/tet_element.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

struct Pass {
  Eigen::Matrix3Xd f;
  std::vector<double> k;
  std::vector<double> rotations;
  std::vector<char> inverted;
  int num_inverted = 0;
};

// The reference: EvaluateTet and TetStiffnessBlock for every listed tet.
Pass Reference(const FemModel& model, const Eigen::Matrix3Xd& x, RotationMethod method, const std::vector<int>& list) {
  Pass p{Eigen::Matrix3Xd::Zero(3, x.cols()), std::vector<double>(9 * model.num_blocks(), 0.0),
         std::vector<double>(9 * model.num_tets()), std::vector<char>(model.num_tets()), 0};
  TetState st;
  Eigen::Matrix<double, 3, 4> xe;
  for (int t : list) {
    for (int a = 0; a < 4; ++a) xe.col(a) = x.col(model.mesh().tets(a, t));
    EvaluateTet(model.tet_rest(t), xe, model.lame(), method, &st);
    for (int a = 0; a < 4; ++a) {
      p.f.col(model.mesh().tets(a, t)) += st.force.col(a);
      for (int b = 0; b < 4; ++b) {
        Eigen::Map<Eigen::Matrix3d>(p.k.data() + 9 * model.tet_slot(t, a, b)) +=
            TetStiffnessBlock(st.rotated_grad, a, b, model.tet_rest(t).volume, model.lame());
      }
    }
    Eigen::Map<Eigen::Matrix3d>(p.rotations.data() + 9 * t) = st.rotation;
    p.inverted[t] = st.inverted;
    p.num_inverted += st.inverted;
  }
  return p;
}

Pass Kernel(int (*evaluate)(const tet_kernels::TetBatch&), const FemModel& model, const Eigen::Matrix3Xd& x,
            RotationMethod method, const std::vector<int>& list) {
  Pass p{Eigen::Matrix3Xd::Zero(3, x.cols()), std::vector<double>(9 * model.num_blocks(), 0.0),
         std::vector<double>(9 * model.num_tets()), std::vector<char>(model.num_tets()), 0};
  tet_kernels::TetBatch b;
  b.list = list.data();
  b.count = static_cast<int>(list.size());
  b.tets = model.mesh().tets.data();
  b.x = x.data();
  b.rest = model.packed_rest();
  b.slots = &model.tet_slot(0, 0, 0);
  b.lambda = model.lame()[0];
  b.mu = model.lame()[1];
  b.gram_schmidt = method == RotationMethod::kGramSchmidt;
  b.rotations = p.rotations.data();
  b.inverted = p.inverted.data();
  b.f_el = p.f.data();
  b.k_values = p.k.data();
  p.num_inverted = evaluate(b);
  return p;
}

double RelErr(const std::vector<double>& a, const std::vector<double>& b) {
  return (Eigen::Map<const Eigen::VectorXd>(a.data(), a.size()) - Eigen::Map<const Eigen::VectorXd>(b.data(), b.size()))
             .norm() /
         Eigen::Map<const Eigen::VectorXd>(b.data(), b.size()).norm();
}

void Expect(const Pass& got, const Pass& want, const char* what) {
  EXPECT_LT((got.f - want.f).norm(), 1e-12 * want.f.norm()) << what;
  EXPECT_LT(RelErr(got.k, want.k), 1e-12) << what;
  EXPECT_LT(RelErr(got.rotations, want.rotations), 1e-12) << what;
  EXPECT_EQ(got.inverted, want.inverted) << what;
  EXPECT_EQ(got.num_inverted, want.num_inverted) << what;
}

TEST(TetKernels, MatchTheElementFormulasTetByTet) {
  const FemModel model = test::MakeBar({2, 3, 4}, Eigen::Vector3d(0.02, 0.03, 0.04), test::FoamParams(), 3);
  std::srand(5);
  // Large rotation, 10 % random strain, and one node pushed through a face.
  const Eigen::Matrix3d q = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 1).normalized()).toRotationMatrix();
  Eigen::Matrix3Xd x = q * model.mesh().nodes + 0.001 * Eigen::Matrix3Xd::Random(3, model.num_nodes());
  const int t0 = 0;
  const Eigen::Vector3d centre = (x.col(model.mesh().tets(1, t0)) + x.col(model.mesh().tets(2, t0)) +
                                  x.col(model.mesh().tets(3, t0))) / 3.0;
  x.col(model.mesh().tets(0, t0)) = centre + 0.8 * (centre - x.col(model.mesh().tets(0, t0)));
  // The kernels take tets four at a time, one per SIMD lane, and the rest
  // one by one: the whole order, and a list that leaves three over and puts
  // the inverted tet in a lane of its own group.
  const std::vector<int>& all = model.tet_order();
  std::vector<int> odd_tets(all);
  std::swap(odd_tets[5], *std::find(odd_tets.begin(), odd_tets.end(), t0));
  odd_tets.resize(4 * (odd_tets.size() / 4 - 1) + 3);
  const std::vector<int>& odd = odd_tets;
  for (const std::vector<int>* list : {&all, &odd}) {
    for (RotationMethod method : {RotationMethod::kPolar, RotationMethod::kGramSchmidt}) {
      const Pass want = Reference(model, x, method, *list);
      EXPECT_GE(want.num_inverted, 1);
      Expect(Kernel(tet_kernels::generic::EvaluateTets, model, x, method, *list), want, "generic");
#ifdef __x86_64__
      if (CpuHasAvx2Fma()) Expect(Kernel(tet_kernels::avx2::EvaluateTets, model, x, method, *list), want, "avx2");
#endif
    }
  }
}

}  // namespace
}  // namespace femservo::fem
