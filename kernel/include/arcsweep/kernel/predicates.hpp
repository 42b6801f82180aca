#pragma once
// Exact predicates on points (orientation, comparisons of coordinates). Each one first evaluates
// certified floating-point filters (a static error bound, interval arithmetic: kernel/interval.hpp)
// and runs the exact stage only when they cannot decide; filter_stats() counts both. Every answer
// is exact for the exact inputs. The predicates on curves are in curve_ops.hpp (included below).
#include <cmath>
#include <optional>

#include <arcsweep/kernel/cross_bound.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/sign.hpp>
#include <arcsweep/kernel/stats.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

namespace detail {
// The first stage of orientation (Shewchuk's orient2d filter): the sign of (a - c) x (b - c) when
// the rounded determinant is farther from zero than Shewchuk's proven error bound
// (kOrient2dBound, cross_bound.hpp), where that holds (checked); nullopt otherwise.
inline std::optional<Orientation> orientation_filter(Point a, Point b, Point c) {
  if (a == b || b == c || c == a) return Collinear;  // exact: two points coincide
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  return certain_sign(detleft, detright, detleft - detright, kOrient2dBound<double>);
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

}  // namespace arcsweep

// The operations on x-monotone curves (compare_y_at_x, compare_y_right_of, ...), which this header
// declared before curve_ops.hpp existed: including it still declares them.
#include <arcsweep/kernel/curve_ops.hpp>
