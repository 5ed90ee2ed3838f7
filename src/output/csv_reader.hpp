// Reading CSV files: fast-cpp-csv-parser (Debian's libfccp-dev), and the one conversion of a
// field to a number that every reader uses.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

// fast-cpp-csv-parser copies file names with strncpy, which g++ 12 warns about in inlined code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

namespace gc {

/// The fields of one CSV line as written (a quoted field keeps its commas and quotes), for the
/// checks that read a line whole rather than columns by name.
inline std::vector<std::string> csvLineFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) out.emplace_back(); else out.back() += c;
  }
  return out;
}

/// The field as a finite number, or false. strtod is correctly rounded, so 17-digit values read
/// back bit-identical (fast-cpp-csv-parser's own conversion is not).
inline bool parseFiniteNumber(const std::string& text, double* value) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace gc
