// The frame of a picture of grains: what part of the plane it shows and how large the canvas is.
//
// Both axes have the same scale (a grain is round on the picture), so the canvas takes the frame's
// aspect. A deposit can be 60 times wider than high and a column 25 times higher than wide; the
// plot's short side is kept at least kMinShortSide_px by showing more of the plane along it (sky
// above a flat deposit, floor beside a tall column) rather than squeezing the labels together.
#pragma once

namespace gc {

struct FrameBox {
  double x_lo_m = 0, x_hi_m = 0, y_lo_m = 0, y_hi_m = 0;
  double width_m() const { return x_hi_m - x_lo_m; }
  double height_m() const { return y_hi_m - y_lo_m; }
  bool containsX(double x_m) const { return x_m >= x_lo_m && x_m <= x_hi_m; }
};

struct FrameLayout {
  FrameBox box;                         // the plane shown (the requested box, grown along one axis if needed)
  int plot_width_px = 0, plot_height_px = 0;
  int canvas_width_px = 0, canvas_height_px = 0;
  // Margins around the plot (title, tick labels, axis labels, the colour bar on the right).
  static constexpr int kLeft_px = 110, kRight_px = 190, kTop_px = 60, kBottom_px = 75;
  static constexpr int kLongSide_px = 1500, kMinShortSide_px = 300;
};

/// The layout of a picture showing at least `wanted` (grown by `margin_m` on every side and, for
/// x, centred as wanted; y grows upwards only, the floor staying at the bottom).
FrameLayout frameLayout(const FrameBox& wanted, double margin_m);

}  // namespace gc
