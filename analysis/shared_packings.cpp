#include "shared_packings.hpp"

#include <cctype>
#include <cmath>
#include <map>

namespace gc::analysis {

namespace {

// True when run[at ...] is "_<prefix><number>" followed by '_' or the end; *end set past it.
bool tokenAt(const std::string& run, std::size_t at, const std::string& prefix, std::size_t* end) {
  if (run.compare(at, prefix.size() + 1, "_" + prefix) != 0) return false;
  std::size_t e = at + 1 + prefix.size();
  const std::size_t digits = e;
  while (e < run.size() && (std::isdigit(static_cast<unsigned char>(run[e])) || run[e] == '.' || run[e] == 'e' ||
                            run[e] == '-' || run[e] == '+'))
    ++e;
  if (e == digits || (e != run.size() && run[e] != '_')) return false;
  *end = e;
  return true;
}

}  // namespace

std::string packingOfRun(const RunResult& r) {
  if (r.run.empty()) return r.source + "|line " + std::to_string(r.line);
  std::string name;
  for (std::size_t i = 0; i < r.run.size();) {
    std::size_t end = 0;
    if (tokenAt(r.run, i, "mu", &end) || tokenAt(r.run, i, "g", &end)) {
      i = end;
      continue;
    }
    name += r.run[i++];
  }
  return r.source + "|" + r.shape + "|" + name;
}

PackingPoints pointsPerPacking(const std::vector<const RunResult*>& runs, double RunResult::*field) {
  struct Sums {
    double a = 0, ln_y = 0, non_positive = 1;
    int n = 0;
  };
  std::map<std::string, std::size_t> at;
  std::vector<Sums> sums;
  PackingPoints p;
  for (const RunResult* r : runs) {
    const double y = r->*field;
    if (std::isnan(y)) continue;
    const auto [it, added] = at.emplace(packingOfRun(*r), sums.size());
    if (added) sums.emplace_back();
    Sums& s = sums[it->second];
    s.a += r->a;
    if (y > 0) s.ln_y += std::log(y); else s.non_positive = y;
    ++s.n;
    ++p.runs;
  }
  for (const Sums& s : sums) {
    p.shared = p.shared || s.n > 1;
    p.a.push_back(s.a / s.n);
    p.y.push_back(s.non_positive <= 0 ? s.non_positive : std::exp(s.ln_y / s.n));
  }
  return p;
}

}  // namespace gc::analysis
