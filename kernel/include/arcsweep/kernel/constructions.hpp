#pragma once
// Exact constructions: intersections and x-monotone subdivision.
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

/// Intersection of two x-monotone curves (closed pieces).
struct XIntersection {
  std::vector<RootIntersection> points;  ///< isolated common points, sorted in xy order
  bool overlap = false;                  ///< the curves share a piece of positive length ...
  RootPoint overlap_left, overlap_right; ///< ... from here to here (overlap only)
};
XIntersection intersect(const XCurve& c1, const XCurve& c2);
/// The same into *out, reusing its storage: no allocation for two segments (a sweep's common case).
void intersect(const XCurve& c1, const XCurve& c2, XIntersection* out);
/// For two segment pieces: the common point of their input segments (the closed segments
/// line_a() - line_b()), or the pieces' common point or overlap as intersect() gives them, into
/// *out: intersect() without its test that a crossing lies on the pieces themselves. A sweep's
/// pieces run from a left end not after the event to their input's right end (line_b()), so a
/// crossing of the inputs after the event is on both pieces, and the sweep keeps only those.
/// pre: both are segments.
/// Inline up to its first test, y_ranges_apart (which most of a sweep's neighbour pairs fail):
/// those cost no call.
inline void intersect_input_segments(const XCurve& c1, const XCurve& c2, XIntersection* out);
/// Whether the y-ranges of two segments' input segments (line_a() - line_b()) are apart, so that
/// the segments and their pieces have no common point: exact comparisons of their double ends.
/// Segments that share a point, an end included, have ranges that touch and are never apart.
/// (Only y: a sweep's neighbours both span the sweep line, so their x-ranges always meet.)
inline bool y_ranges_apart(const XCurve& c1, const XCurve& c2) {
  const XCurve::LinePoints l1 = c1.line_points(), l2 = c2.line_points();
  return std::max(l1.a.y, l1.b.y) < std::min(l2.a.y, l2.b.y) || std::max(l2.a.y, l2.b.y) < std::min(l1.a.y, l1.b.y);
}
namespace detail {
/// intersect_input_segments past its first test. pre: segments, !y_ranges_apart(c1, c2), *out cleared.
void intersect_input_segments_meeting_in_y(const XCurve& c1, const XCurve& c2, XIntersection* out);
}  // namespace detail
inline void intersect_input_segments(const XCurve& c1, const XCurve& c2, XIntersection* out) {
  out->points.clear();
  out->overlap = false;
  if (!y_ranges_apart(c1, c2)) detail::intersect_input_segments_meeting_in_y(c1, c2, out);
}
/// The point of the line through a and b (a.x != b.x) at the x-coordinate of p: exact and lazy
/// (rational for rational x, one-root in p's root otherwise).
RootPoint point_on_line_at_x(Point a, Point b, const RootPoint& p);
/// The point of the upper (or lower) half of circle c at the x-coordinate of p, when p's x is
/// rational and within the circle's x-range: (x, cy +- sqrt(r2 - (x - cx)^2)), a one-root point.
/// nullopt when p's x is irrational (the point is then a nested radical) or outside the circle.
std::optional<RootPoint> point_on_circle_at_x(const Circle& c, bool upper, const RootPoint& p);
/// Whether two x-monotone curves lie on the same line or the same circle half (then they can
/// overlap; elsewhere they meet in finitely many points).
bool same_support(const XCurve& c1, const XCurve& c2);
/// The same for supports given directly: the line through a1, b1 (circle1 == nullptr) or the
/// upper or lower half of *circle1, against the second support.
bool same_support(Point a1, Point b1, const Circle* circle1, bool upper1, Point a2, Point b2, const Circle* circle2,
                  bool upper2);

/// Cut an input curve into x-monotone pieces, in the curve's own order (source to target).
std::vector<XCurve> make_x_monotone(const Segment& s);  ///< pre: not degenerate
/// A segment is one x-monotone piece: that piece, without a vector. pre: not degenerate.
XCurve x_monotone_segment(const Segment& s);
std::vector<XCurve> make_x_monotone(const CircularArc& a);
/// A full circle: its lower half (left to right) then its upper half (right to left).
std::vector<XCurve> make_x_monotone_circle(const Circle& c);

}  // namespace arcsweep
