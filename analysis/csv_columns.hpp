// Reading named columns of a CSV file (fast-cpp-csv-parser), with errors that name the file, the
// line and the column: a missing column, text in a number, an empty file, NaN or inf.
#pragma once

#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "output/csv_reader.hpp"

namespace gc::analysis {

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One row of text fields, in the order of the names asked for, and its line in the file.
template <std::size_t N>
struct CsvRow {
  std::array<std::string, N> fields;
  unsigned line = 0;
};

/// The columns `names` of `path`; `required[i]` false makes column i optional (its fields are
/// then empty when the file lacks it). Extra columns are ignored.
template <std::size_t N>
std::vector<CsvRow<N>> readColumns(const std::string& path, const std::array<std::string, N>& names,
                                   const std::array<bool, N>& required) {
  std::vector<CsvRow<N>> rows;
  try {
    io::CSVReader<N, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(path);
    std::apply([&](const auto&... n) { in.read_header(io::ignore_extra_column | io::ignore_missing_column, n...); },
               names);
    for (std::size_t i = 0; i < N; ++i)
      if (required[i] && !in.has_column(names[i]))
        throw CsvError(path + ": missing column '" + names[i] + "'");
    CsvRow<N> row;
    while (std::apply([&](auto&... f) { return in.read_row(f...); }, row.fields)) {
      row.line = in.get_file_line();
      rows.push_back(row);
    }
  } catch (const io::error::base& e) {
    throw CsvError(path + ": " + e.what());
  }
  if (rows.empty()) throw CsvError(path + ": no data rows");
  return rows;
}

/// A field as a finite number; throws naming file, line and column otherwise.
inline double toNumber(const std::string& text, const std::string& path, unsigned line,
                       const std::string& column) {
  double v = 0;
  if (!gc::parseFiniteNumber(text, &v))
    throw CsvError(path + ", line " + std::to_string(line) + ", column '" + column + "': '" + text +
                   "' is not a finite number");
  return v;
}

}  // namespace gc::analysis
