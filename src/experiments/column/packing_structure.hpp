// What a collapse starts from, in two numbers for summary.csv: the solid fraction of the column
// (grain area over the column's area 2 x0 h0, or x0 h0 behind a gate) and the bond-orientational
// order psi_6 of its contact network. For each grain j with n_j >= 2 grain contacts at angles
// theta_jk, psi_6,j = | sum_k exp(6 i theta_jk) | / n_j; psi_6 is the mean over those grains:
// 1 for a triangular (hexagonal) packing, about 0.3-0.5 for a disordered one, so a lattice-like
// column and a random one are told apart. Walls are not bonds.
#pragma once

#include <vector>

#include "engine/world.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// Grain area / column area, dimensionless.
double solidFraction(const Packing& p);

/// psi_6 of the grain-grain contacts (the line between the two shapes' centres), dimensionless;
/// 0 when no grain has two contacts.
double bondOrientationalOrder(const std::vector<ContactRecord>& contacts, int grains);

}  // namespace gc
