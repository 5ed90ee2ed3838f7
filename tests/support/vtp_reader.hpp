// Reads back one array of a .vtp file as the writer lays it out (raw appended data, UInt64 byte
// counts), independently of the writer's code, so that a test checks the file ParaView would read.
#pragma once

#include <cstdint>
#include <cstring>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace gc::test {

struct VtpArrayRead {
  std::string type;  // "Float64", "Int32", "Int64"; empty when the file has no such array
  int components = 0;
  std::vector<double> values;
};

inline VtpArrayRead readVtpArray(const std::string& file, const std::string& name) {
  VtpArrayRead out;
  const std::regex element("<DataArray type=\"(\\w+)\" Name=\"" + name +
                           "\" NumberOfComponents=\"(\\d+)\" format=\"appended\" offset=\"(\\d+)\"");
  const std::size_t xml_end = file.find("<AppendedData encoding=\"raw\">");
  if (xml_end == std::string::npos) throw std::runtime_error("no raw appended data");
  std::smatch m;
  const std::string xml = file.substr(0, xml_end);
  if (!std::regex_search(xml, m, element)) return out;
  out.type = m[1];
  out.components = std::stoi(m[2]);
  const std::size_t base = file.find('_', xml_end) + 1, at = base + std::stoull(m[3]);
  std::uint64_t bytes;
  if (at + sizeof bytes > file.size()) throw std::runtime_error(name + ": offset past the end");
  std::memcpy(&bytes, file.data() + at, sizeof bytes);
  const std::size_t width = out.type == "Int32" ? 4 : 8;
  if (at + sizeof bytes + bytes > file.size() || bytes % width) throw std::runtime_error(name + ": bad size");
  const char* p = file.data() + at + sizeof bytes;
  for (std::size_t k = 0; k < bytes / width; ++k, p += width) {
    if (out.type == "Float64") {
      double v;
      std::memcpy(&v, p, 8);
      out.values.push_back(v);
    } else if (out.type == "Int32") {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      out.values.push_back(v);
    } else {
      std::int64_t v;
      std::memcpy(&v, p, 8);
      out.values.push_back(static_cast<double>(v));
    }
  }
  return out;
}

}  // namespace gc::test
