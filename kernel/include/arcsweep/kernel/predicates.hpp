#pragma once
#include <cmath>
#include <optional>
// Exact predicates. Each one first evaluates a certified floating-point filter (a static error
// bound or interval arithmetic, kernel/interval.hpp) and runs the exact GMP stage only when the
// filter cannot decide; filter_stats() counts both. Every answer is exact for the exact inputs.
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/sign.hpp>
#include <arcsweep/kernel/stats.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

namespace detail {
// Shewchuk's static filter for orient2d: the sign of (a - c) x (b - c) when the rounded determinant
// is farther from zero than its error bound (ccwerrboundA = (3 + 16u)u, u = 2^-53), valid while
// nothing underflows or overflows (checked); nullopt otherwise.
inline std::optional<Orientation> orientation_filter(Point a, Point b, Point c) {
  if (a == b || b == c || c == a) return Collinear;  // exact: two points coincide
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  const double detsum = std::fabs(detleft) + std::fabs(detright);
  constexpr double kUnit = 0x1p-53;
  constexpr double kCcwErrBoundA = (3.0 + 16.0 * kUnit) * kUnit;  // error bound, not an epsilon
  if (std::isfinite(detsum) && detsum >= 0x1p-960) {
    const double errbound = kCcwErrBoundA * detsum;
    if (det > errbound) return LeftTurn;
    if (-det > errbound) return RightTurn;
  }
  return std::nullopt;
}
}  // namespace detail

/// Sign of the signed area of (a, b, c): LeftTurn (positive), RightTurn, Collinear.
Orientation orientation(Point a, Point b, Point c);
/// The orientation of three points with rational coordinates (intersection points of segments,
/// points of lines at rational x...): certified interval filter, then exact rationals. nullopt
/// when the filter cannot decide and a coordinate is irrational (not handled here).
std::optional<Orientation> orientation(const RootPoint& a, const RootPoint& b, const RootPoint& c);
/// Sign of the cross product (b1 - a1) x (b2 - a2) of two directions: Zero exactly when they are
/// parallel (or one is zero). Counted as an orientation.
Sign cross_sign(Point a1, Point b1, Point a2, Point b2);

/// Compare x coordinates / y coordinates / xy-lexicographically (x first, then y).
Comparison compare_x(const RootPoint& p, const RootPoint& q);
Comparison compare_y(const RootPoint& p, const RootPoint& q);
Comparison compare_xy(const RootPoint& p, const RootPoint& q);
/// xy-lexicographic order of two double points (exact).
inline bool xy_less(Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
/// compare_xy(p, q) == Smaller; two double points (input ends, most events of a sweep) are
/// compared as doubles inline, which is exact, and disjoint x enclosures (certified) decide inline
/// too, counted as compare_x's filter counts them: the event queue's comparisons mostly end there.
inline bool xy_less(const RootPoint& p, const RootPoint& q) {
  if (p.is_double() && q.is_double()) return xy_less(p.to_point(), q.to_point());
  if (!force_exact()) {
    const Interval &px = p.x_approx(), &qx = q.x_approx();
    if (px.hi() < qx.lo() || px.lo() > qx.hi()) {
      ++filter_stats(Predicate::CompareX).calls;
      return px.hi() < qx.lo();
    }
  }
  return compare_xy(p, q) == Comparison::Smaller;
}
/// Compare p's y with the y of the circle's centre.
Comparison compare_y_to_centre(const RootPoint& p, const Circle& c);
/// Compare p's x with the x of the circle's centre.
Comparison compare_x_to_centre(const RootPoint& p, const Circle& c);
inline bool equal(const RootPoint& p, const RootPoint& q) { return compare_xy(p, q) == Comparison::Equal; }

/// Position of p relative to the x-monotone curve c: Smaller (p below), Equal (p on c), Larger
/// (p above). For a vertical segment: Equal when p is within its y-range, else below/above it.
/// pre: left.x <= p.x <= right.x.
/// A double point against a non-vertical segment (most of a segment sweep's status-line searches)
/// is decided inline by the static filter, counted as the other cases are counted; the rest out of
/// line (detail::compare_y_at_x_general).
namespace detail {
Comparison compare_y_at_x_general(const RootPoint& p, const XCurve& c);
}  // namespace detail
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

/// Order of c1 and c2 just to the right of p: Smaller when c1 is below c2, Equal when they overlap
/// there. Tangent curves are ordered by curvature. A vertical segment going up from p is above every
/// other curve (the xy order is the sweep rotated by an infinitesimal angle).
/// pre: p lies on both curves and p < right end of each (xy order).
Comparison compare_y_right_of(const XCurve& c1, const XCurve& c2, const RootPoint& p);

/// Order of c1 and c2 just to the left of p: Smaller when c1 is below c2. A vertical segment coming
/// up to p from below is below every other curve.
/// pre: p lies on both curves and p > left end of each (xy order).
Comparison compare_y_left_of(const XCurve& c1, const XCurve& c2, const RootPoint& p);

/// Whether p lies on c (within its x-range and on it). Convenience over compare_y_at_x.
bool on_curve(const RootPoint& p, const XCurve& c);

}  // namespace arcsweep
