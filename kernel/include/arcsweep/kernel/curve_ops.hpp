#pragma once
// The curve operations: everything the sweep, the DCEL and the decomposition ask of x-monotone
// curves (XCurve, xcurve.hpp), as one documented set in the manner of CGAL's ArrangementTraits_2
// concept. Every operation is exact for the exact inputs: filters only pick a stage, and every
// filter bound is certified (docs/kernel.md).
//
//   operation                    what it answers                                    declared
//   ---------------------------  -------------------------------------------------  -------------
//   make_x_monotone(curve)       an input curve cut into x-monotone pieces          here
//   c.left(), c.right()          the piece's ends (CGAL's min/max_vertex)           xcurve.hpp
//   compare_xy(p, q)             the sweep's event order of two points              predicates.hpp
//   compare_y_at_x(p, c)         p below / on / above c                             here
//   compare_y_right_of(c1,c2,p)  order of two curves just right of a common point   here
//   compare_y_left_of(c1,c2,p)   order of two curves just left of a common point    here
//   on_curve(p, c)               whether p lies on c                                here
//   intersect(c1, c2, out)       the common points and the overlap of two curves    here
//   intersect_input_segments     the same for the sweep's segment pieces (fast path) here
//   same_support(c1, c2)         one line or one circle half (may overlap)          here
//   c.set_left(p), c.with_ends   split a piece at a point of it                     xcurve.hpp
//
// The order conventions shared by all of them: points are ordered xy-lexicographically (x first,
// then y), which is the sweep line rotated by an infinitesimal angle; so a vertical segment is
// x-monotone (its lower end is its left end), it is the steepest curve leaving its lower end
// (above every other curve right of it) and arriving at its upper end (below every other curve
// left of it). Comparisons return Smaller / Equal / Larger in the sense "first argument below,
// on, above the second".
//
// Including predicates.hpp or constructions.hpp includes this header too (they declared these
// operations before it existed).
#include <algorithm>
#include <optional>
#include <vector>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/stats.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

// ---- make_x_monotone ------------------------------------------------------------------------------

/// Cut an input curve into x-monotone pieces, in the curve's own order (source to target).
/// post: consecutive pieces share an end; each piece remembers whether the curve runs left to right
/// along it (directed_right). A segment is one piece; an arc is cut at the leftmost and rightmost
/// points of its circle that lie inside it (at most three pieces).
std::vector<XCurve> make_x_monotone(const Segment& s);  ///< pre: s not degenerate
std::vector<XCurve> make_x_monotone(const CircularArc& a);  ///< pre: source != target
/// A full circle: its lower half (left to right) then its upper half (right to left), so that the
/// circle runs counterclockwise.
std::vector<XCurve> make_x_monotone_circle(const Circle& c);
/// make_x_monotone(s)'s one piece, without a vector. pre: s not degenerate.
XCurve x_monotone_segment(const Segment& s);

// ---- compare_y_at_x -------------------------------------------------------------------------------

namespace detail {
Comparison compare_y_at_x_general(const RootPoint& p, const XCurve& c);
}  // namespace detail

/// Position of p relative to the curve c: Smaller (p below c), Equal (p on c), Larger (p above).
/// A vertical segment answers Equal when p is within its y-range, else below / above it.
/// pre: c.left().x <= p.x <= c.right().x.
/// A double point against a non-vertical segment (most of a segment sweep's status-line searches)
/// is decided here, inline, by the static filter (counted as the other cases are); the rest out of
/// line (detail::compare_y_at_x_general).
inline Comparison compare_y_at_x(const RootPoint& p, const XCurve& c) {
  if (p.is_double() && c.is_segment() && !c.is_vertical() && !force_exact()) {
    // p above the line through a and b (a left of b) is a left turn a -> b -> p.
    const XCurve::LinePoints l = c.line_points();
    if (const std::optional<Orientation> o = detail::orientation_filter(l.a, l.b, p.to_point())) {
      ++filter_stats(Predicate::CompareYAtX).calls;
      return to_comparison(*o);
    }
  }
  return detail::compare_y_at_x_general(p, c);
}

// ---- compare_y_right_of / compare_y_left_of -------------------------------------------------------

/// Order of c1 and c2 just to the right of p: Smaller when c1 is below c2 there, Equal when they
/// overlap there. Curves with a common tangent are ordered by curvature. A vertical segment going up
/// from p is above every other curve.
/// pre: p lies on both curves, and p < c1.right(), p < c2.right() (xy order).
Comparison compare_y_right_of(const XCurve& c1, const XCurve& c2, const RootPoint& p);

