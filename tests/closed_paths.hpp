#pragma once
// Whether approximated paths are closed chains: at every point as many records arrive as leave
// (full circles aside, they close on themselves). Points compared bit for bit. Used by the tests
// and the fuzz target of the SVG reader.
#include <utility>
#include <variant>
#include <vector>

#include <arcsweep/kernel/point.hpp>

namespace closed_paths {

/// The points where arrivals and departures differ, with arrivals minus departures.
inline std::vector<std::pair<arcsweep::Point, long>> unbalanced(const std::vector<arcsweep::CurveRecord>& records) {
  std::vector<std::pair<arcsweep::Point, long>> degree;
  const auto bump = [&](arcsweep::Point q, long d) {
    for (auto& e : degree)
      if (e.first == q) return void(e.second += d);
    degree.push_back({q, d});
  };
  for (const arcsweep::CurveRecord& rec : records) {
    if (std::holds_alternative<arcsweep::CircleRecord>(rec)) continue;
    bump(arcsweep::record_start(rec), 1);
    bump(arcsweep::record_end(rec), -1);
  }
  std::vector<std::pair<arcsweep::Point, long>> out;
  for (const auto& e : degree)
    if (e.second != 0) out.push_back(e);
  return out;
}

}  // namespace closed_paths
