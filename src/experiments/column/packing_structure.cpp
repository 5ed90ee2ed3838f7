#include "experiments/column/packing_structure.hpp"

#include <cmath>
#include <complex>

namespace gc {

double solidFraction(const Packing& p) {
  double area = 0;
  for (const PackedGrain& g : p.grains) area += g.kind.planeArea_m2(g.diameter_m);
  return area / (p.geometry().widthsPerX0() * p.half_width_m * p.height_m());
}

double bondOrientationalOrder(const std::vector<ContactRecord>& contacts, int grains) {
  std::vector<std::complex<double>> sum(grains);
  std::vector<int> bonds(grains, 0);
  for (const ContactRecord& c : contacts) {
    if (c.grain_j < 0 || c.grain_j == c.grain_i) continue;  // a wall, or two spheres of one grain
    const double theta = std::atan2(c.by_m - c.ay_m, c.bx_m - c.ax_m);
    // A bond counts for both grains; exp(6 i theta) is the same seen from either end.
    const std::complex<double> b = std::polar(1.0, 6 * theta);
    sum[c.grain_i] += b, ++bonds[c.grain_i];
    sum[c.grain_j] += b, ++bonds[c.grain_j];
  }
  double total = 0;
  int counted = 0;
  for (int j = 0; j < grains; ++j)
    if (bonds[j] >= 2) total += std::abs(sum[j]) / bonds[j], ++counted;
  return counted > 0 ? total / counted : 0.0;
}

}  // namespace gc
