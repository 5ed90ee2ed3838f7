#include "reference.hpp"

#include "csv_columns.hpp"

namespace gc::analysis {

namespace {

double optional(const std::string& text, const std::string& path, unsigned line, const std::string& column) {
  return text.empty() ? 0.0 : toNumber(text, path, line, column);
}

}  // namespace

std::vector<PublishedLaw> readPublishedScaling(const std::string& path) {
  const std::array<std::string, 10> n = {"source", "quantity", "group", "a_min", "a_max",
                                        "beta", "beta_se", "lambda", "lambda_se", "note"};
  std::vector<PublishedLaw> out;
  for (const auto& r : readColumns<10>(path, n, {true, true, true, true, true, true, true, true, true, true})) {
    PublishedLaw p;
    p.source = r.fields[0];
    p.quantity = r.fields[1];
    p.group = r.fields[2];
    p.a_min = optional(r.fields[3], path, r.line, n[3]);
    p.a_max = optional(r.fields[4], path, r.line, n[4]);
    p.beta = toNumber(r.fields[5], path, r.line, n[5]);
    p.beta_se = optional(r.fields[6], path, r.line, n[6]);
    p.lambda = optional(r.fields[7], path, r.line, n[7]);
    p.note = r.fields[9];
    out.push_back(p);
  }
  return out;
}

std::vector<PublishedLine> readPublishedLines(const std::string& path) {
  const std::array<std::string, 5> n = {"source", "law", "slope", "intercept", "note"};
  std::vector<PublishedLine> out;
  for (const auto& r : readColumns<5>(path, n, {true, true, true, true, true})) {
    out.push_back({r.fields[0], r.fields[1], r.fields[4], toNumber(r.fields[2], path, r.line, n[2]),
                   toNumber(r.fields[3], path, r.line, n[3])});
  }
  return out;
}

}  // namespace gc::analysis
