// ParaView files (VTK XML, the arrays appended as raw binary): a .vtp PolyData per frame and a .pvd
// collection that ParaView opens as a time series (File > Open collapse.pvd, Apply). A PolyData
// holds points with one kind of cell: each point a vertex, or lines, or polygons.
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

/// Text per entry (a kind's name): a VTK String array, which ParaView colours by category.
struct VtpStrings {
  std::string name;
  std::vector<std::string> values;  // one per point (or line, or polygon)
};

/// Points in the plane (z = 0), each its own vertex, or joined by lines (pairs of point indices),
/// or into polygons (polygon k the next polygon_sizes[k] points, counter-clockwise).
struct VtpData {
  std::vector<double> x_m, y_m;
  std::vector<VtpArray> point_data;  // one value (or vector) per point
  std::vector<int> line_from, line_to;
  std::vector<VtpArray> line_data;   // one value (or vector) per line
  std::vector<int> polygon_sizes;
  std::vector<VtpArray> polygon_data;  // one value (or vector) per polygon
  std::vector<VtpStrings> polygon_names;
};

/// Writes `data` to path (atomically, via path.part).
void writeVtp(const std::string& path, const VtpData& data);

struct PvdEntry {
  double time_s;
  int part;          // datasets of one time with different parts load as blocks of one frame
  std::string file;  // relative to the .pvd
};

/// Writes the collection of frames (atomically). ParaView reads entries sharing a time and a part
/// as several blocks of that time: the caller lists one per time and part.
void writePvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace gc
