#include "fem_server/physics/fem_params.h"

#include <gtest/gtest.h>

#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {
namespace {

void ExpectMessage(const FemParams& p, const std::string& needle) {
  try {
    p.Validate();
    ADD_FAILURE() << "no exception for " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(FemParams, RejectsOutOfRangeValuesNamingValueAndLimit) {
  FemParams p;
  p.young_modulus = -3.0;
  ExpectMessage(p, "young_modulus E = -3 is invalid (must be finite and > 0 Pa)");
  p = FemParams();
  p.poisson_ratio = 0.5;
  ExpectMessage(p, "poisson_ratio nu = 0.5 is invalid (must be in (-1, 0.5))");
  p.poisson_ratio = -1.0;
  ExpectMessage(p, "poisson_ratio nu = -1");
  p = FemParams();
  p.time_step = 0.0;
  ExpectMessage(p, "time_step h = 0 is invalid");
  p = FemParams();
  p.density = std::nan("");
  ExpectMessage(p, "density = nan");
}

TEST(FemModel, RejectsBadPartitions) {
  const TetMesh mesh = MakeBoxMesh({1, 1, 1}, Eigen::Vector3d(1, 1, 1));
  NodePartition part;
  part.fixed = {0, 1};
  part.manipulated = {1, 2};
  EXPECT_THROW(FemModel(mesh, FemParams(), part), std::invalid_argument);
  part.manipulated = {8};
  EXPECT_THROW(FemModel(mesh, FemParams(), part), std::invalid_argument);
  part.manipulated = {3, 2};
  EXPECT_THROW(FemModel(mesh, FemParams(), part), std::invalid_argument);
  part.fixed = {0, 1, 2, 3, 4, 5, 6, 7};
  part.manipulated.clear();
  EXPECT_THROW(FemModel(mesh, FemParams(), part), std::invalid_argument);
}

TEST(FemModel, RejectsInvertedTetNamingIt) {
  TetMesh mesh = MakeBoxMesh({1, 1, 1}, Eigen::Vector3d(1, 1, 1));
  std::swap(mesh.tets(0, 4), mesh.tets(1, 4));
  try {
    FemModel model(mesh, FemParams(), NodePartition());
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tet 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace femservo::fem
