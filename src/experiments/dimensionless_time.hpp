// The collapse's unit of time: tau = t / sqrt(2 h0 / g) (gravity article Eq. 5), the time a grain
// takes to fall h0 from rest, so that the free fall of the column's top is h* = 1 - tau^2. Every
// experiment (the DEM collapse, the LIGGGHTS replay, the shallow-water solution) takes it from here.
#pragma once

#include <cmath>

namespace gc {

inline double tauUnit_s(double h0_m, double g_m_s2) { return std::sqrt(2 * h0_m / g_m_s2); }

}  // namespace gc
