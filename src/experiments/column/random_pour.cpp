#include "experiments/column/random_pour.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "scene/table_reader.hpp"

namespace gc {

namespace {

constexpr double kMaxBoundingFraction = 0.40;  // of the box, filled by the grains' bounding circles
constexpr int kTriesPerGrain = 100000;

}  // namespace

double randomPourHeight_m(const ColumnSpec& c, double width_m, double column_height_m) {
  const double p = c.polydispersity;
  const double mean_d2 = c.diameter_m * c.diameter_m * (1 + p * p / 3);  // E[d^2], d uniform in d (1 +- p)
  const double L = c.grain.boundingInDiameters();
  const double bounding = c.grains * kPi * 0.25 * L * L * mean_d2;
  return std::max(c.pour_height_ratio * column_height_m, bounding / (kMaxBoundingFraction * width_m));
}

std::vector<PackedGrain> randomPour(const ColumnSpec& c, double left_m, double width_m, double height_m,
                                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double L = c.grain.boundingInDiameters();
  const double dmax = c.diameter_m * (1 + c.polydispersity);
  const double reach_max = 0.5 * L * dmax;  // largest bounding radius
  // A grid of cells of one largest bounding diameter: a grain can only overlap grains of the
  // 3 x 3 cells around its own.
  const double cell = 2 * reach_max;
  const int nx = std::max(1, static_cast<int>(std::ceil(width_m / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(height_m / cell)));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny);
  auto cellOf = [&](double x, double y, int* ix, int* iy) {
    *ix = std::clamp(static_cast<int>((x - left_m) / cell), 0, nx - 1);
    *iy = std::clamp(static_cast<int>(y / cell), 0, ny - 1);
  };

  std::vector<PackedGrain> grains;
  std::vector<double> reach;  // bounding radius of each placed grain
  grains.reserve(c.grains);
  for (int i = 0; i < c.grains; ++i) {
    PackedGrain g;
    g.kind = c.grain;
    g.diameter_m = c.diameter_m * (1 + c.polydispersity * (2 * unit(rng) - 1));
    g.angle_rad = g.kind != circleKind() ? kPi * unit(rng) : 0.0;
    const double r = 0.5 * L * g.diameter_m;
    if (width_m <= 2 * r || height_m <= 2 * r) throw SceneError(c.grain.name() + " grains do not fit in the column");
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerGrain && !placed; ++attempt) {
      g.x_m = left_m + r + (width_m - 2 * r) * unit(rng);
      g.y_m = r + (height_m - 2 * r) * unit(rng);
      int ix = 0, iy = 0;
      cellOf(g.x_m, g.y_m, &ix, &iy);
      bool free = true;
      for (int jy = std::max(0, iy - 1); jy <= std::min(ny - 1, iy + 1) && free; ++jy)
        for (int jx = std::max(0, ix - 1); jx <= std::min(nx - 1, ix + 1) && free; ++jx)
          for (int j : grid[static_cast<std::size_t>(jy) * nx + jx]) {
            const double dx = g.x_m - grains[j].x_m, dy = g.y_m - grains[j].y_m, touch = r + reach[j];
            if (dx * dx + dy * dy < touch * touch) {
              free = false;
              break;
            }
          }
      placed = free;
    }
    if (!placed) {
      std::ostringstream s;
      s << "random insertion: grain " << i << " of " << c.grains << " found no free place in a box of "
        << width_m << " m x " << height_m << " m after " << kTriesPerGrain
        << " tries; raise [column] pour_height_ratio";
      throw SceneError(s.str());
    }
    int ix = 0, iy = 0;
    cellOf(g.x_m, g.y_m, &ix, &iy);
    grid[static_cast<std::size_t>(iy) * nx + ix].push_back(i);
    grains.push_back(g);
    reach.push_back(r);
  }
  return grains;
}

}  // namespace gc
