#pragma once
/// @file
/// The element pass of a step: rotations, elastic forces and the K blocks of
/// every tet, scattered into the fixed 3x3-block pattern.

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

/// Element pass at the current positions: rotations, f_el = f(x) and the
/// blocks of K_el = R Ke R^T (the corotational tangent of SOFA, which ignores
/// dR/dx). Counts inverted elements. Allocates nothing.
/// With FemData's helper thread, the two node-disjoint tet groups of
/// FemModel::tet_split() run at once, then the tets between them.
void EvaluateElasticForces(const FemModel& model, FemData* data);

}  // namespace femservo::fem
