#include "output/grain_frame.hpp"

#include <algorithm>
#include <cmath>

namespace gc {

FrameLayout frameLayout(const FrameBox& wanted, double margin_m) {
  FrameLayout l;
  FrameBox b{wanted.x_lo_m - margin_m, wanted.x_hi_m + margin_m, wanted.y_lo_m, wanted.y_hi_m + margin_m};
  if (!(b.width_m() > 0)) b.x_lo_m -= 1e-3, b.x_hi_m += 1e-3;
  if (!(b.height_m() > 0)) b.y_hi_m = b.y_lo_m + 1e-3;
  const double max_aspect = static_cast<double>(FrameLayout::kLongSide_px) / FrameLayout::kMinShortSide_px;
  const double aspect = b.width_m() / b.height_m();
  if (aspect > max_aspect) {
    b.y_hi_m = b.y_lo_m + b.width_m() / max_aspect;  // a flat deposit: show sky above it
  } else if (aspect < 1 / max_aspect) {
    const double grow = 0.5 * (b.height_m() / max_aspect - b.width_m());  // a tall column: floor beside it
    b.x_lo_m -= grow;
    b.x_hi_m += grow;
  }
  l.box = b;
  if (b.width_m() >= b.height_m()) {
    l.plot_width_px = FrameLayout::kLongSide_px;
    l.plot_height_px = static_cast<int>(std::lround(l.plot_width_px * b.height_m() / b.width_m()));
  } else {
    l.plot_height_px = FrameLayout::kLongSide_px;
    l.plot_width_px = static_cast<int>(std::lround(l.plot_height_px * b.width_m() / b.height_m()));
  }
  l.canvas_width_px = l.plot_width_px + FrameLayout::kLeft_px + FrameLayout::kRight_px;
  l.canvas_height_px = l.plot_height_px + FrameLayout::kTop_px + FrameLayout::kBottom_px;
  return l;
}

}  // namespace gc
