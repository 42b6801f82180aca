#include <arcsweep/kernel/constructions.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <type_traits>

#include <arcsweep/kernel/double_word.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "ball.hpp"
#include <arcsweep/kernel/cross_bound.hpp>
#include "crossing_bounds.hpp"
#include "dyadic.hpp"
#include "tighter.hpp"

// The file in the order it is read, each piece before its first use:
//   in the anonymous namespace, the machinery:
//     1. the crossing of two lines (exact on integers; lazy points; the first enclosure);
//     2. crossings with circles (the candidates, i.e. the filter; lazy points; exact constructions);
//     3. the point of a line at a given x;
//     4. the intersection of x-monotone pieces (overlaps, shared ends, which crossings lie on the
//        pieces);
//     5. the cutting of arcs into x-monotone pieces;
//   then the public functions: the constructions of constructions.hpp, then the curve operations
//   of curve_ops.hpp, each in its header's order.

namespace arcsweep {
namespace {

// Intersection points into xy order.
void sort_xy(std::vector<RootIntersection>& v) {
  if (v.size() == 2) {  // the common case (two crossings): one comparison, no sort
    if (xy_less(v[1].point, v[0].point)) std::swap(v[0], v[1]);
    return;
  }
  std::sort(v.begin(), v.end(), [](const RootIntersection& a, const RootIntersection& b) { return xy_less(a.point, b.point); });
}

// ==== 1. The crossing of two lines ===============================================================

// A finite double with at most 26 significant bits (zero included).
bool few_bits(double v) {
  if (!std::isfinite(v)) return false;
  if (v == 0) return true;
  std::int64_t i = 0;
  long e = 0;
  dyadic::odd_split(v, i, e);
  return (i < 0 ? -i : i) < (std::int64_t{1} << 26);
}

// The crossing of the line through a and b with the line through c and d on integers: the eight
// coordinates are integers times 2^E (dyadic.hpp), x = a.x + l (b.x - a.x),
// l = ((c - a) x (d - c)) / ((b - a) x (d - c)), so x = xn 2^E / den and y = yn 2^E / den. Calls
// emit(xn, yn, den, E) with Int128s for grid-like inputs (|u|, |v| < 2^32: den, num < 2^65, and
// m[0] den + num ux, each term below 2^97, below 2^98), mpz_class otherwise; false when the lines
// are parallel (or one line).
template <class Emit>
bool crossing_integers(Point a, Point b, Point c, Point d, Emit&& emit) {
  const double in[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  return dyadic::with_integers(in, 8, [&](const auto* m, long E, auto zero) {
    using Z = decltype(zero);
    const Z ux = Z(m[2]) - m[0], uy = Z(m[3]) - m[1], vx = Z(m[6]) - m[4], vy = Z(m[7]) - m[5];
    const Z den = ux * vy - uy * vx;
    if (den == 0) return false;
    const Z num = (Z(m[4]) - m[0]) * vy - (Z(m[5]) - m[1]) * vx;  // l = num / den
    const Z xn = Z(m[0]) * den + num * ux, yn = Z(m[1]) * den + num * uy;
    emit(xn, yn, den, E);
    return true;
  });
}

// The crossing exactly, canonical: one gcd per coordinate at the end instead of one per rational
// operation (much less work).
bool exact_crossing(Point a, Point b, Point c, Point d, Rational* x, Rational* y) {
  return crossing_integers(a, b, c, d, [&](const auto& xn, const auto& yn, const auto& den, long E) {
    dyadic::set_quotient(*x, xn, den);
    dyadic::set_quotient(*y, yn, den);
    dyadic::scale2(*x, E);
    dyadic::scale2(*y, E);
  });
}

// The same as unreduced integers: x = X 2^E / D, y = Y 2^E / D (no gcd).
bool crossing_fraction(Point a, Point b, Point c, Point d, mpz_class& X, mpz_class& Y, mpz_class& D, long& E) {
  return crossing_integers(a, b, c, d, [&](const auto& xn, const auto& yn, const auto& den, long e) {
    if constexpr (std::is_same_v<std::decay_t<decltype(den)>, mpz_class>) {
      X = xn, Y = yn, D = den;
    } else {
      dyadic::set_int128(X.get_mpz_t(), xn);
      dyadic::set_int128(Y.get_mpz_t(), yn);
      dyadic::set_int128(D.get_mpz_t(), den);
    }
    E = e;
  });
}

// The exact value of a lazy crossing (made only for lines whose determinant's enclosure excludes
// zero, so they cross).
RootPoint::Exact crossing_value(Point a, Point b, Point c, Point d) {
  RootPoint::Exact e;
  const bool crossing = exact_crossing(a, b, c, d, &e.ax, &e.ay);
  assert(crossing);
  (void)crossing;
  return e;
}

class LineLineRecipe final : public RootPoint::Recipe {
 public:
  LineLineRecipe(Point a, Point b, Point c, Point d) : a_(a), b_(b), c_(c), d_(d) {}
  RootPoint::Exact compute() const override { return crossing_value(a_, b_, c_, d_); }
  bool tighter(RootPoint::TightBox* box) const override { return detail::tighter_crossing(a_, b_, c_, d_, box); }
  bool fraction(mpz_class& X, mpz_class& Y, mpz_class& D, long& E) const override {
    return crossing_fraction(a_, b_, c_, d_, X, Y, D, E);
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {
    return dw::crossing(a_.x, a_.y, b_.x, b_.y, c_.x, c_.y, d_.x, d_.y, o.x, o.y, x, y);
  }

 private:
  Point a_, b_, c_, d_;
};

// The same for two shared lines (the sweep's pieces): two pointers instead of four points.
class SharedLinesRecipe final : public RootPoint::Recipe {
 public:
  SharedLinesRecipe(SharedLine l1, SharedLine l2) : l1_(std::move(l1)), l2_(std::move(l2)) { holds_parts_ = true; }
  RootPoint::Exact compute() const override { return crossing_value(l1_.a(), l1_.b(), l2_.a(), l2_.b()); }
  bool tighter(RootPoint::TightBox* box) const override { return detail::tighter_crossing(l1_.a(), l1_.b(), l2_.a(), l2_.b(), box); }
  bool fraction(mpz_class& X, mpz_class& Y, mpz_class& D, long& E) const override {
    return crossing_fraction(l1_.a(), l1_.b(), l2_.a(), l2_.b(), X, Y, D, E);
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {
    const Point a = l1_.a(), b = l1_.b(), c = l2_.a(), d = l2_.b();
    return dw::crossing(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y, o.x, o.y, x, y);
  }

 private:
  SharedLine l1_, l2_;
};

// The first enclosure of the crossing of two lines: the forward error bound of crossing_bounds.hpp
// (its derivation is there) in doubles.
bool crossing_enclosure(Point a, Point b, Point c, Point d, Interval* x, Interval* y) {
  double x0, x1, y0, y1;
  if (!detail::crossing_bounds<double>(a, b, c, d, &x0, &x1, &y0, &y1)) return false;
  *x = Interval(x0, x1);
  *y = Interval(y0, y1);
  return true;
}

// intersect_lines; a lazy crossing of two segment pieces (s1 on the line through a, b; s2 through
// c, d) keeps their shared lines, else the four points.
bool intersect_lines_of(Point a, Point b, Point c, Point d, const XCurve* s1, const XCurve* s2, RootPoint* out) {
  if (!force_exact()) {
    Interval x, y;
    bool known = crossing_enclosure(a, b, c, d, &x, &y);
    if (!known) {
      const Interval ax(a.x), ay(a.y);
      const Interval ux = Interval(b.x) - ax, uy = Interval(b.y) - ay;
      const Interval vx = Interval(d.x) - Interval(c.x), vy = Interval(d.y) - Interval(c.y);
      const Interval den = ux * vy - uy * vx;
      const std::optional<Sign> sd = den.sign();
      if (sd && *sd != Sign::Zero) {
        const Interval wx = Interval(c.x) - ax, wy = Interval(c.y) - ay;
        const Interval lambda = (wx * vy - wy * vx) / den;
        x = ax + lambda * ux;
        y = ay + lambda * uy;
        known = true;
      }
    }
    if (known && x.is_point() && y.is_point()) {  // certified enclosures of width zero: exact
      *out = RootPoint(Point{x.lo(), y.lo()});
      return true;
    }
    if (known) {
      // Inputs on a grid cross at grid-like points, which are often doubles. When the middle of
      // both enclosures is a double with few significant bits, test exactly whether it is the
      // crossing: then the point is a plain double and later comparisons need no GMP. (Generic
      // inputs almost never pass the cheap bit test, so they pay nothing.)
      const Point cand{x.mid(), y.mid()};
      if (few_bits(cand.x) && few_bits(cand.y) && x.lo() <= cand.x && cand.x <= x.hi() && y.lo() <= cand.y &&
          cand.y <= y.hi() && orientation(a, b, cand) == Collinear && orientation(c, d, cand) == Collinear) {
        *out = RootPoint(cand);  // on both lines, which cross once: the crossing itself
        return true;
      }
      if (s1 && s2) *out = RootPoint::lazy(x, y, std::make_unique<const SharedLinesRecipe>(s1->shared_line(), s2->shared_line()));
      else *out = RootPoint::lazy(x, y, std::make_unique<const LineLineRecipe>(a, b, c, d));
      return true;
    }
  }
  Rational x, y;
  if (!exact_crossing(a, b, c, d, &x, &y)) return false;
  *out = RootPoint(x, y);
  return true;
}

// ==== 2. Crossings with circles ==================================================================

// Each construction with a circle decides first, in interval arithmetic, whether the discriminant
// is certainly positive or negative; then it makes lazy points (enclosures now, the exact one-root
// form on demand). Only near-tangencies (discriminant not certain) run the exact construction at
// once.

// The crossings of a line or circle with a circle as enclosures, before any point is made: none
// (surely none) or two (surely two), candidate i of sign sign[i]. False when intervals cannot
// tell (tangency...): the exact construction decides then.
struct Candidates {
  int n = 0;
  Interval x[2], y[2];
  int sign[2] = {1, -1};
};

// The candidates' arithmetic: Interval where the circle is exact in doubles (its exact sums and
// zero products keep exact cases exact: circles on a grid cross at points it finds exactly), Ball
// elsewhere (ball.hpp: the same formulas, certified, less work; its enclosures are
// tested for overflow, and where a line's coordinate is constant the point keeps it exactly).
using detail::finite;
using detail::lift;
using detail::surely_negative;
using detail::surely_positive;
using detail::to_interval;
using detail::twice;
// Centre and squared radius are doubles (not to be confused with Circle::has_exact, which says the
// exact values were computed).
bool exact_in_doubles(const Circle& c) { return c.cx_approx().is_point() && c.cy_approx().is_point() && c.r2_approx().is_point(); }

// The line through a and b against circle c: points a + t (b - a), in xy order.
template <class T>
bool line_circle_candidates_in(Point a, Point b, const Circle& c, Candidates* out) {
  const T ax = lift<T>(a.x), ay = lift<T>(a.y);
  const T dx = lift<T>(b.x) - ax, dy = lift<T>(b.y) - ay;
  const T ex = ax - lift<T>(c.cx_approx()), ey = ay - lift<T>(c.cy_approx());
  const T A = square(dx) + square(dy);
  const T B = dx * ex + dy * ey;
  const T C = square(ex) + square(ey) - lift<T>(c.r2_approx());
  const T disc = square(B) - A * C;
  if (surely_negative(disc)) {
    out->n = 0;
    return true;
  }
  if (!surely_positive(disc)) return false;
  const T root = sqrt(disc);
  // Smaller t first; that is xy order when b is after a in xy order.
  const bool flip = xy_less(b, a);
  out->n = 2;
  for (int i = 0; i < 2; ++i) {
    const int sign = (i == 0) != flip ? -1 : 1;
    const T t = (-B + (sign > 0 ? root : -root)) / A;
    const T x = ax + t * dx, y = ay + t * dy;
    if (!finite(x) || !finite(y)) return false;
    out->sign[i] = sign;
    out->x[i] = b.x == a.x ? Interval(a.x) : to_interval(x);  // (a vertical line: x exactly)
    out->y[i] = b.y == a.y ? Interval(a.y) : to_interval(y);
  }
  return true;
}

bool line_circle_candidates(Point a, Point b, const Circle& c, Candidates* out) {
  return exact_in_doubles(c) ? line_circle_candidates_in<Interval>(a, b, c, out) : line_circle_candidates_in<detail::Ball>(a, b, c, out);
}

// Two circles: the candidate of sign s at b + s sqrt(h2 / D) (-dy, dx) (not sorted).
template <class T>
bool circle_candidates_in(const Circle& c1, const Circle& c2, Candidates* out) {
  const T x1 = lift<T>(c1.cx_approx()), y1 = lift<T>(c1.cy_approx()), r1 = lift<T>(c1.r2_approx());
  const T x2 = lift<T>(c2.cx_approx()), y2 = lift<T>(c2.cy_approx()), r2 = lift<T>(c2.r2_approx());
  const T dx = x2 - x1, dy = y2 - y1;
  const T D = square(dx) + square(dy);
  if (!surely_positive(D)) return false;
  const T t0 = (D + r1 - r2) / twice(D);
  const T h2 = r1 - square(t0) * D;
  if (surely_negative(h2)) {
    out->n = 0;
    return true;
  }
  if (!surely_positive(h2)) return false;
  const T bx = x1 + t0 * dx, by = y1 + t0 * dy;
  const T root = sqrt(h2 / D);
  // b -/+ root (dy, -dx) for sign +1 / -1 (sign[0] = 1): the products once, the rounding being
  // symmetric under negation.
  const T rdx = root * dx, rdy = root * dy;
  const T px0 = bx - rdy, py0 = by + rdx, px1 = bx + rdy, py1 = by - rdx;
  if (!finite(px0) || !finite(py0) || !finite(px1) || !finite(py1)) return false;
  out->n = 2;
  out->sign[0] = 1;
  out->sign[1] = -1;
  out->x[0] = to_interval(px0);
  out->y[0] = to_interval(py0);
  out->x[1] = to_interval(px1);
  out->y[1] = to_interval(py1);
  return true;
}

bool circle_candidates(const Circle& c1, const Circle& c2, Candidates* out) {
  return exact_in_doubles(c1) && exact_in_doubles(c2) ? circle_candidates_in<Interval>(c1, c2, out)
                                      : circle_candidates_in<detail::Ball>(c1, c2, out);
}

// A second filter stage for the crossings of circles through three points (Recipe::tighter): the
// candidates again, from the enclosures of the circles' exact values (computing those once per
// circle, a few integer operations, and far less than an exact comparison of two crossings). The
// first enclosures are as wide as the circles' own enclosures make them: a crossing of two large,
// nearly tangent circles is far wider than a double's accuracy.
bool tighter_candidate(const Candidates& k, bool found, int sign, RootPoint::TightBox* box) {
  if (!found || k.n != 2) return false;
  const int i = k.sign[0] == sign ? 0 : 1;
  *box = RootPoint::TightBox{k.x[i].lo(), k.x[i].hi(), k.y[i].lo(), k.y[i].hi()};
  return true;
}

// Whether {c1, c2} is the pair {k1, k2} (either order): the circles a crossing was made of.
bool same_pair(const Circle* c1, const Circle* c2, const Circle* k1, const Circle* k2) {
  return (c1 == k1 && c2 == k2) || (c1 == k2 && c2 == k1);
}

// The mirror image q = p - k (dy, -dx), k = 2 ((p - c1) x d) / |d|^2, d = c2 - c1, of a point p of
// two circles across their line of centres, exactly: their other common point. False (q not set)
// when (p - c1) x d = 0: the circles are tangent at p. pre: the centres differ.
bool exact_mirror(const Circle& c1, const Circle& c2, Point p, Rational* qx, Rational* qy) {
  const Rational dx = c2.cx() - c1.cx(), dy = c2.cy() - c1.cy();
  const Rational px(p.x), py(p.y);
  const Rational cross = (px - c1.cx()) * dy - (py - c1.cy()) * dx;
  if (sgn(cross) == 0) return false;
  const Rational k = 2 * cross / (dx * dx + dy * dy);
  *qx = px - k * dy;
  *qy = py + k * dx;
  return true;
}

// Point a + t d on the line through a and b, t = (-B + sign sqrt(disc)) / A (see exact_line_circle).
class LineCircleRecipe final : public RootPoint::Recipe {
 public:
  LineCircleRecipe(Point a, Point b, std::shared_ptr<const Circle> c, int sign)
      : a_(a), b_(b), c_(std::move(c)), sign_(sign), first_exact_(c_->enclosures_exact()) {}
  // Whether this is a crossing of the line through a, b (either way round) and circle c.
  bool of(Point a, Point b, const Circle* c) const {
    return c_.get() == c && ((a_ == a && b_ == b) || (a_ == b && b_ == a));
  }
  RootPoint::Exact compute() const override {
    const Rational ax(a_.x), ay(a_.y);
    const Rational dx = Rational(b_.x) - ax, dy = Rational(b_.y) - ay;
    const Rational ex = ax - c_->cx(), ey = ay - c_->cy();
    const Rational A = dx * dx + dy * dy, B = dx * ex + dy * ey, C = ex * ex + ey * ey - c_->r2();
    const Rational t0 = -B / A;
    return {ax + t0 * dx, sign_ * dx / A, ay + t0 * dy, sign_ * dy / A, B * B - A * C};
  }
  bool tighter(RootPoint::TightBox* box) const override {
    if (first_exact_) return false;  // the first enclosures came from the exact values already
    (void)c_->cx();                  // the exact circle, and its enclosures with it
    Candidates k;
    return tighter_candidate(k, line_circle_candidates(a_, b_, *c_, &k), sign_, box);
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {
    dw::Num cx, cy, r2;
    if (!c_->double_word(o, &cx, &cy, &r2)) return false;
    const dw::Num ax = dw::diff(a_.x, o.x), ay = dw::diff(a_.y, o.y);
    const dw::Num dx = dw::diff(b_.x, a_.x), dy = dw::diff(b_.y, a_.y), ex = ax - cx, ey = ay - cy;
    const dw::Num A = dx * dx + dy * dy, B = dx * ex + dy * ey, C = ex * ex + ey * ey - r2;
    const dw::Num root = dw::sqrt(B * B - A * C);
    const dw::Num t = ((sign_ > 0 ? root : -root) - B) / A;
    *x = ax + t * dx;
    *y = ay + t * dy;
    return dw::ok(*x) && dw::ok(*y);
  }

 private:
  Point a_, b_;
  std::shared_ptr<const Circle> c_;
  int sign_;
  bool first_exact_;  // the circle was exact when the point was made
};

// The crossings of two circles with distinct centres: b -+ sqrt(k) (-dy, dx), where b is the foot
// of their radical line on the centre line, d = c2 - c1 and k = h^2 / D (h the half chord,
// D = |d|^2): none when k < 0, the one point b (a tangency) when k = 0. false when the centres
// coincide.
//
// Circles through three points run on integers: with cx_i = X_i / d_i, cy_i = Y_i / d_i,
// r2_i = R_i / d_i^2 (Circle::integer_form) and e = d1 d2, d = (DX, DY) / e with
// DX = X2 d1 - X1 d2; D = Dn / e^2, Dn = DX^2 + DY^2; b = c1 + t0 d with t0 = Tn / Td,
// Tn = Dn + R1 d2^2 - R2 d1^2, Td = 2 Dn, so b = (X1 d2 Td + Tn DX, Y1 d2 Td + Tn DY) / (e Td); and
// k = Hn / (Td^2 Dn), Hn = R1 d2^2 Td^2 - Tn^2 Dn. The same values as the rational formula below,
// with one gcd per coordinate at the end instead of one per operation (and neither circle's own
// rationals computed).
struct CircleCrossings {
  Rational bx, by, dx, dy, k;
};
bool circle_crossings(const Circle& c1, const Circle& c2, CircleCrossings* out) {
  mpz_class X1, Y1, R1, d1, X2, Y2, R2, d2;
  if (c1.integer_form(X1, Y1, R1, d1) && c2.integer_form(X2, Y2, R2, d2)) {
    const mpz_class e = d1 * d2, DX = X2 * d1 - X1 * d2, DY = Y2 * d1 - Y1 * d2;
    const mpz_class Dn = DX * DX + DY * DY;
    if (sgn(Dn) == 0) return false;
    const mpz_class d1s = d1 * d1, d2s = d2 * d2;
    const mpz_class Tn = Dn + R1 * d2s - R2 * d1s, Td = 2 * Dn, Td2 = Td * Td;
    const mpz_class fden = e * Td;
    dyadic::set_quotient(out->bx, X1 * d2 * Td + Tn * DX, fden);
    dyadic::set_quotient(out->by, Y1 * d2 * Td + Tn * DY, fden);
    dyadic::set_quotient(out->dx, DX, e);
    dyadic::set_quotient(out->dy, DY, e);
    dyadic::set_quotient(out->k, R1 * d2s * Td2 - Tn * Tn * Dn, Td2 * Dn);
    return true;
  }
  out->dx = c2.cx() - c1.cx();
  out->dy = c2.cy() - c1.cy();
  const Rational D = out->dx * out->dx + out->dy * out->dy;
  if (sgn(D) == 0) return false;
  const Rational t0 = (D + c1.r2() - c2.r2()) / (2 * D);
  out->bx = c1.cx() + t0 * out->dx;
  out->by = c1.cy() + t0 * out->dy;
  out->k = (c1.r2() - t0 * t0 * D) / D;
  return true;
}

// Point b + sign sqrt(k) (-dy, dx) of two circles (circle_crossings).
class CircleCircleRecipe final : public RootPoint::Recipe {
 public:
  CircleCircleRecipe(std::shared_ptr<const Circle> c1, std::shared_ptr<const Circle> c2, int sign)
      : c1_(std::move(c1)), c2_(std::move(c2)), sign_(sign), first_exact_(c1_->enclosures_exact() && c2_->enclosures_exact()) {}
  // Whether this is a crossing of circles k1 and k2 (either order).
  bool of(const Circle* k1, const Circle* k2) const { return same_pair(c1_.get(), c2_.get(), k1, k2); }
  RootPoint::Exact compute() const override {
    CircleCrossings k;
    const bool distinct = circle_crossings(*c1_, *c2_, &k);  // made only for circles that cross
    assert(distinct);
    (void)distinct;
    return {k.bx, -sign_ * k.dy, k.by, sign_ * k.dx, k.k};
  }
  bool tighter(RootPoint::TightBox* box) const override {
    if (first_exact_) return false;  // (as LineCircleRecipe::tighter)
    (void)c1_->cx();
    (void)c2_->cx();
    Candidates k;
    return tighter_candidate(k, circle_candidates(*c1_, *c2_, &k), sign_, box);
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {  // circle_crossings' formula
    dw::Num x1, y1, r1, x2, y2, r2;
    if (!c1_->double_word(o, &x1, &y1, &r1) || !c2_->double_word(o, &x2, &y2, &r2)) return false;
    const dw::Num dx = x2 - x1, dy = y2 - y1, D = dx * dx + dy * dy;
    const dw::Num t0 = (D + r1 - r2) / dw::scaled(D, 1);
    const dw::Num h = dw::sqrt((r1 - t0 * t0 * D) / D);
    const dw::Num s = sign_ > 0 ? h : -h;
    *x = x1 + t0 * dx - s * dy;
    *y = y1 + t0 * dy + s * dx;
    return dw::ok(*x) && dw::ok(*y);
  }

 private:
  std::shared_ptr<const Circle> c1_, c2_;
  int sign_;
  bool first_exact_;  // both circles were exact when the point was made
};

// The mirror image of a common point p of two circles across their line of centres (exact_mirror):
// their other common point (rational).
class MirrorRecipe final : public RootPoint::Recipe {
 public:
  MirrorRecipe(std::shared_ptr<const Circle> c1, std::shared_ptr<const Circle> c2, Point p)
      : c1_(std::move(c1)), c2_(std::move(c2)), p_(p) {}
  // Whether this is a crossing of circles k1 and k2 (either order).
  bool of(const Circle* k1, const Circle* k2) const { return same_pair(c1_.get(), c2_.get(), k1, k2); }
  RootPoint::Exact compute() const override {
    Rational qx, qy;
    const bool crossing = exact_mirror(*c1_, *c2_, p_, &qx, &qy);  // made only for circles not tangent at p
    assert(crossing);
    (void)crossing;
    return {std::move(qx), 0, std::move(qy), 0, 0};
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {  // exact_mirror's formula
    dw::Num x1, y1, r1, x2, y2, r2;
    if (!c1_->double_word(o, &x1, &y1, &r1) || !c2_->double_word(o, &x2, &y2, &r2)) return false;
    const dw::Num dx = x2 - x1, dy = y2 - y1, px = dw::diff(p_.x, o.x), py = dw::diff(p_.y, o.y);
    const dw::Num k = dw::scaled((px - x1) * dy - (py - y1) * dx, 1) / (dx * dx + dy * dy);
    *x = px - k * dy;
    *y = py + k * dx;
    return dw::ok(*x) && dw::ok(*y);
  }

 private:
  std::shared_ptr<const Circle> c1_, c2_;
  Point p_;
};

std::vector<RootIntersection> exact_line_circle(Point a, Point b, const Circle& c) {
  // Points a + t d with |a + t d - centre|^2 = r^2:  A t^2 + 2 B t + C = 0.
  const Rational ax(a.x), ay(a.y);
  const Rational dx = Rational(b.x) - ax, dy = Rational(b.y) - ay;
  const Rational ex = ax - c.cx(), ey = ay - c.cy();
  const Rational A = dx * dx + dy * dy;
  const Rational B = dx * ex + dy * ey;
  const Rational C = ex * ex + ey * ey - c.r2();
  const Rational disc = B * B - A * C;  // t = (-B +- sqrt(disc)) / A
  std::vector<RootIntersection> out;
  const int sd = sgn(disc);
  if (sd < 0) return out;
  const Rational t0 = -B / A;
  if (sd == 0) {
    out.push_back({RootPoint(ax + t0 * dx, ay + t0 * dy), 2});
    return out;
  }
  const Rational fx = dx / A, fy = dy / A;
  out.push_back({RootPoint(ax + t0 * dx, -fx, ay + t0 * dy, -fy, disc), 1});
  out.push_back({RootPoint(ax + t0 * dx, fx, ay + t0 * dy, fy, disc), 1});
  sort_xy(out);
  return out;
}

// Two different circles through the double point p meet there and at its mirror image q across
// their line of centres, which is p itself exactly when they are tangent there. One cross product
// decides (intervals, else rationals), instead of the general construction, whose discriminant is
// zero at every tangency and nearly zero near one, so that it needs GMP's square roots. Sets
// *tangent, and *q when not tangent. pre: the circles differ (then their centres do).
void mirror_crossing(const std::shared_ptr<const Circle>& k1, const std::shared_ptr<const Circle>& k2, Point p,
                     bool* tangent, RootPoint* q) {
  *tangent = false;
  if (!force_exact()) {
    const Interval dx = k2->cx_approx() - k1->cx_approx(), dy = k2->cy_approx() - k1->cy_approx();
    const Interval D = square(dx) + square(dy);
    const Interval cross = (Interval(p.x) - k1->cx_approx()) * dy - (Interval(p.y) - k1->cy_approx()) * dx;
    const std::optional<Sign> sD = D.sign(), sc = cross.sign();
    if (sD && *sD == Sign::Positive && sc && *sc != Sign::Zero) {
      const Interval k = Interval(2) * cross / D;
      *q = RootPoint::lazy(Interval(p.x) - k * dy, Interval(p.y) + k * dx, std::make_unique<const MirrorRecipe>(k1, k2, p));
      return;
    }
  }
  Rational qx, qy;
  *tangent = !exact_mirror(*k1, *k2, p, &qx, &qy);
  if (!*tangent) *q = RootPoint(std::move(qx), std::move(qy));
}

// Circles through three points that share one or two of them (consecutive arcs of a path, and
// the pieces of those arcs away from their joint, whose circles are nearly tangent there): their
// crossings without the general construction. False when no defining point is shared.
bool crossings_through_shared_points(const std::shared_ptr<const Circle>& c1, const std::shared_ptr<const Circle>& c2,
                                     CircleIntersection* out) {
  const Point* a = c1->through_points();
  const Point* b = c2->through_points();
  if (!a || !b) return false;
  Point shared[3];
  int n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j] && std::find(shared, shared + n, a[i]) == shared + n) shared[n++] = a[i];
  if (n == 0) return false;
  if (*c1 == *c2) {  // the same circle through other points
    out->same_circle = true;
    return true;
  }
  if (n >= 2) {  // two distinct common points of two different circles: both crossings, doubles
    out->points.push_back({RootPoint(shared[0]), 1});
    out->points.push_back({RootPoint(shared[1]), 1});
    sort_xy(out->points);
    return true;
  }
  bool tangent = false;
  RootPoint q;
  mirror_crossing(c1, c2, shared[0], &tangent, &q);
  out->points.push_back({RootPoint(shared[0]), tangent ? 2 : 1});
  if (!tangent) {
    out->points.push_back({std::move(q), 1});
    sort_xy(out->points);
  }
  return true;
}

CircleIntersection exact_circles(const Circle& c1, const Circle& c2) {
  CircleIntersection out;
  CircleCrossings k;
  if (!circle_crossings(c1, c2, &k)) {
    out.same_circle = c1.r2() == c2.r2();
    return out;
  }
  const int sk = sgn(k.k);
  if (sk < 0) return out;
  if (sk == 0) {
    out.points.push_back({RootPoint(k.bx, k.by), 2});
    return out;
  }
  out.points.reserve(2);
  out.points.push_back({RootPoint(k.bx, -k.dy, k.by, k.dx, k.k), 1});
  out.points.push_back({RootPoint(k.bx, k.dy, k.by, -k.dx, k.k), 1});
  sort_xy(out.points);
  return out;
}

// ==== 3. The point of a line at a given x ========================================================

// The point of line ab at the x of p: y = a.y + (x - a.x) m, m = (b.y - a.y) / (b.x - a.x); for
// x = ax + bx sqrt(c), y = (a.y + (ax - a.x) m) + bx m sqrt(c).
class LineAtXRecipe final : public RootPoint::Recipe {
 public:
  LineAtXRecipe(Point a, Point b, RootPoint p) : a_(a), b_(b), p_(std::move(p)) { holds_parts_ = true; }
  RootPoint::Exact compute() const override {
    const RootPoint::Exact e = p_.exact();
    const Rational m = (Rational(b_.y) - Rational(a_.y)) / (Rational(b_.x) - Rational(a_.x));
    return {e.ax, e.bx, Rational(a_.y) + (e.ax - Rational(a_.x)) * m, e.bx * m, e.c};
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {
    dw::Num py;
    if (!p_.double_word(o, x, &py)) return false;
    *y = dw::line_at_x(a_.x, a_.y, b_.x, b_.y, o.x, o.y, *x);
    return dw::ok(*y);
  }

 private:
  Point a_, b_;
  RootPoint p_;
};

// ==== 4. The intersection of x-monotone pieces ===================================================

// Common part of two pieces of one support: [max(left), min(right)] in xy order.
XIntersection overlap_of(const XCurve& c1, const XCurve& c2) {
  XIntersection out;
  const RootPoint& lo = compare_xy(c1.left(), c2.left()) == Comparison::Smaller ? c2.left() : c1.left();
  const RootPoint& hi = compare_xy(c1.right(), c2.right()) == Comparison::Smaller ? c1.right() : c2.right();
  const Comparison c = compare_xy(lo, hi);
  if (c == Comparison::Larger) return out;
  if (c == Comparison::Equal) {
    out.points.push_back({lo, 1});
    return out;
  }
  out.overlap = true;
  out.overlap_left = lo;
  out.overlap_right = hi;
  return out;
}

// Cheap identity of two points (no arithmetic): the same double coordinates or the same shared
// exact representation. False does not mean different.
bool same_point(const RootPoint& p, const RootPoint& q) {
  if (p.is_double() && q.is_double()) return p.to_point() == q.to_point();
  return p.shares_exact(q);
}

// An end the two curves visibly share, if any.
const RootPoint* shared_end(const XCurve& c1, const XCurve& c2) {
  for (const RootPoint* p : {&c1.left(), &c1.right()})
    for (const RootPoint* q : {&c2.left(), &c2.right()})
      if (same_point(*p, *q)) return p;
  return nullptr;
}

// The extreme points of one circle shared by pieces on its two halves (they are piece ends).
XIntersection halves_meet(const XCurve& c1, const XCurve& c2) {
  XIntersection out;
  for (const RootPoint* p : {&c1.left(), &c1.right()}) {
    if (equal(*p, c2.left()) || equal(*p, c2.right())) out.points.push_back({*p, 1});
  }
  return out;
}

// q lies on the support of c: is it on the piece? (xy range; for arcs also the half.)
bool on_piece(const RootPoint& q, const XCurve& c) {
  if (compare_xy(q, c.left()) == Comparison::Smaller || compare_xy(q, c.right()) == Comparison::Larger) return false;
  if (c.is_segment()) return true;
  const Comparison h = compare_y_to_centre(q, c.circle());
  return h == Comparison::Equal || (h == Comparison::Larger) == c.is_upper();
}

// Whether p was made as a crossing of the supports of c1 and c2 (a circle and a line, or two
// circles), by the lazy constructions above.
bool made_by(const RootPoint& p, const XCurve& c1, const XCurve& c2) {
  if (c1.is_arc() && c2.is_arc()) {
    if (const auto* r = dynamic_cast<const CircleCircleRecipe*>(p.recipe())) return r->of(&c1.circle(), &c2.circle());
    const auto* m = dynamic_cast<const MirrorRecipe*>(p.recipe());
    return m && m->of(&c1.circle(), &c2.circle());
  }
  const XCurve& s = c1.is_segment() ? c1 : c2;
  const XCurve& a = c1.is_segment() ? c2 : c1;
  const auto* r = dynamic_cast<const LineCircleRecipe*>(p.recipe());
  return r && r->of(s.line_a(), s.line_b(), &a.circle());
}

// Whether the double point q lies on the support of c (its line, or its whole circle), exactly
// (the enclosures first: most points are visibly off).
bool double_on_support(Point q, const XCurve& c) {
  if (c.is_segment()) return orientation(c.line_a(), c.line_b(), q) == Collinear;
  const Circle& k = c.circle();
  const Interval d = square(Interval(q.x) - k.cx_approx()) + square(Interval(q.y) - k.cy_approx()) - k.r2_approx();
  if (const std::optional<Sign> s = d.sign(); s && *s != Sign::Zero) return false;
  const Rational dx = Rational(q.x) - k.cx(), dy = Rational(q.y) - k.cy();
  return dx * dx + dy * dy == k.r2();
}

// Of the (at most two) points, the only one whose enclosure meets e's, if just one does. When e is
// known to be one of them exactly, that one is e.
RootIntersection* only_one_meeting(std::vector<RootIntersection>& pts, const RootPoint& e) {
  RootIntersection* found = nullptr;
  for (RootIntersection& r : pts) {
    if (!r.point.enclosure_meets(e)) continue;
    if (found) return nullptr;
    found = &r;
  }
  return found;
}

void filter_on_both(std::vector<RootIntersection>& pts, const XCurve& c1, const XCurve& c2, const RootPoint* common) {
  // A visibly shared end is one of the points.
  if (common) {
    if (RootIntersection* r = only_one_meeting(pts, *common)) r->point = *common;
  }
  // So is a piece end that an earlier intersection of other pieces of the same two supports made
  // (a strand of a circle's other half, or of the next piece of an arc, starts or ends there).
  // Taking it (the same representation) spares the exact comparisons of two copies of one point.
  for (const RootPoint* e : {&c1.left(), &c1.right(), &c2.left(), &c2.right()}) {
    if (e->is_double()) continue;
    RootIntersection* r = only_one_meeting(pts, *e);
    if (r && !r->point.shares_exact(*e) && made_by(*e, c1, c2)) r->point = *e;
  }
  // And a double end of one piece that lies exactly on the other's support: a corner of a path
  // where the next side's support passes, met by a piece of that side that does not end there.
  for (const auto& [e, other] : {std::pair{&c1.left(), &c2}, std::pair{&c1.right(), &c2}, std::pair{&c2.left(), &c1},
                                 std::pair{&c2.right(), &c1}}) {
    if (!e->is_double()) continue;
    RootIntersection* r = only_one_meeting(pts, *e);
    if (r && !same_point(r->point, *e) && double_on_support(e->to_point(), *other)) r->point = *e;
  }
  // Filtered in place: no allocation.
  std::size_t kept = 0;
  for (RootIntersection& r : pts) {
    const bool is_common = common && same_point(r.point, *common);  // an end of both: on both
    if (is_common || (on_piece(r.point, c1) && on_piece(r.point, c2))) {
      if (&pts[kept] != &r) pts[kept] = std::move(r);
      ++kept;
    }
  }
  pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(kept), pts.end());
}

// The same, handed over to out (whose points are empty).
void keep_on_both(std::vector<RootIntersection>& pts, const XCurve& c1, const XCurve& c2, const RootPoint* common,
                  XIntersection* out) {
  filter_on_both(pts, c1, c2, common);
  out->points = std::move(pts);
}

// The candidates that may lie on both pieces, as points appended to out->points (its storage
// reused), then filtered as filter_on_both does. A candidate whose enclosure shows it off a piece,
// and meets the enclosure of none of the pieces' ends, is dropped before a point is made for it
// (no recipe, no reference counts): it could not have been taken for one of those ends
// (filter_on_both), so the result is the same point for point.
// Returns whether every point made is surely inside both pieces by its enclosure: strictly between
// the x-ranges of each piece's ends and, on an arc, strictly on its half of the circle. Such a
// point is on both pieces (it lies on both supports) and meets the enclosure of none of their ends,
// so filter_on_both would keep every one of them unchanged.
template <class MakeRecipe>
bool keep_candidates(const Candidates& k, const XCurve& c1, const XCurve& c2, const RootPoint* common,
                     XIntersection* out, MakeRecipe make_recipe) {
  const auto meets = [](const Interval& x, const Interval& y, const RootPoint& e) {
    const Interval &ex = e.x_approx(), &ey = e.y_approx();
    return !(x.hi() < ex.lo() || ex.hi() < x.lo() || y.hi() < ey.lo() || ey.hi() < y.lo());
  };
  // Surely before e in xy order: left of it, or (a vertical segment's points) at its x and below.
  const auto before = [](const Interval& x, const Interval& y, const RootPoint& e) {
    const Interval &ex = e.x_approx(), &ey = e.y_approx();
    return x.hi() < ex.lo() || (x.is_point() && ex.is_point() && x.lo() == ex.lo() && y.hi() < ey.lo());
  };
  const auto after = [](const Interval& x, const Interval& y, const RootPoint& e) {
    const Interval &ex = e.x_approx(), &ey = e.y_approx();
    return x.lo() > ex.hi() || (x.is_point() && ex.is_point() && x.lo() == ex.lo() && y.lo() > ey.hi());
  };
  const auto surely_off = [&](const Interval& x, const Interval& y, const XCurve& c) {
    if (before(x, y, c.left()) || after(x, y, c.right())) return true;
    if (c.is_segment()) return false;
    const Interval& cy = c.circle().cy_approx();
    return c.is_upper() ? y.hi() < cy.lo() : y.lo() > cy.hi();  // on the circle's other half
  };
  const auto surely_inside = [](const Interval& x, const Interval& y, const XCurve& c) {
    if (!(x.lo() > c.left().x_approx().hi() && x.hi() < c.right().x_approx().lo())) return false;
    if (c.is_segment()) return true;
    const Interval& cy = c.circle().cy_approx();
    return c.is_upper() ? y.lo() > cy.hi() : y.hi() < cy.lo();
  };
  std::vector<RootIntersection>& pts = out->points;
  bool all_inside = true;
  for (int i = 0; i < k.n; ++i) {
    const Interval &x = k.x[i], &y = k.y[i];
    if ((surely_off(x, y, c1) || surely_off(x, y, c2)) && !(common && meets(x, y, *common)) &&
        !meets(x, y, c1.left()) && !meets(x, y, c1.right()) && !meets(x, y, c2.left()) && !meets(x, y, c2.right()))
      continue;
    all_inside = all_inside && surely_inside(x, y, c1) && surely_inside(x, y, c2);
    pts.push_back({RootPoint::lazy(x, y, make_recipe(k.sign[i])), 1});
  }
  return all_inside;
}

// Two arcs of different circles without a visibly shared double end, or a segment and an arc: the
// crossings of their supports that lie on both pieces, into out->points (empty, its storage
// reused). False when the supports' intervals cannot decide (the general construction runs then).
bool curve_crossings(const XCurve& c1, const XCurve& c2, const RootPoint* common, XIntersection* out) {
  if (force_exact()) return false;
  Candidates k;
  bool inside;  // every point surely inside both pieces: filter_on_both would change nothing
  if (c1.is_arc() && c2.is_arc()) {
    if (!circle_candidates(c1.circle(), c2.circle(), &k)) return false;
    inside = keep_candidates(k, c1, c2, common, out, [&](int sign) {
      return std::make_unique<const CircleCircleRecipe>(c1.circle_ptr(), c2.circle_ptr(), sign);
    });
    sort_xy(out->points);
  } else {
    const XCurve& s = c1.is_segment() ? c1 : c2;
    const XCurve& a = c1.is_segment() ? c2 : c1;
    if (!line_circle_candidates(s.line_a(), s.line_b(), a.circle(), &k)) return false;
    inside = keep_candidates(k, c1, c2, common, out, [&](int sign) {
      return std::make_unique<const LineCircleRecipe>(s.line_a(), s.line_b(), a.circle_ptr(), sign);
    });
  }
  if (!inside) {
    filter_on_both(out->points, c1, c2, common);
  } else {
#ifndef NDEBUG
    // The claim behind skipping it: filter_on_both keeps every point, unreplaced.
    std::vector<RootIntersection> check = out->points;
    filter_on_both(check, c1, c2, common);
    assert(check.size() == out->points.size());
    for (std::size_t i = 0; i < check.size(); ++i) assert(check[i].point.shares_exact(out->points[i].point));
#endif
  }
  return true;
}

// Two segment pieces, common an end they visibly share (if any), out->points empty: the common
// point or the overlap of their input segments (line_a() - line_b()), as intersect_input_segments
// defines it. Returns true when out->points holds a crossing of the input segments, which may lie
// off the pieces themselves; false when out holds the pieces' own overlap or shared end, or nothing.
bool input_segments_meet(const XCurve& c1, const XCurve& c2, const RootPoint* common, XIntersection* out) {
  // The points defining each line against the other line, exactly (the filter nearly always
  // decides): both on it -> one line (overlap); both strictly on one side -> the segment through
  // them, and so the piece, misses the other line: no common point, and no lazy point built.
  const auto [a1, b1] = c1.line_points();
  const auto [a2, b2] = c2.line_points();
  const Orientation o1 = orientation(a1, b1, a2);
  const Orientation o2 = orientation(a1, b1, b2);
  if (o1 == Collinear && o2 == Collinear) {
    *out = overlap_of(c1, c2);
    return false;
  }
  if (common) {
    out->points.push_back({*common, 1});
    return false;
  }
  if (o1 == o2) return false;
  if (orientation(a2, b2, a1) == orientation(a2, b2, b1)) return false;
  // The four orientations put the crossing on both input segments.
  RootPoint p;
  if (!intersect_lines_of(a1, b1, a2, b2, &c1, &c2, &p)) return false;
  out->points.push_back({std::move(p), 1});
  return true;
}

// Two arcs of different circles that share the double end common (consecutive arcs of a path):
// their circles meet there and at its mirror image, the same point at a G1 joint (mirror_crossing).
// out->points empty.
void arcs_meeting_at_end(const XCurve& c1, const XCurve& c2, const RootPoint& common, XIntersection* out) {
  const Point p = common.to_point();
  RootPoint q;
  bool tangent = false;
  mirror_crossing(c1.circle_ptr(), c2.circle_ptr(), p, &tangent, &q);
  if (tangent) {
    out->points.push_back({common, 2});
    return;
  }
  const bool q_on_both = on_piece(q, c1) && on_piece(q, c2);
  if (q_on_both && compare_xy(q, common) == Comparison::Smaller) out->points.push_back({q, 1});
  out->points.push_back({common, 1});
  if (q_on_both && compare_xy(q, common) == Comparison::Larger) out->points.push_back({std::move(q), 1});
}

// A segment and an arc, or two arcs of different circles, where the candidates could not decide
// (curve_crossings): the general construction of their supports, and the points on both pieces.
void general_crossings(const XCurve& c1, const XCurve& c2, const RootPoint* common, XIntersection* out) {
  if (c1.is_arc() && c2.is_arc()) {
    CircleIntersection ci = intersect(c1.circle_ptr(), c2.circle_ptr());
    keep_on_both(ci.points, c1, c2, common, out);
    return;
  }
  const XCurve& s = c1.is_segment() ? c1 : c2;
  const XCurve& a = c1.is_segment() ? c2 : c1;
  std::vector<RootIntersection> pts = intersect_line(s.line_a(), s.line_b(), a.circle_ptr());
  keep_on_both(pts, c1, c2, common, out);
}

// ==== 5. The cutting of arcs into x-monotone pieces ==============================================

// Position of a point of the circle along the counterclockwise turn that starts at the rightmost
// point R: R (0), the open upper half (1, x decreasing), the leftmost point L (2), the open lower
// half (3, x increasing). Exact: the point has double coordinates and lies on the circle.
struct CirclePos {
  int quarter;  // 0..3 as above
  double x;     // order within the open halves
};

CirclePos circle_pos(const Circle& c, Point p) {
  const Comparison sy = compare_y_to_centre(p, c);
  if (sy == Comparison::Larger) return {1, p.x};
  if (sy == Comparison::Smaller) return {3, p.x};
  return {compare_x_to_centre(p, c) == Comparison::Larger ? 0 : 2, p.x};
}

// Strictly before, along the counterclockwise turn from R.
bool pos_less(const CirclePos& a, const CirclePos& b) {
  if (a.quarter != b.quarter) return a.quarter < b.quarter;
  if (a.quarter == 1) return a.x > b.x;
  if (a.quarter == 3) return a.x < b.x;
  return false;
}

// Pieces of the counterclockwise arc from s to t (s != t), in order from s.
std::vector<XCurve> ccw_pieces(const std::shared_ptr<const Circle>& circle, Point s, Point t) {
  const Circle& c = *circle;
  const CirclePos ps = circle_pos(c, s), pt = circle_pos(c, t);
  std::vector<XCurve> out;
  RootPoint cur = s;
  CirclePos pc = ps;
  const CirclePos pos_l{2, 0};
  for (int guard = 0; guard < 4; ++guard) {
    const bool on_upper = pc.quarter < 2;  // moving left along the upper half towards L
    // Does t come before (or at) the next extreme point?
    bool ends_here;
    if (on_upper) {
      ends_here = pos_less(pc, pt) && !pos_less(pos_l, pt);
    } else {
      ends_here = pos_less(pc, pt) || pt.quarter == 0;  // towards R (position 4 = 0)
    }
    RootPoint next = ends_here ? RootPoint(t) : (on_upper ? c.leftmost() : c.rightmost());
    if (on_upper) {
      out.push_back(XCurve::arc(circle, true, next, cur, /*directed_right=*/false));
    } else {
      out.push_back(XCurve::arc(circle, false, cur, next, /*directed_right=*/true));
    }
    if (ends_here) return out;
    cur = std::move(next);
    pc = on_upper ? pos_l : CirclePos{0, 0};
  }
  assert(false && "an arc has at most three x-monotone pieces");
  return out;
}

}  // namespace

// ==== The constructions (constructions.hpp) ======================================================

SegmentIntersection intersect(const Segment& s, const Segment& t) {
  assert(!s.is_degenerate() && !t.is_degenerate());
  const Sign o1 = orientation(s.source, s.target, t.source);
  const Sign o2 = orientation(s.source, s.target, t.target);
  SegmentIntersection out;
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    // Collinear: the overlap of the two xy-ranges.
    const Point s_lo = xy_less(s.source, s.target) ? s.source : s.target;
    const Point s_hi = xy_less(s.source, s.target) ? s.target : s.source;
    const Point t_lo = xy_less(t.source, t.target) ? t.source : t.target;
    const Point t_hi = xy_less(t.source, t.target) ? t.target : t.source;
    const Point lo = xy_less(s_lo, t_lo) ? t_lo : s_lo;
    const Point hi = xy_less(s_hi, t_hi) ? s_hi : t_hi;
    if (xy_less(hi, lo)) return out;
    out.first = lo;
    if (lo == hi) {
      out.kind = SegmentIntersection::Kind::Point;
    } else {
      out.kind = SegmentIntersection::Kind::Overlap;
      out.second = hi;
    }
    return out;
  }
  if (to_int(o1) * to_int(o2) > 0) return out;
  const Sign o3 = orientation(t.source, t.target, s.source);
  const Sign o4 = orientation(t.source, t.target, s.target);
  if (to_int(o3) * to_int(o4) > 0) return out;
  out.kind = SegmentIntersection::Kind::Point;
  if (o1 == Sign::Zero) { out.first = t.source; return out; }
  if (o2 == Sign::Zero) { out.first = t.target; return out; }
  if (o3 == Sign::Zero) { out.first = s.source; return out; }
  if (o4 == Sign::Zero) { out.first = s.target; return out; }
  // Proper crossing.
  const bool ok = intersect_lines(s.source, s.target, t.source, t.target, &out.first);
  assert(ok);
  (void)ok;
  return out;
}

std::vector<RootIntersection> intersect_line(Point a, Point b, const std::shared_ptr<const Circle>& c) {
  assert(a != b);
  Candidates k;
  if (!force_exact() && line_circle_candidates(a, b, *c, &k)) {
    std::vector<RootIntersection> out;
    if (k.n == 0) return out;
    out.reserve(2);  // one allocation, not two
    for (int i = 0; i < 2; ++i)
      out.push_back({RootPoint::lazy(k.x[i], k.y[i], std::make_unique<const LineCircleRecipe>(a, b, c, k.sign[i])), 1});
    return out;
  }
  return exact_line_circle(a, b, *c);
}

std::vector<RootIntersection> intersect_line(Point a, Point b, const Circle& c) {
  return intersect_line(a, b, std::make_shared<const Circle>(c));
}

std::vector<RootIntersection> intersect(const Segment& s, const Circle& c) {
  assert(!s.is_degenerate());
  std::vector<RootIntersection> all = intersect_line(s.source, s.target, c);
  const RootPoint lo = xy_less(s.source, s.target) ? s.source : s.target;
  const RootPoint hi = xy_less(s.source, s.target) ? s.target : s.source;
  std::vector<RootIntersection> out;
  for (RootIntersection& r : all) {
    if (compare_xy(r.point, lo) != Comparison::Smaller && compare_xy(r.point, hi) != Comparison::Larger)
      out.push_back(std::move(r));
  }
  return out;
}

CircleIntersection intersect(const std::shared_ptr<const Circle>& c1, const std::shared_ptr<const Circle>& c2) {
  Candidates k;
  if (!force_exact() && circle_candidates(*c1, *c2, &k)) {
    CircleIntersection out;
    if (k.n == 0) return out;
    out.points.reserve(2);  // one allocation, not two
    for (int i = 0; i < 2; ++i)
      out.points.push_back({RootPoint::lazy(k.x[i], k.y[i], std::make_unique<const CircleCircleRecipe>(c1, c2, k.sign[i])), 1});
    sort_xy(out.points);
    return out;
  }
  if (!force_exact()) {  // (forced: the general construction, which tests compare this with)
    CircleIntersection out;
    if (crossings_through_shared_points(c1, c2, &out)) return out;
  }
  return exact_circles(*c1, *c2);
}

CircleIntersection intersect(const Circle& c1, const Circle& c2) {
  return intersect(std::make_shared<const Circle>(c1), std::make_shared<const Circle>(c2));
}

bool intersect_lines(Point a, Point b, Point c, Point d, RootPoint* out) {
  return intersect_lines_of(a, b, c, d, nullptr, nullptr, out);
}

RootPoint point_on_line_at_x(Point a, Point b, const RootPoint& p) {
  assert(a.x != b.x);
  if (p.is_double()) {
    const Point q = p.to_point();
    if (q.x == a.x) return RootPoint(Point{a.x, a.y});
    if (q.x == b.x) return RootPoint(Point{b.x, b.y});
  }
  const Interval m = (Interval(b.y) - Interval(a.y)) / (Interval(b.x) - Interval(a.x));
  const Interval y = Interval(a.y) + (p.x_approx() - Interval(a.x)) * m;
  return RootPoint::lazy(p.x_approx(), y, std::make_unique<const LineAtXRecipe>(a, b, p));
}

std::optional<RootPoint> point_on_circle_at_x(const Circle& c, bool upper, const RootPoint& p) {
  if (!p.is_rational()) return std::nullopt;
  const Rational x = p.exact().ax;
  const Rational dx = x - c.cx();
  const Rational h2 = c.r2() - dx * dx;
  if (sgn(h2) < 0) return std::nullopt;
  return RootPoint(x, Rational(0), c.cy(), Rational(upper ? 1 : -1), h2);
}

// ==== The curve operations (curve_ops.hpp) =======================================================

std::vector<XCurve> make_x_monotone(const CircularArc& a) {
  assert(a.source != a.target);
  auto circle = std::make_shared<const Circle>(a.circle);
  if (a.counterclockwise) return ccw_pieces(circle, a.source, a.target);
  std::vector<XCurve> pieces = ccw_pieces(circle, a.target, a.source);
  std::reverse(pieces.begin(), pieces.end());
  for (XCurve& p : pieces) p = p.reversed();
  return pieces;
}

std::vector<XCurve> make_x_monotone_circle(const Circle& c) {
  auto circle = std::make_shared<const Circle>(c);
  // One point for each extreme, shared by both halves: comparing them then needs no arithmetic.
  const RootPoint left = c.leftmost(), right = c.rightmost();
  return {XCurve::arc(circle, false, left, right, true), XCurve::arc(circle, true, left, right, false)};
}

XCurve x_monotone_segment(const Segment& s) {
  assert(!s.is_degenerate());
  const bool forward = xy_less(s.source, s.target);
  const Point a = forward ? s.source : s.target, b = forward ? s.target : s.source;
  return XCurve::whole_segment(a, b, forward);
}

std::vector<XCurve> make_x_monotone(const Segment& s) { return {x_monotone_segment(s)}; }

void intersect(const XCurve& c1, const XCurve& c2, XIntersection* out) {
  out->points.clear();  // (its storage stays: no allocation)
  out->overlap = false;
  if (c1.is_segment() && c2.is_segment()) {
    if (y_ranges_apart(c1, c2)) return;
    // A crossing of the input segments counts where it lies on both pieces.
    if (input_segments_meet(c1, c2, shared_end(c1, c2), out) &&
        !(on_piece(out->points[0].point, c1) && on_piece(out->points[0].point, c2)))
      out->points.clear();
    return;
  }
  // Curves that share an end meet there; report that very point (not a computed copy of it, which
  // would need exact arithmetic to be recognised).
  const RootPoint* common = shared_end(c1, c2);
  if (c1.is_arc() && c2.is_arc()) {
    if (c1.circle_ptr() == c2.circle_ptr() || c1.circle() == c2.circle()) {
      *out = c1.is_upper() == c2.is_upper() ? overlap_of(c1, c2) : halves_meet(c1, c2);
      return;
    }
    if (common && common->is_double()) {
      arcs_meeting_at_end(c1, c2, *common, out);
      return;
    }
  }
  // A segment and an arc, or two arcs of different circles (the common cases): the candidates,
  // else the general construction.
  if (curve_crossings(c1, c2, common, out)) return;
  general_crossings(c1, c2, common, out);
}

void detail::intersect_input_segments_meeting_in_y(const XCurve& c1, const XCurve& c2, XIntersection* out) {
  assert(c1.is_segment() && c2.is_segment());
  input_segments_meet(c1, c2, shared_end(c1, c2), out);
}

bool same_support(const XCurve& c1, const XCurve& c2) {
  if (c1.is_arc() != c2.is_arc()) return false;
  if (c1.is_arc()) return same_circle_half(c1.circle(), c1.is_upper(), c2.circle(), c2.is_upper());
  const auto [a1, b1] = c1.line_points();
  const auto [a2, b2] = c2.line_points();
  return orientation(a1, b1, a2) == Collinear && orientation(a1, b1, b2) == Collinear;
}

bool same_circle_half(const Circle& c1, bool upper1, const Circle& c2, bool upper2) {
  return upper1 == upper2 && (&c1 == &c2 || c1 == c2);
}

}  // namespace arcsweep
