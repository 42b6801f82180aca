#pragma once
// Exact constructions: intersections and x-monotone subdivision.
#include <vector>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

/// Intersection of two closed segments.
struct SegmentIntersection {
  enum class Kind { None, Point, Overlap };
  Kind kind = Kind::None;
  RootPoint first;   ///< the point, or the lower end (xy order) of the overlap
  RootPoint second;  ///< the upper end of the overlap (Overlap only)
};
/// pre: neither segment is degenerate.
SegmentIntersection intersect(const Segment& s, const Segment& t);

/// An intersection point with its multiplicity (2 for a tangency).
struct RootIntersection {
  RootPoint point;
  int multiplicity = 1;
};

/// Points of the closed segment s on circle c, sorted in xy order. pre: s not degenerate.
std::vector<RootIntersection> intersect(const Segment& s, const Circle& c);
/// Points of the whole line through a and b on circle c, sorted in xy order. pre: a != b.
std::vector<RootIntersection> intersect_line(Point a, Point b, const Circle& c);

/// Intersection of two circles: none, one tangency point, two points, or the same circle.
struct CircleIntersection {
  bool same_circle = false;
  std::vector<RootIntersection> points;  ///< sorted in xy order
};
CircleIntersection intersect(const Circle& c1, const Circle& c2);

/// Cut an input curve into x-monotone pieces, in the curve's own order (source to target).
std::vector<XCurve> make_x_monotone(const Segment& s);  ///< pre: not degenerate
std::vector<XCurve> make_x_monotone(const CircularArc& a);
/// A full circle: its lower half (left to right) then its upper half (right to left).
std::vector<XCurve> make_x_monotone_circle(const Circle& c);

}  // namespace arcsweep
