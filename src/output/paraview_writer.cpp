#include "output/paraview_writer.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "output/csv_writer.hpp"
#include "output/number_format.hpp"

namespace gc {

namespace {

// The arrays go after the XML, raw, in VTK's "appended" layout: each array is an 8-byte count of its
// bytes (header_type="UInt64") followed by its values in the byte order the header names. Raw
// binary keeps every double exact without printing it and takes 8 bytes per value; ParaView and
// VTK's XML readers read it as they read ASCII.
class AppendedData {
 public:
  // Appends one array and returns the XML element that points to it.
  template <class T>
  std::string add(const char* type, const std::string& name, int components, const std::vector<T>& values) {
    std::ostringstream element;
    element << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
            << "\" format=\"appended\" offset=\"" << bytes_.size() << "\"/>\n";
    const std::uint64_t size = values.size() * sizeof(T);
    append(&size, sizeof size);
    if (size) append(values.data(), size);
    return element.str();
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  std::string bytes_;
};

bool littleEndian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// One array of a frame: 2D vectors get z = 0, ids and kinds are Int32, the rest Float64.
std::string array(AppendedData& out, const VtpArray& a, std::size_t count) {
  if (a.values.size() != count * a.components)
    throw std::logic_error("ParaView array " + a.name + ": " + std::to_string(a.values.size()) + " values for " +
                           std::to_string(count) + " entries");
  const int components = a.components == 1 ? 1 : 3;
  if (a.integer) {
    std::vector<std::int32_t> v;
    v.reserve(count * components);
    for (std::size_t i = 0; i < count; ++i) {
      for (int c = 0; c < a.components; ++c) v.push_back(static_cast<std::int32_t>(a.values[i * a.components + c]));
      if (a.components == 2) v.push_back(0);
    }
    return out.add("Int32", a.name, components, v);
  }
  if (a.components != 2) return out.add("Float64", a.name, components, a.values);
  std::vector<double> v;
  v.reserve(3 * count);
  for (std::size_t i = 0; i < count; ++i) v.insert(v.end(), {a.values[2 * i], a.values[2 * i + 1], 0.0});
  return out.add("Float64", a.name, 3, v);
}

// A String array: the strings one after another, each ended by a zero byte, as VTK's XML writer
// lays them out.
std::string strings(AppendedData& out, const VtpStrings& a, std::size_t count) {
  if (a.values.size() != count)
    throw std::logic_error("ParaView array " + a.name + ": " + std::to_string(a.values.size()) + " names for " +
                           std::to_string(count) + " entries");
  std::vector<char> bytes;
  for (const std::string& v : a.values) {
    bytes.insert(bytes.end(), v.begin(), v.end());
    bytes.push_back('\0');
  }
  return out.add("String", a.name, 1, bytes);
}

}  // namespace

void writeVtp(const std::string& path, const VtpData& d) {
  const std::size_t n = d.x_m.size(), lines = d.line_from.size(), polygons = d.polygon_sizes.size();
  if (lines && polygons) throw std::logic_error("a ParaView frame holds lines or polygons, not both");
  AppendedData data;
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"" << (littleEndian() ? "LittleEndian" : "BigEndian")
    << "\" header_type=\"UInt64\">\n  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << (lines || polygons ? 0 : n)
    << "\" NumberOfLines=\"" << lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << polygons << "\">\n"
    << "      <Points>\n";
  VtpArray points{"Points", 2, {}};
  points.values.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) points.values.push_back(d.x_m[i]), points.values.push_back(d.y_m[i]);
  s << array(data, points, n);
  s << "      </Points>\n      <PointData>\n";
  for (const VtpArray& a : d.point_data) s << array(data, a, n);
  s << "      </PointData>\n";
  std::vector<std::int64_t> connectivity, offsets;
  const char* cells = "Verts";
  if (lines) {
    cells = "Lines";
    for (std::size_t k = 0; k < lines; ++k) {
      connectivity.push_back(d.line_from[k]);
      connectivity.push_back(d.line_to[k]);
      offsets.push_back(static_cast<std::int64_t>(2 * k + 2));
    }
    s << "      <CellData>\n";
    for (const VtpArray& a : d.line_data) s << array(data, a, lines);
    s << "      </CellData>\n";
  } else if (polygons) {
    cells = "Polys";
    std::int64_t next = 0;
    for (int size : d.polygon_sizes) {
      for (int v = 0; v < size; ++v) connectivity.push_back(next + v);
      next += size;
      offsets.push_back(next);
    }
    if (static_cast<std::size_t>(next) != n)
      throw std::logic_error("ParaView polygons of " + std::to_string(next) + " points for " + std::to_string(n));
    s << "      <CellData>\n";
    for (const VtpArray& a : d.polygon_data) s << array(data, a, polygons);
    for (const VtpStrings& a : d.polygon_names) s << strings(data, a, polygons);
    s << "      </CellData>\n";
  } else {
    // Each point its own vertex cell, so that ParaView draws the points without a filter.
    for (std::size_t i = 0; i < n; ++i)
      connectivity.push_back(static_cast<std::int64_t>(i)), offsets.push_back(static_cast<std::int64_t>(i + 1));
  }
  s << "      <" << cells << ">\n"
    << data.add("Int64", "connectivity", 1, connectivity) << data.add("Int64", "offsets", 1, offsets)
    << "      </" << cells << ">\n    </Piece>\n  </PolyData>\n"
    << "  <AppendedData encoding=\"raw\">\n   _" << data.bytes() << "\n  </AppendedData>\n</VTKFile>\n";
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
