#pragma once
// RootPoint: any vertex the kernel produces. Its coordinates are
//   x = ax + bx*sqrt(c),  y = ay + by*sqrt(c)
// with rational ax, bx, ay, by, c and one shared root c (true of every intersection point of lines
// and circles with rational data, and of the leftmost/rightmost points of such circles).
// Input points (double coordinates) and rational points are special cases.
//
// Each RootPoint carries certified interval enclosures of its coordinates, which the filters use;
// the exact representation is shared (copying a RootPoint does not copy GMP numbers). A point with
// double coordinates has no exact part at all: its intervals are exact points.
#include <memory>
#include <string>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/one_root.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/rational.hpp>

namespace arcsweep {

class RootPoint {
 public:
  struct Exact {
    Rational ax, bx, ay, by, c;  // c >= 0; bx == by == 0 and c == 0 when the point is rational
  };

  RootPoint() = default;
  RootPoint(Point p) : x_(p.x), y_(p.y) {}  // NOLINT: input points are root points
  RootPoint(const Rational& x, const Rational& y);
  /// pre: c >= 0. Normalised: when sqrt(c) is rational the point is stored as a rational point,
  /// and a rational point whose coordinates are doubles is stored as a double point.
  RootPoint(Rational ax, Rational bx, Rational ay, Rational by, Rational c);

  const Interval& x_approx() const { return x_; }
  const Interval& y_approx() const { return y_; }
  /// True when both coordinates are doubles (then x_approx() and y_approx() are exact points).
  bool is_double() const { return !exact_; }
  bool is_rational() const { return !exact_ || sgn(exact_->c) == 0; }
  /// The double coordinates. pre: is_double().
  Point to_point() const { return {x_.lo(), y_.lo()}; }
  /// Nearest-ish doubles for output (within the enclosure).
  Point approx() const { return {x_.is_point() ? x_.lo() : x_.mid(), y_.is_point() ? y_.lo() : y_.mid()}; }

  /// True when both points share one exact representation (then they are equal). Cheap.
  bool shares_exact(const RootPoint& o) const { return exact_ && exact_ == o.exact_; }

  OneRoot x() const;
  OneRoot y() const;
  /// The exact coordinates in the shared-root form (computed for double points).
  Exact exact() const;
  std::string to_string() const;

 private:
  void set_from_exact(Exact e);

  Interval x_, y_;
  std::shared_ptr<const Exact> exact_;  // null iff both coordinates are doubles
};

}  // namespace arcsweep
