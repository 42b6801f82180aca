#pragma once
// Doubles written for output (SVG path data): the shortest text that reads back as the same double.
#include <charconv>
#include <string>

namespace arcsweep::detail {

inline std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace arcsweep::detail
