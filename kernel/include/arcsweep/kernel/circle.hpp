#pragma once
// Exact circles and oriented circular arcs.
#include <optional>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/rational.hpp>
#include <arcsweep/kernel/root_point.hpp>

namespace arcsweep {

/// A circle with rational centre and rational squared radius (> 0).
class Circle {
 public:
  /// From a double centre and radius: squared radius exactly radius*radius. pre: radius != 0.
  Circle(Point centre, double radius);
  /// The circle through three points that make a left or right turn. pre: not collinear.
  static Circle through(Point a, Point b, Point c);
  /// pre: r2 > 0.
  Circle(Rational cx, Rational cy, Rational r2);

  const Rational& cx() const { return cx_; }
  const Rational& cy() const { return cy_; }
  const Rational& r2() const { return r2_; }
  const Interval& cx_approx() const { return icx_; }
  const Interval& cy_approx() const { return icy_; }
  const Interval& r2_approx() const { return ir2_; }

  /// Leftmost and rightmost points (cx -+ sqrt(r2), cy).
  RootPoint leftmost() const;
  RootPoint rightmost() const;

  friend bool operator==(const Circle& a, const Circle& b) {
    return a.cx_ == b.cx_ && a.cy_ == b.cy_ && a.r2_ == b.r2_;
  }
  friend bool operator!=(const Circle& a, const Circle& b) { return !(a == b); }

 private:
  Rational cx_, cy_, r2_;
  Interval icx_, icy_, ir2_;
};

/// An oriented arc of a circle from source to target (both on the circle, distinct), counterclockwise
/// or clockwise. Built from a three-point record; the mid point is kept for output.
struct CircularArc {
  Circle circle;
  Point source, mid, target;
  bool counterclockwise = true;
};

/// A three-point arc record classified exactly (DESIGN.md, `.curves` v1).
enum class ArcKind { Arc, Segment, Degenerate, MidOnEnd };
/// Arc: a proper arc; Segment: collinear with distinct ends (stands for source->target);
/// Degenerate: ends coincide and the points are collinear (skipped and counted);
/// MidOnEnd: the mid point coincides with one end but not the other (an input error).
ArcKind classify(const ArcRecord& a);

/// pre: classify(a) == ArcKind::Arc.
CircularArc make_arc(const ArcRecord& a);

}  // namespace arcsweep
