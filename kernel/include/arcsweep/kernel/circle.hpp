#pragma once
// Exact circles and oriented circular arcs.
#include <atomic>
#include <cstdint>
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
/// only an undecided case asks for the exact values). So is a circle given by centre and radius,
/// whose first enclosures are already those of its exact values (the doubles, and radius^2). The exact values, with their tighter
/// enclosures, are published once, as RootPoint's are: a const Circle may be read from many
/// threads at once.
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
  Circle(Circle&& o) noexcept;
  Circle& operator=(Circle&& o) noexcept;
  ~Circle();

  const Rational& cx() const { return exact().cx; }
  const Rational& cy() const { return exact().cy; }
  const Rational& r2() const { return exact().r2; }
  /// Certified enclosures: the first ones, or the exact values' (tighter) once those are computed.
  const Interval& cx_approx() const { return enclosures().cx; }
  const Interval& cy_approx() const { return enclosures().cy; }
  const Interval& r2_approx() const { return enclosures().r2; }
  /// Whether the exact values are at hand without computation.
  bool has_exact() const { return known() != nullptr; }
  /// For a circle through three points: its centre and squared radius over one integer
  /// denominator, cx = X / den, cy = Y / den, r2 = R / den^2 (not reduced: what the circumcentre
  /// formula gives on the points' integers), so that constructions on two circles can run on
  /// integers. false for circles given by centre and radius.
  bool integer_form(mpz_class& X, mpz_class& Y, mpz_class& R, mpz_class& den) const;

  /// For a circle through three points: those points (exact doubles on the circle); null for a
  /// circle given by centre and radius.
  const Point* through_points() const { return through_ ? p_ : nullptr; }

  /// The centre minus o's and the squared radius as double words with certified error bounds
  /// (<arcsweep/kernel/double_word.hpp>), from the centre and radius given or the three points;
  /// false for other circles, or when a bound is not finite.
  bool double_word(Point o, dw::Num* cx, dw::Num* cy, dw::Num* r2) const;

  /// Whether the first enclosures are those of the exact values (the exact values are known, or
  /// the circle is given by centre and radius): computing them would not narrow anything.
  bool enclosures_exact() const { return given_by_centre() || has_exact(); }
  /// Whether the circle was given by a double centre and radius.
  bool given_by_centre() const { return radius_ != 0; }

  /// Leftmost and rightmost points (cx -+ sqrt(r2), cy), lazy.
  RootPoint leftmost() const;
  RootPoint rightmost() const;

  /// Exact equality (the enclosures rule most pairs out without computing anything).
  friend bool operator==(const Circle& a, const Circle& b);
  friend bool operator!=(const Circle& a, const Circle& b) { return !(a == b); }

 private:
  struct Enclosures {
    Interval cx, cy, r2;
  };
  struct Exact {
    Rational cx, cy, r2;
  };
  enum : std::uint8_t { kLazy, kComputing, kExact };
  Circle() = default;
  RootPoint extreme(int side) const;  // side -1: leftmost, 1: rightmost
  bool exact_ready() const { return state_.load(std::memory_order_acquire) == kExact; }
  const Exact* known() const { return exact_ready() ? exact_.get() : nullptr; }
  const Exact& exact() const { return exact_ready() ? *exact_ : compute(); }
  const Enclosures& enclosures() const { return exact_ready() ? tight_ : first_; }
  /// The exact values from the three points. One thread computes them; one arriving meanwhile
  /// waits for its result (call_once, without its per-call overhead on the fast path above).
  const Exact& compute() const;
  void set_exact(Rational cx, Rational cy, Rational r2) const;  // pre: this thread may write them
  // What the filters read first, together: the first enclosures and the state.
  Enclosures first_;  // written only while the circle is made
  // exact_ and tight_ are written once, before state_ becomes kExact (release); read after it is
  // seen (acquire). Inline rather than behind the pointer: the filters read the enclosures often.
  mutable std::atomic<std::uint8_t> state_{kLazy};
  bool through_ = false;  // p_ defines the circle
  double radius_ = 0;     // Circle(Point, double): the radius given (the centre in p_[0]); else 0
  mutable std::unique_ptr<Exact> exact_;
  Point p_[3] = {};           // through(): the points (the exact values follow from them)
  mutable Enclosures tight_;  // of the exact values (tighter than first_)
};

/// An oriented arc of a circle from source to target (both on the circle, distinct), counterclockwise
/// or clockwise. Built from a three-point record; the mid point is kept for output.
struct CircularArc {
  Circle circle;
  Point source, mid, target;
  bool counterclockwise = true;
};

/// A three-point arc record classified exactly (docs/design.md, "The `.curves` format").
enum class ArcKind { Arc, Segment, Degenerate };
/// Arc: a proper arc; Segment: collinear with distinct ends (stands for source->target), which
/// includes a mid point equal to one of the ends; Degenerate: ends coincide (skipped and counted).
ArcKind classify(const ArcRecord& a);

/// pre: classify(a) == ArcKind::Arc.
CircularArc make_arc(const ArcRecord& a);

}  // namespace arcsweep
