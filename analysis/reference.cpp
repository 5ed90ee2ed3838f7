#include "reference.hpp"

#include "csv_columns.hpp"

namespace gc::analysis {

namespace {

double optional(const std::string& text, const std::string& path, unsigned line, const std::string& column) {
  return text.empty() ? 0.0 : toNumber(text, path, line, column);
}

}  // namespace

std::vector<PublishedLaw> readPublishedScaling(const std::string& path) {
  const std::array<std::string, 12> n = {"source", "quantity", "group", "a_min", "a_max", "beta",
                                        "beta_se", "lambda", "lambda_se", "definition", "subset", "note"};
  std::vector<PublishedLaw> out;
  for (const auto& r : readColumns<12>(path, n, {true, true, true, true, true, true, true, true, true, true, true, true})) {
    PublishedLaw p;
    p.source = r.fields[0];
    p.quantity = r.fields[1];
    p.group = r.fields[2];
    p.a_min = optional(r.fields[3], path, r.line, n[3]);
    p.a_max = optional(r.fields[4], path, r.line, n[4]);
    p.beta = toNumber(r.fields[5], path, r.line, n[5]);
    p.beta_se = optional(r.fields[6], path, r.line, n[6]);
    p.lambda = optional(r.fields[7], path, r.line, n[7]);
    p.definition = r.fields[9];
    p.subset = r.fields[10];
    p.note = r.fields[11];
    out.push_back(p);
  }
  return out;
}

std::vector<PublishedLine> readPublishedLines(const std::string& path) {
  const std::array<std::string, 8> n = {"source", "law", "group", "slope", "intercept", "preferred", "definition", "note"};
  std::vector<PublishedLine> out;
  for (const auto& r : readColumns<8>(path, n, {true, true, true, true, true, true, true, true})) {
    PublishedLine l;
    l.source = r.fields[0], l.law = r.fields[1], l.group = r.fields[2];
    l.slope = toNumber(r.fields[3], path, r.line, n[3]);
    l.intercept = toNumber(r.fields[4], path, r.line, n[4]);
    if (r.fields[5] != "yes" && r.fields[5] != "no")
      throw CsvError(path + ", line " + std::to_string(r.line) + ": preferred must be yes or no, not '" + r.fields[5] + "'");
    l.preferred = r.fields[5] == "yes";
    l.definition = r.fields[6], l.note = r.fields[7];
    out.push_back(l);
  }
  return out;
}

}  // namespace gc::analysis