/// Order of c1 and c2 just to the left of p: Smaller when c1 is below c2 there, Equal when they
/// overlap there. A vertical segment coming up to p from below is below every other curve.
/// pre: p lies on both curves, and p > c1.left(), p > c2.left() (xy order).
Comparison compare_y_left_of(const XCurve& c1, const XCurve& c2, const RootPoint& p);

// ---- on_curve -------------------------------------------------------------------------------------

/// Whether p lies on c: within its x-range (xy range for a vertical segment) and on it. No
/// precondition (compare_y_at_x with its range test in front).
bool on_curve(const RootPoint& p, const XCurve& c);

// ---- intersect ------------------------------------------------------------------------------------

/// What two x-monotone curves (closed pieces) have in common.
struct XIntersection {
  std::vector<RootIntersection> points;  ///< isolated common points, sorted in xy order
  bool overlap = false;                  ///< the curves share a piece of positive length ...
  RootPoint overlap_left, overlap_right; ///< ... from here to here (overlap only)
};

/// The common points and the overlap of c1 and c2, into *out (its old content replaced; its storage
/// reused, so two segments cost no allocation).
/// post: out->points are the isolated common points of the two closed pieces, each once, sorted in
/// xy order (RootIntersection, constructions.hpp), a tangency with multiplicity 2; an end the
/// curves visibly share (the same double point, or one exact representation) is reported as that
/// very point, so that it compares equal to it without arithmetic. When the pieces
/// lie on one support (same_support) and share a piece of positive length, out->overlap is set and
/// overlap_left < overlap_right are its ends; out->points is then empty. Pieces of one support
/// that touch at one end report that end as a point.
/// No precondition.
void intersect(const XCurve& c1, const XCurve& c2, XIntersection* out);
/// The same, returned.
inline XIntersection intersect(const XCurve& c1, const XCurve& c2) {
  XIntersection x;
  intersect(c1, c2, &x);
  return x;
}

/// Whether the y-ranges of two segments' input segments (line_a() - line_b()) are apart, so that
/// the segments and their pieces have no common point: exact comparisons of their double ends.
/// Segments that share a point, an end included, have ranges that touch and are never apart.
/// (Only y: a sweep's neighbours both span the sweep line, so their x-ranges always meet.)
/// pre: both are segments.
inline bool y_ranges_apart(const XCurve& c1, const XCurve& c2) {
  const XCurve::LinePoints l1 = c1.line_points(), l2 = c2.line_points();
  return std::max(l1.a.y, l1.b.y) < std::min(l2.a.y, l2.b.y) || std::max(l2.a.y, l2.b.y) < std::min(l1.a.y, l1.b.y);
}

namespace detail {
/// intersect_input_segments after its inline first test. pre: segments, !y_ranges_apart(c1, c2),
/// *out cleared. (Not an operation of its own.)
void intersect_input_segments_meeting_in_y(const XCurve& c1, const XCurve& c2, XIntersection* out);
}  // namespace detail

/// The sweep's fast path for two segment pieces: intersect(c1, c2, out) without its test that a
/// crossing lies on the pieces themselves. out gets the common point of their input segments (the
/// closed segments line_a() - line_b()), or, where the pieces share an end or lie on one line,
/// what intersect() gives.
/// pre: both are segments.
/// post: as intersect()'s, except that a crossing of the input segments off the pieces is reported
/// too. So where both pieces run from a left end not after a point p to their input's right end
/// (line_b()), as a sweep's pieces at event p do, every crossing right of p is one of the pieces'.
/// Inline up to its first test, y_ranges_apart (which most of a sweep's neighbour pairs fail): those
/// cost no call.
inline void intersect_input_segments(const XCurve& c1, const XCurve& c2, XIntersection* out) {
  out->points.clear();
  out->overlap = false;
  if (!y_ranges_apart(c1, c2)) detail::intersect_input_segments_meeting_in_y(c1, c2, out);
}

// ---- same_support ---------------------------------------------------------------------------------

/// Whether two x-monotone curves lie on the same line or on the same half of one circle (then they
/// can overlap; otherwise they meet in at most two points). No precondition.
bool same_support(const XCurve& c1, const XCurve& c2);
/// The same for two circle halves given directly: the upper (y >= cy) or lower half of c1 and of c2.
bool same_circle_half(const Circle& c1, bool upper1, const Circle& c2, bool upper2);

}  // namespace arcsweep
