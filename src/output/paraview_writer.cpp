#include "output/paraview_writer.hpp"

#include <sstream>
#include <stdexcept>

#include "output/csv_writer.hpp"
#include "output/number_format.hpp"

namespace gc {

namespace {

void array(std::ostringstream& s, const VtpArray& a, std::size_t count) {
  if (a.values.size() != count * a.components)
    throw std::logic_error("ParaView array " + a.name + ": " + std::to_string(a.values.size()) + " values for " +
                           std::to_string(count) + " entries");
  s << "        <DataArray type=\"" << (a.integer ? "Int32" : "Float64") << "\" Name=\"" << a.name
    << "\" NumberOfComponents=\"" << (a.components == 1 ? 1 : 3) << "\" format=\"ascii\">\n         ";
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < a.components; ++c) {
      const double v = a.values[i * a.components + c];
      if (a.integer)
        s << ' ' << static_cast<long long>(v);
      else
        s << ' ' << shortestNumber(v);
    }
    if (a.components == 2) s << " 0";
  }
  s << "\n        </DataArray>\n";
}

void indices(std::ostringstream& s, const char* name, const std::vector<int>& v) {
  s << "        <DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n         ";
  for (int i : v) s << ' ' << i;
  s << "\n        </DataArray>\n";
}

}  // namespace

void writeVtp(const std::string& path, const VtpData& d) {
  const std::size_t n = d.x_m.size(), lines = d.line_from.size();
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << (lines ? 0 : n) << "\" NumberOfLines=\"" << lines
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <Points>\n";
  VtpArray points{"Points", 2, {}};
  for (std::size_t i = 0; i < n; ++i) points.values.push_back(d.x_m[i]), points.values.push_back(d.y_m[i]);
  array(s, points, n);
  s << "      </Points>\n      <PointData>\n";
  for (const VtpArray& a : d.point_data) array(s, a, n);
  s << "      </PointData>\n";
  std::vector<int> connectivity, offsets;
  if (lines) {
    for (std::size_t k = 0; k < lines; ++k) {
      connectivity.push_back(d.line_from[k]);
      connectivity.push_back(d.line_to[k]);
      offsets.push_back(static_cast<int>(2 * k + 2));
    }
    s << "      <CellData>\n";
    for (const VtpArray& a : d.line_data) array(s, a, lines);
    s << "      </CellData>\n      <Lines>\n";
  } else {
    // Each point its own vertex cell, so that ParaView draws the points without a filter.
    for (std::size_t i = 0; i < n; ++i) connectivity.push_back(static_cast<int>(i)), offsets.push_back(static_cast<int>(i + 1));
    s << "      <Verts>\n";
  }
  indices(s, "connectivity", connectivity);
  indices(s, "offsets", offsets);
  s << (lines ? "      </Lines>\n" : "      </Verts>\n") << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  writeFileAtomically(path, s.str());
}

void writePvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const PvdEntry& e : entries)
    s << "    <DataSet timestep=\"" << shortestNumber(e.time_s) << "\" part=\"" << e.part << "\" file=\"" << e.file
      << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(path, s.str());
}

}  // namespace gc
