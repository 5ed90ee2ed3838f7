#include "column_means.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include "output/output_schema.hpp"

namespace gc::analysis {

namespace {

using Key = std::tuple<std::string, std::string, std::string, double, double>;

Key keyOf(const RunResult& r) {
  // A row without a run name (a collapse summary, collapse summaries concatenated by hand, another
  // code's results) is a column of its own: packings are grouped only where run names say so.
  const std::string column = r.run.empty() ? r.source + ", line " + std::to_string(r.line) : schema::columnOfRun(r.run);
  return {r.source, r.shape, column, r.mu, r.g_over_g0};
}

}  // namespace

std::vector<ColumnMean> columnMeans(const std::vector<const RunResult*>& runs, double RunResult::*field) {
  std::map<Key, std::size_t> at;
  std::vector<ColumnMean> means;
  std::vector<std::vector<double>> ys, as;
  for (const RunResult* r : runs) {
    if (std::isnan(r->*field)) continue;
    const Key k = keyOf(*r);
    auto it = at.find(k);
    if (it == at.end()) {
      it = at.emplace(k, means.size()).first;
      ColumnMean m;
      m.source = r->source;
      m.column = std::get<2>(k);
      m.shape = r->shape;
      m.mu = r->mu;
      m.g_over_g0 = r->g_over_g0;
      means.push_back(m);
      ys.emplace_back();
      as.emplace_back();
    }
    ys[it->second].push_back(r->*field);
    as[it->second].push_back(r->a);
  }
  for (std::size_t i = 0; i < means.size(); ++i) {
    ColumnMean& m = means[i];
    m.n = static_cast<int>(ys[i].size());
    for (std::size_t k = 0; k < ys[i].size(); ++k) {
      m.y += ys[i][k] / m.n;
      m.a += as[i][k] / m.n;
    }
    double ss = 0;
    for (double v : ys[i]) ss += (v - m.y) * (v - m.y);
    m.sd = m.n > 1 ? std::sqrt(ss / (m.n - 1)) : 0.0;
    m.se = m.sd / std::sqrt(static_cast<double>(m.n));
  }
  return means;
}

bool hasSeveralPackings(const std::vector<RunResult>& runs) {
  std::map<Key, int> count;
  for (const RunResult& r : runs)
    if (++count[keyOf(r)] > 1) return true;
  return false;
}

}  // namespace gc::analysis
