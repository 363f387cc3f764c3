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
/// Records the positions it used (FemData::x_elements).
void EvaluateElasticForces(const FemModel& model, FemData* data);

/// EvaluateElasticForces unless the last element pass was at exactly these
/// positions (bitwise; a copy of x is kept), as when an observer linearises
/// twice at one state with other external forces. Returns whether it
/// evaluated.
bool EvaluateElasticForcesIfMoved(const FemModel& model, FemData* data);

}  // namespace femservo::fem
