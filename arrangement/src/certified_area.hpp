#pragma once
// Areas rounded from their exact values (docs/arrangement.md, "Areas").
//
// The exact area of a region is a sum over its boundary, traversed with the region on the left, of
// shoelace terms (u x v) / 2 of exact ends u, v (rational or one-root points; a trapezoid's corner
// on an arc may be a nested radical) and, for arcs, circular segments r^2 (theta - sin theta) / 2.
// certified_area() evaluates that sum in interval arithmetic (MPFR, outward rounding) at rising
// precision (Ziv's strategy) until both ends of the interval round to the same double: the
// result is the exact value rounded to nearest. First from the points' certified enclosures (no
// exact arithmetic: enough wherever the points are doubles or the region is large next to the
// enclosures), then from their exact values. Where the precision cap cannot decide (an exact
// value on a rounding boundary that the terms reach only in the limit) the result is a double
// next to it (faithful). Beyond DBL_MAX the result is +-infinity; below the smallest normal
// double, the nearest subnormal or zero.
#include <cstddef>
#include <functional>

#include <arcsweep/arrangement/arrangement.hpp>

namespace arcsweep::detail {

/// One end of a boundary side: an exact point, or the point of a curve (a line through two
/// doubles, or the upper or lower half of a circle) at the x of an exact point (a trapezoid's
/// corner on its wall).
struct AreaEnd {
  const RootPoint* point = nullptr;
  const Arrangement::Support* on = nullptr;  ///< null: `point` itself; else the curve at point's x
};

/// A side from u to v with the region on its left: a segment (circle == nullptr) or an arc of
/// circle, counterclockwise or not.
struct AreaSide {
  AreaEnd u, v;
  const Circle* circle = nullptr;
  bool ccw = false;
  /// For certified_areas: the side's weight (+1, -1 or 0) in each of the sums; certified_area
  /// reads weight[0] only.
  signed char weight[4] = {1, 0, 0, 0};
};

using AreaSideSink = std::function<void(const AreaSide&)>;
/// Calls its argument once per side of the region (it is called once per precision tried).
using AreaSides = std::function<void(const AreaSideSink&)>;

/// The region's area rounded to the nearest double (see the top of this file).
double certified_area(const AreaSides& sides);
/// n <= 4 such sums at once, side k counted weight[k] times in sum k (one pass evaluates each
/// side's exact ends once for all of them), into out[0 .. n).
void certified_areas(const AreaSides& sides, int n, double* out);

/// Half-edge h as a side (the face on its left), from its origin to its target.
AreaSide halfedge_side(const Arrangement& a, HalfedgeId h);
/// The sides of one cycle of half-edges (the face on their left).
void cycle_sides(const Arrangement& a, HalfedgeId start, const AreaSideSink& sink);

}  // namespace arcsweep::detail
