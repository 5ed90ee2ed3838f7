#include "output/progress.hpp"

#include <cstdio>

namespace gc {

Progress::Progress(std::string label, double interval_s, bool enabled)
    : label_(std::move(label)), interval_s_(interval_s), enabled_(enabled),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::report(const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  std::fprintf(stderr, "%s: %s\n", label_.c_str(), text.c_str());
}

void Progress::update(double done_s, double total_s, const std::string& extra) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  const double fraction = total_s > 0 ? done_s / total_s : 0;
  const double elapsed = elapsed_s();
  const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  std::fprintf(stderr, "%s: t = %.4f s of %.4f s (%4.1f%%), %.0f s elapsed, at most %.0f s left%s%s\n",
               label_.c_str(), done_s, total_s, 100 * fraction, elapsed, left,
               extra.empty() ? "" : ", ", extra.c_str());
}

}  // namespace gc
