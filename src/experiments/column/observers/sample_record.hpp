// The samples and the summary of a run kept in memory: what tests read instead of parsing the
// CSV just written.
#pragma once

#include <vector>

#include "experiments/column/collapse_observer.hpp"

namespace gc {

class SampleRecord : public CollapseObserver {
 public:
  void sample(const CollapseContext&, const CollapseSample& s) override { samples.push_back(s); }
  void frame(const CollapseContext&, const std::string& name) override { frames.push_back(name); }
  void finish(const CollapseContext&, const CollapseSummary& s) override { summary = s; }

  std::vector<CollapseSample> samples;
  std::vector<std::string> frames;
  CollapseSummary summary;
};

}  // namespace gc
