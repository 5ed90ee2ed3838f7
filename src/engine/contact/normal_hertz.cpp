// The Hertz slot's impact formulas, from which the time step is chosen (time_step.cpp) and the
// accuracy probes scale their runs.
#include "engine/contact/normal_hertz.hpp"

#include <cmath>

namespace gc {

namespace {

// integral_0^1 dx / sqrt(1 - x^(5/2)) = 1.4716..., evaluated once with a midpoint rule after the
// substitution x = 1 - u^2, which removes the singularity at x = 1.
double hertzTimeIntegral() {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n;
    const double x = 1 - u * u;
    sum += 2 * u / std::sqrt(1 - std::pow(x, 2.5));
  }
  return sum / n;
}

}  // namespace

double hertzMaxOverlap_m(double mstar, double rstar, double ystar, double v) {
  return std::pow(15.0 * mstar * v * v / (16.0 * ystar * std::sqrt(rstar)), 0.4);
}

double hertzContactTime_s(double mstar, double rstar, double ystar, double v) {
  static const double integral = hertzTimeIntegral();
  return 2.0 * integral * hertzMaxOverlap_m(mstar, rstar, ystar, v) / v;
}

double NormalHertz::contactTime_s(const PairMaterial& m, const ContactModel&, double mstar, double rstar, double v) {
  return hertzContactTime_s(mstar, rstar, m.Ystar_Pa, v);
}

}  // namespace gc
