#pragma once
// Exact circles and oriented circular arcs.
#include <memory>
#include <optional>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/rational.hpp>
#include <arcsweep/kernel/root_point.hpp>

namespace arcsweep {

/// A circle with rational centre and rational squared radius (> 0).
///
/// A circle through three points is lazy: its centre and squared radius start as certified
/// enclosures (interval arithmetic on the circumcentre formula), and the exact rationals are
/// computed on first use of cx(), cy() or r2() (the filters of the predicates use the enclosures;
/// only an undecided case asks for the exact values). Like RootPoint, a Circle and its copies
/// belong to one thread.
class Circle {
 public:
  /// From a double centre and radius: squared radius exactly radius*radius. pre: radius != 0.
  Circle(Point centre, double radius);
  /// The circle through three points that make a left or right turn. pre: not collinear.
  static Circle through(Point a, Point b, Point c);
  /// pre: r2 > 0.
  Circle(Rational cx, Rational cy, Rational r2);
  Circle(const Circle& o);
  Circle& operator=(const Circle& o);
  Circle(Circle&&) noexcept = default;
  Circle& operator=(Circle&&) noexcept = default;
  ~Circle() = default;

  const Rational& cx() const { return exact().cx; }
  const Rational& cy() const { return exact().cy; }
  const Rational& r2() const { return exact().r2; }
  const Interval& cx_approx() const { return icx_; }
  const Interval& cy_approx() const { return icy_; }
  const Interval& r2_approx() const { return ir2_; }
  /// Whether the exact values are at hand without computation.
  bool has_exact() const { return static_cast<bool>(exact_); }
  /// For a circle through three points: its centre and squared radius over one integer
  /// denominator, cx = X / den, cy = Y / den, r2 = R / den^2 (not reduced: what the circumcentre
  /// formula gives on the points' integers), so that constructions on two circles can run on
  /// integers. false for circles given by centre and radius.
  bool integer_form(mpz_class& X, mpz_class& Y, mpz_class& R, mpz_class& den) const;

  /// For a circle through three points: those points (exact doubles on the circle); null for a
  /// circle given by centre and radius.
  const Point* through_points() const { return through_ ? p_ : nullptr; }

  /// Leftmost and rightmost points (cx -+ sqrt(r2), cy), lazy.
  RootPoint leftmost() const;
  RootPoint rightmost() const;

  /// Exact equality (the enclosures rule most pairs out without computing anything).
  friend bool operator==(const Circle& a, const Circle& b);
  friend bool operator!=(const Circle& a, const Circle& b) { return !(a == b); }

 private:
  struct Exact {
    Rational cx, cy, r2;
  };
  Circle() = default;
  const Exact& exact() const {
    if (!exact_) compute();
    return *exact_;
  }
  void compute() const;   // the exact values from the three points; tightens the enclosures
  void set_enclosures() const;
  Point p_[3] = {};       // through(): the points (the exact values follow from them)
  bool through_ = false;  // p_ defines the circle
  mutable std::unique_ptr<Exact> exact_;
  mutable Interval icx_, icy_, ir2_;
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
