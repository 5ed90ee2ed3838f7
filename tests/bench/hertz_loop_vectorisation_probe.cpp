// Not built: a probe of what GCC needs to vectorise the circle-Hertz contact loop, compiled by hand
// with the commands of docs/performance.md ("Whether the compiler vectorises"). The loop computes
// circle contacts with the law's own slots (NormalHertz, TangentialHistory) over per-pair inputs
// laid out in contiguous arrays (what a two-phase kernel would gather from the grains first), with
// the overlap test as a mask and the history reset as a select: no branch in the source.
#include <cmath>

#include "engine/contact/normal_hertz.hpp"
#include "engine/contact/tangential_history.hpp"

namespace gc {

void hertzContactsProbe(int n, const double* __restrict dx_m, const double* __restrict dy_m,
                        const double* __restrict rsum_m, const double* __restrict Rstar_m,
                        const double* __restrict mstar_kg, const double* __restrict ra_m,
                        const double* __restrict dvx_m_s, const double* __restrict dvy_m_s,
                        const double* __restrict wa_rad_s, const double* __restrict wb_rad_s, double* __restrict xi_m,
                        double* __restrict fx_N, double* __restrict fy_N, double* __restrict fn_N,
                        double* __restrict ft_N, double* __restrict overlap_m, NormalHertz::Params hertz,
                        double friction, double dt_s) {
  for (int k = 0; k < n; ++k) {
    const double dx = dx_m[k], dy = dy_m[k], rsum = rsum_m[k];
    const double d2 = dx * dx + dy * dy;
    const bool touch = d2 < rsum * rsum;
    const double dist = std::sqrt(d2);
    const double nx = dx / dist, ny = dy / dist;
    ContactInput c;
    c.overlap_m = touch ? rsum - dist : 0.0;
    c.Rstar_m = Rstar_m[k];
    c.mstar_kg = mstar_kg[k];
    c.dt_s = dt_s;
    c.spin_rad_s = 0;
    const double reach = ra_m[k] - 0.5 * c.overlap_m;
    const double rax = nx * reach, ray = ny * reach, rbx = rax - dx, rby = ray - dy;
    const double rvx = dvx_m_s[k] - wa_rad_s[k] * ray + wb_rad_s[k] * rby;
    const double rvy = dvy_m_s[k] + wa_rad_s[k] * rax - wb_rad_s[k] * rbx;
    c.approach_m_s = rvx * nx + rvy * ny;
    c.slide_m_s = -rvx * ny + rvy * nx;
    const NormalOutput no = NormalHertz::force(hertz, c);
    double xi = xi_m[k];
    const double ft = TangentialHistory::force(&xi, c, no, friction);
    xi_m[k] = touch ? xi : 0.0;
    overlap_m[k] = c.overlap_m;
    fx_N[k] = touch ? -no.fn_N * nx - ft * ny : 0.0;
    fy_N[k] = touch ? -no.fn_N * ny + ft * nx : 0.0;
    fn_N[k] = touch ? no.fn_N : 0.0;
    ft_N[k] = touch ? ft : 0.0;
  }
}

}  // namespace gc
