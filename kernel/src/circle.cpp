#include <arcsweep/kernel/circle.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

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

namespace {

// A double as m * 2^e with an integer m (53 bits at most); zero as 0 * 2^0.
void split(double v, mpz_class& m, long& e) {
  if (v == 0) {
    m = 0;
    e = 0;
    return;
  }
  int k = 0;
  const double f = std::frexp(v, &k);  // v = f * 2^k, 0.5 <= |f| < 1
  m = std::ldexp(f, 53);               // an integer, exactly
  e = static_cast<long>(k) - 53;
}

// q * 2^k, exactly (canonical in, canonical out).
void scale2(mpq_class& q, long k) {
  if (k > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  if (k < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
}

}  // namespace

Circle Circle::through(Point a, Point b, Point c) {
  // Circumcentre relative to a: u = a + (w * |v|^2 - v * |w|^2)^perp / (2 v x w), v = b - a, w = c - a.
  // All six coordinates are integers times 2^E (E the smallest exponent), so the formula runs on
  // integers and needs one gcd per coordinate at the end, not one per rational operation:
  // cx = (Ax d + Nx) / d * 2^E, r2 = (Nx^2 + Ny^2) / d^2 * 2^2E with d = 2 (v x w) in units of 2^2E.
  const double in[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  mpz_class m[6];
  long e[6];
  long E = 0;
  bool any = false;
  for (int i = 0; i < 6; ++i) {
    split(in[i], m[i], e[i]);
    if (in[i] != 0) E = any ? std::min(E, e[i]) : e[i], any = true;
  }
  for (int i = 0; i < 6; ++i)
    if (in[i] != 0 && e[i] > E) mpz_mul_2exp(m[i].get_mpz_t(), m[i].get_mpz_t(), static_cast<mp_bitcnt_t>(e[i] - E));
  const mpz_class vx = m[2] - m[0], vy = m[3] - m[1], wx = m[4] - m[0], wy = m[5] - m[1];
  const mpz_class d = 2 * (vx * wy - vy * wx);
  assert(sgn(d) != 0);
  const mpz_class v2 = vx * vx + vy * vy, w2 = wx * wx + wy * wy;
  const mpz_class nx = wy * v2 - vy * w2, ny = vx * w2 - wx * v2;
  Rational cx(m[0] * d + nx, d), cy(m[1] * d + ny, d), r2(nx * nx + ny * ny, d * d);
  cx.canonicalize();
  cy.canonicalize();
  r2.canonicalize();
  scale2(cx, E);
  scale2(cy, E);
  scale2(r2, 2 * E);
  return Circle(std::move(cx), std::move(cy), std::move(r2));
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
