#include <arcsweep/kernel/circle.hpp>

#include <cassert>

#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep {

Circle::Circle(Rational cx, Rational cy, Rational r2)
    : cx_(std::move(cx)), cy_(std::move(cy)), r2_(std::move(r2)) {
  assert(sgn(r2_) > 0);
  icx_ = enclose(cx_);
  icy_ = enclose(cy_);
  ir2_ = enclose(r2_);
}

Circle::Circle(Point centre, double radius)
    : Circle(Rational(centre.x), Rational(centre.y), Rational(radius) * Rational(radius)) {}

Circle Circle::through(Point a, Point b, Point c) {
  // Circumcentre relative to a: u = a + (w * |v|^2 - v * |w|^2)^perp / (2 v x w), v = b - a, w = c - a.
  const Rational ax(a.x), ay(a.y);
  const Rational vx = Rational(b.x) - ax, vy = Rational(b.y) - ay;
  const Rational wx = Rational(c.x) - ax, wy = Rational(c.y) - ay;
  const Rational d = 2 * (vx * wy - vy * wx);
  assert(sgn(d) != 0);
  const Rational v2 = vx * vx + vy * vy, w2 = wx * wx + wy * wy;
  const Rational ux = (wy * v2 - vy * w2) / d;
  const Rational uy = (vx * w2 - wx * v2) / d;
  return Circle(ax + ux, ay + uy, ux * ux + uy * uy);
}

RootPoint Circle::leftmost() const { return RootPoint(cx_, Rational(-1), cy_, Rational(0), r2_); }
RootPoint Circle::rightmost() const { return RootPoint(cx_, Rational(1), cy_, Rational(0), r2_); }

ArcKind classify(const ArcRecord& a) {
  if (a.source == a.target) return ArcKind::Degenerate;
  if (a.mid == a.source || a.mid == a.target) return ArcKind::MidOnEnd;
  if (orientation(a.source, a.mid, a.target) == Collinear) return ArcKind::Segment;
  return ArcKind::Arc;
}

CircularArc make_arc(const ArcRecord& a) {
  assert(classify(a) == ArcKind::Arc);
  return CircularArc{Circle::through(a.source, a.mid, a.target), a.source, a.mid, a.target,
                     orientation(a.source, a.mid, a.target) == LeftTurn};
}

}  // namespace arcsweep
