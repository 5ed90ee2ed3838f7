// Numbers in the shortest form that reads back to the same double ("0.1", not
// "0.10000000000000001"): std::to_chars without a precision, which is round-trip exact.
#pragma once

#include <charconv>
#include <string>

namespace gc {

inline std::string shortestNumber(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

}  // namespace gc
