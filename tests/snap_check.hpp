#pragma once
// What snap rounding promises of a snapped boundary (snap.hpp), checked independently of it: every
// point is a grid point i * grid; arranged again, the only vertices are the output's own points
// (no two output edges cross between grid points), every face has winding 0 or 1 and the area is
// the one reported; and the area differs from the exact region's by at most what the snapping
// distance allows. Used by the tests and the fuzz target of boolean operations.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/arrangement/snap.hpp>

#include "written_boundary.hpp"

namespace snap_check {

/// The length of a boundary (arcs by their angle, from the doubles: for a bound, not an exact figure).
inline double length_of(const std::vector<arcsweep::RegionCycle>& cycles) {
  double sum = 0;
  for (const arcsweep::RegionCycle& c : cycles)
    for (const arcsweep::RegionCurve& x : c.curves) {
      const double chord = std::hypot(x.target_approx.x - x.source_approx.x, x.target_approx.y - x.source_approx.y);
      if (!x.circle) {
        sum += chord;
        continue;
      }
      const double r = std::sqrt(x.circle->r2_approx().mid());
      sum += 2 * r * std::asin(std::min(1.0, chord / (2 * r)));  // an edge is at most half a circle
    }
  return sum;
}

/// The first broken promise of s, the snapped boundary of `exact`; empty when there is none.
inline std::string problem(const arcsweep::SnappedRegion& s, const arcsweep::BooleanResult& exact) {
  using namespace arcsweep;
  const double g = s.grid;
  std::set<std::pair<double, double>> points;
  for (const SnappedCycle& c : s.cycles) {
    if (c.points.size() < 3) return "a cycle of fewer than 3 points";
    for (const Point& p : c.points) {
      if (std::nearbyint(p.x / g) * g != p.x || std::nearbyint(p.y / g) * g != p.y) return "a point off the grid";
      points.insert({p.x, p.y});
    }
  }
  Arrangement again;
  const written_boundary::Rearranged r = written_boundary::rearranged_records(snapped_records(s), &again);
  if (!r.closed) return "arranged again: not closed";
  for (const Arrangement::Vertex& v : again.vertices())
    if (!(v.point.is_double() && points.count({v.point.to_point().x, v.point.to_point().y})))
      return "two output edges cross between grid points";
  if (r.other_faces > 0) return std::to_string(r.other_faces) + " faces of winding other than 0 and 1";
  if (std::fabs(r.area - s.area) > 1e-12 * std::max(1.0, r.area)) return "the area reported is not the area arranged again";
  // Every boundary point moves by at most d (half a pixel's diagonal; a quarter step more where
  // arcs were flattened), so the two regions differ only within d of the exact boundary, whose
  // d-neighbourhood has an area of at most 2 d L + pi d^2 per cycle. (The 1e-9 covers the doubles
  // of L and of the areas, not the snapping.)
  const double d = g * (std::sqrt(0.5) + (s.flattened ? 0.25 : 0));
  const double bound = 2 * d * length_of(exact.boundary) + M_PI * d * d * static_cast<double>(exact.boundary.size());
  if (std::fabs(s.area - exact.area) > bound * (1 + 1e-9))
    return "the area moved by " + std::to_string(std::fabs(s.area - exact.area)) + ", more than the bound " + std::to_string(bound);
  return "";
}

}  // namespace snap_check
