#pragma once
// Exact constructions of points: the intersections of input segments, lines and circles, and the
// points of a line or a circle at a given x. Those of x-monotone curves are in curve_ops.hpp
// (included below).
#include <algorithm>
#include <memory>
#include <optional>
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
/// The same, sharing the circle with the (lazy) points it makes.
std::vector<RootIntersection> intersect_line(Point a, Point b, const std::shared_ptr<const Circle>& c);

/// Intersection of two circles: none, one tangency point, two points, or the same circle.
struct CircleIntersection {
  bool same_circle = false;
  std::vector<RootIntersection> points;  ///< sorted in xy order
};
CircleIntersection intersect(const Circle& c1, const Circle& c2);
CircleIntersection intersect(const std::shared_ptr<const Circle>& c1, const std::shared_ptr<const Circle>& c2);

/// Where the lines through (a, b) and (c, d) cross; false when they are parallel (or the same).
/// pre: a != b, c != d.
bool intersect_lines(Point a, Point b, Point c, Point d, RootPoint* out);

/// The point of the line through a and b (a.x != b.x) at the x-coordinate of p: exact and lazy
/// (rational for rational x, one-root in p's root otherwise).
RootPoint point_on_line_at_x(Point a, Point b, const RootPoint& p);
/// The point of the upper (or lower) half of circle c at the x-coordinate of p, when p's x is
/// rational and within the circle's x-range: (x, cy +- sqrt(r2 - (x - cx)^2)), a one-root point.
/// nullopt when p's x is irrational (the point is then a nested radical) or outside the circle.
std::optional<RootPoint> point_on_circle_at_x(const Circle& c, bool upper, const RootPoint& p);

}  // namespace arcsweep

// The operations on x-monotone curves (intersect, make_x_monotone, ...), which this header declared
// before curve_ops.hpp existed: including it still declares them.
#include <arcsweep/kernel/curve_ops.hpp>
