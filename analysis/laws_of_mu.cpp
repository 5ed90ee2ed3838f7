#include "laws_of_mu.hpp"

#include <cstdio>
#include <map>
#include <string>

namespace gc::analysis {

std::vector<LawsOfMu> lawsOfMu(const std::vector<PowerLawAtMu>& laws) {
  // NaN cannot be a map key; every g is keyed below any real g.
  std::map<double, std::vector<const PowerLawAtMu*>> by_g;
  for (const PowerLawAtMu& l : laws) by_g[std::isnan(l.g_over_g0) ? -1.0 : l.g_over_g0].push_back(&l);
  std::vector<LawsOfMu> out;
  for (const auto& [g, members] : by_g) {
    if (members.size() < 3) continue;
    std::vector<double> mu, beta, log_lambda;
    LawsOfMu l;
    l.g_over_g0 = g < 0 ? std::nan("") : g;
    for (const PowerLawAtMu* m : members) {
      mu.push_back(m->mu);
      beta.push_back(m->beta);
      log_lambda.push_back(std::log10(m->lambda));
      l.runs += m->runs;
    }
    l.mus = static_cast<int>(members.size());
    char at[32] = "";
    if (g >= 0) std::snprintf(at, sizeof at, " at g/g0 = %g", g);
    l.beta = fitLine(mu, beta, std::string("beta(mu)") + at);
    l.log10_lambda = fitLine(mu, log_lambda, std::string("log10 lambda(mu)") + at);
    out.push_back(l);
  }
  return out;
}

}  // namespace gc::analysis
