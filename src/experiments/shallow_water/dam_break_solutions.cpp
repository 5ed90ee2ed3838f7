#include "experiments/shallow_water/dam_break_solutions.hpp"

#include <cmath>

namespace gc::swe {

Point mangeney(double x, double t, double h0, double x_dam, double g, double K, double mu, double theta) {
  const double gn = g * std::cos(theta) * K;
  const double c0 = std::sqrt(gn * h0);
  const double m = g * std::cos(theta) * (std::tan(theta) - mu);
  if (t <= 0) return x <= x_dam ? Point{h0, 0} : Point{0, 0};
  const double X = x - x_dam - 0.5 * m * t * t;  // the accelerated frame
  if (X < -c0 * t) return {h0, m * t};
  if (X > 2 * c0 * t) return {0, 0};
  const double s = 2 * c0 - X / t;
  return {s * s / (9 * gn), 2.0 / 3.0 * (X / t + c0) + m * t};
}

Point ritter(double x, double t, double h0, double x_dam, double g, double K) {
  return mangeney(x, t, h0, x_dam, g, K, 0.0, 0.0);
}

Point thesisSelfSimilar(double x, double t, double x0, double g, double K, double mu) {
  const double xf = x0 + 9.0 / (2.0 * mu) * g * t * t;  // Eq. 5.31
  if (x < 0 || x > xf) return {0, 0};
  const double r = (x - xf) / t;
  return {mu * mu / (9 * g * K) * r * r, 2.0 / 3.0 * mu * x / t};  // Eq. 5.30
}

}  // namespace gc::swe
