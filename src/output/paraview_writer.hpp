// ParaView files (VTK XML, the arrays appended as raw binary): a .vtp PolyData per frame and a .pvd
// collection that ParaView opens as a time series (File > Open collapse.pvd, Apply; the grains as
// points, shown as discs with the Point Gaussian representation scaled by radius_m, or with a Glyph
// filter).
// No physics here: the experiments fill the arrays.
#pragma once

#include <string>
#include <vector>

namespace gc {

struct VtpArray {
  std::string name;
  int components = 1;          // 1 (scalar) or 3 (vector; 2D vectors get z = 0)
  std::vector<double> values;  // components values per point (or per line)
  bool integer = false;        // ids and kinds: written as Int32, not Float64
};

/// Points in the plane (z = 0), optionally joined by lines (pairs of point indices).
struct VtpData {
  std::vector<double> x_m, y_m;
  std::vector<VtpArray> point_data;  // one value (or vector) per point
  std::vector<int> line_from, line_to;
  std::vector<VtpArray> line_data;   // one value (or vector) per line
};

/// Writes `data` to path (atomically, via path.part).
void writeVtp(const std::string& path, const VtpData& data);

struct PvdEntry {
  double time_s;
  int part;          // datasets of one time with different parts load as blocks of one frame
  std::string file;  // relative to the .pvd
};

/// Writes the collection of frames (atomically).
void writePvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace gc
