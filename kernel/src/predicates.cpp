// Filtered exact predicates. Each predicate is written twice: once over certified intervals
// (or with Shewchuk's static error bound), once over GMP rationals / one-root numbers. The
// interval stage decides almost always; the exact stage runs on ties and near-ties.
#include <arcsweep/kernel/predicates.hpp>

#include <cassert>
#include <cmath>
#include <optional>

#include <arcsweep/kernel/one_root.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "ball.hpp"
#include <arcsweep/kernel/cross_bound.hpp>
#include "dyadic.hpp"
#include "tighter.hpp"

namespace arcsweep {
namespace {

// Numbers of the form a + b*sqrt(c) for the fixed root c of one point: the field Q(sqrt(c)).
struct Q2 {
  Rational a, b;
};
Q2 operator+(const Q2& x, const Q2& y) { return {x.a + y.a, x.b + y.b}; }
Q2 operator-(const Q2& x, const Q2& y) { return {x.a - y.a, x.b - y.b}; }
Q2 operator-(const Q2& x) { return {-x.a, -x.b}; }
Q2 mul(const Q2& x, const Q2& y, const Rational& c) { return {x.a * y.a + x.b * y.b * c, x.a * y.b + x.b * y.a}; }
Sign sign(const Q2& x, const Rational& c) { return sign_one_root(x.a, x.b, c); }

// Records one evaluation; returns true when the floating-point stage may be used.
bool count_call(Predicate p) {
  ++filter_stats(p).calls;
  return !force_exact();
}
void count_exact(Predicate p) { ++filter_stats(p).exact; }

// The second filter stage, out of line (the first stage stays small), before an exact stage: the
// enclosures of lazy points narrowed by their recipes' tighter bounds (RootPoint::tightened), on
// which the first filter runs again. Points a few units in the last place from a vertex (a
// crossing next to it) are told apart there, without GMP.
// The second stage is skipped for a lazy point whose exact value is already known: it has been
// through an exact stage, so it is degenerate (equal to another point, on another curve), where no
// bound can decide, and its exact comparisons are cheap now. (Without this skip, inputs with many
// degenerate points, such as segments on a grid, paid for the bounds before each exact stage.)
bool known_exactly(const RootPoint& p) { return !p.is_double() && p.has_exact(); }

struct Enclosure {
  Interval x, y;
  bool narrower = false;  // than the point's own enclosure
};
Enclosure tightened(const RootPoint& p) {
  Enclosure e{p.x_approx(), p.y_approx()};
  Interval x, y;
  if (p.tightened(&x, &y)) e = Enclosure{x, y, true};
  return e;
}

// One coordinate of p and q by their long double bounds (RootPoint::tight_box), which decide points
// less than one double ulp apart (no pair of double intervals can), or a wide enclosure against a
// narrow one. A point without such bounds takes its own enclosure (also bounds), if the other has them.
std::optional<Comparison> compare_coordinate_tighter(const RootPoint& p, const RootPoint& q, bool x) {
  RootPoint::TightBox a, b;
  const bool pa = p.tight_box(&a), qb = q.tight_box(&b);
  if (!pa && !qb) return std::nullopt;
  const auto own = [](const RootPoint& r) {
    return RootPoint::TightBox{r.x_approx().lo(), r.x_approx().hi(), r.y_approx().lo(), r.y_approx().hi()};
  };
  if (!pa) a = own(p);
  if (!qb) b = own(q);
  const long double a0 = x ? a.x0 : a.y0, a1 = x ? a.x1 : a.y1, b0 = x ? b.x0 : b.y0, b1 = x ? b.x1 : b.y1;
  if (a1 < b0) return Comparison::Smaller;
  if (a0 > b1) return Comparison::Larger;
  return std::nullopt;
}

Comparison cmp_of(Sign s) { return to_comparison(s); }

// ---- directions of curves at a point -------------------------------------------------------------
// The tangent direction of an x-monotone curve leaving p to the right (or to the left, mirrored in
// x so that both cases compare the same way): its x component is >= 0.

// In Interval, or (the stage before it, when an arc is among two curves) in balls (ball.hpp): the
// formula once on midpoints, less work than intervals.
template <class T>
struct DirApprox {
  T dx, dy;
};
struct DirExact {
  Q2 dx, dy;
};

// Signed curvature class: +1 lower arc (bends up), -1 upper arc (bends down), 0 segment.
int bend(const XCurve& c) { return c.is_segment() ? 0 : (c.is_upper() ? -1 : 1); }

template <class T>
DirApprox<T> direction_approx(const XCurve& c, const RootPoint& p, bool right) {
  using detail::lift;
  if (c.is_segment()) {
    const XCurve::LinePoints l = c.line_points();
    const T dx = lift<T>(l.b.x) - lift<T>(l.a.x);
    const T dy = lift<T>(l.b.y) - lift<T>(l.a.y);
    return right ? DirApprox<T>{dx, dy} : DirApprox<T>{dx, -dy};
  }
  const T ux = lift<T>(p.x_approx()) - lift<T>(c.circle().cx_approx());  // p - centre
  const T uy = lift<T>(p.y_approx()) - lift<T>(c.circle().cy_approx());
  // Right-going tangent: upper (uy, -ux), lower (-uy, ux). Left-going, mirrored in x: upper
  // (uy, ux), lower (-uy, -ux).
  if (right) return c.is_upper() ? DirApprox<T>{uy, -ux} : DirApprox<T>{-uy, ux};
  return c.is_upper() ? DirApprox<T>{uy, ux} : DirApprox<T>{-uy, -ux};
}

DirExact direction_exact(const XCurve& c, const RootPoint::Exact& p, bool right) {
  if (c.is_segment()) {
    const XCurve::LinePoints l = c.line_points();
    const Rational dx = Rational(l.b.x) - Rational(l.a.x);
    const Rational dy = Rational(l.b.y) - Rational(l.a.y);
    return right ? DirExact{{dx, 0}, {dy, 0}} : DirExact{{dx, 0}, {-dy, 0}};
  }
  const Q2 ux{p.ax - c.circle().cx(), p.bx};
  const Q2 uy{p.ay - c.circle().cy(), p.by};
  if (right) return c.is_upper() ? DirExact{uy, -ux} : DirExact{-uy, ux};
  return c.is_upper() ? DirExact{uy, ux} : DirExact{-uy, -ux};
}

// The sign of (b1 - a1) x (b2 - a2), exactly. On integers: the eight coordinates are integers
// times one power of two (dyadic.hpp), which the sign of this determinant of degree two ignores;
// in 128 bits when they are small (grid points), else on GMP integers. No rationals, no gcd.
[[gnu::noinline]] Sign cross_sign_exact(Point a1, Point b1, Point a2, Point b2) {
  const double in[8] = {a1.x, a1.y, b1.x, b1.y, a2.x, a2.y, b2.x, b2.y};
  return dyadic::with_integers(in, 8, [](const auto* m, long, auto zero) {
    using Z = decltype(zero);  // in 128 bits each product is below 2^64
    const Z d = (Z(m[2]) - m[0]) * (Z(m[7]) - m[5]) - (Z(m[3]) - m[1]) * (Z(m[6]) - m[4]);
    return d > 0 ? Sign::Positive : (d < 0 ? Sign::Negative : Sign::Zero);
  });
}

// The sign of (b1 - a1) x (b2 - a2) when the rounded determinant is farther from zero than its
// proven error bound (kCrossBound, cross_bound.hpp); nullopt otherwise.
std::optional<Sign> cross_sign_filter(Point a1, Point b1, Point a2, Point b2) {
  const detail::CrossBound c = detail::cross_bound(a1, b1, a2, b2);
  return detail::certain_sign(c.t1, c.t2, c.d, detail::kCrossBound<double>);
}

// ---- order of two curves next to a common point: one function per filter stage ----------------------
// order_near runs them in turn; each answers Smaller when c1 is below c2 next to p (right of it, or
// left of it mirrored in x), or nullopt when it cannot tell:
//   1. order_near_static: two segments, the cross product of their directions (differences of
//      doubles) with its static bound;
//   2. order_near_ball: the directions in balls (the formula once, on midpoints);
//   3. order_near_interval: the directions in intervals, and the rule of opposite vertical directions;
//   4. order_near_exact: the exact stage (integers for two segments, Q(sqrt(c)) otherwise), which
//      always answers.

Comparison below_if_positive(Sign cross) { return cross == Sign::Positive ? Comparison::Smaller : Comparison::Larger; }

std::optional<Comparison> order_near_static(const XCurve& c1, const XCurve& c2, bool right) {
  if (!c1.is_segment() || !c2.is_segment()) return std::nullopt;
  const XCurve::LinePoints l1 = c1.line_points(), l2 = c2.line_points();
  if (const std::optional<Sign> s = cross_sign_filter(l1.a, l1.b, l2.a, l2.b)) return below_if_positive(right ? *s : -*s);
  return std::nullopt;
}

std::optional<Comparison> order_near_ball(const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right) {
  const auto b1 = direction_approx<detail::Ball>(c1, p, right), b2 = direction_approx<detail::Ball>(c2, p, right);
  const detail::Ball cross = b1.dx * b2.dy - b1.dy * b2.dx;  // (NaN decides nothing)
  if (detail::surely_positive(cross)) return Comparison::Smaller;
  if (detail::surely_negative(cross)) return Comparison::Larger;
  return std::nullopt;
}

std::optional<Comparison> order_near_interval(const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right) {
  const auto d1 = direction_approx<Interval>(c1, p, right), d2 = direction_approx<Interval>(c2, p, right);
  const std::optional<Sign> cross = (d1.dx * d2.dy - d1.dy * d2.dx).sign();
  if (cross && *cross != Sign::Zero) return below_if_positive(*cross);  // (a tie: decided exactly)
  // Both directions have x components >= 0, so when one certainly goes up and the other down, the
  // one going up is above (the exact stage agrees: a negative cross product, or opposite vertical
  // tangents). The two halves of a circle leaving its leftmost point do.
  const std::optional<Sign> s1 = d1.dy.sign(), s2 = d2.dy.sign();
  if (s1 && s2 && *s1 != Sign::Zero && *s2 != Sign::Zero && *s1 != *s2)
    return *s1 == Sign::Positive ? Comparison::Larger : Comparison::Smaller;
  return std::nullopt;
}

Comparison order_near_exact(const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right) {
  if (c1.is_segment() && c2.is_segment()) {
    // Two segments: their directions are differences of doubles, so p's exact value is not
    // needed. Going left mirrors both in x, which flips the sign. Parallel segments leaving p the
    // same way overlap (verticals never get here: compare_y_right_of orders them first).
    const Sign s = cross_sign_exact(c1.line_a(), c1.line_b(), c2.line_a(), c2.line_b());
    const Sign cr = right ? s : -s;
    if (cr == Sign::Zero) return Comparison::Equal;
    return below_if_positive(cr);
  }
  const RootPoint::Exact e = p.exact();
  const DirExact d1 = direction_exact(c1, e, right), d2 = direction_exact(c2, e, right);
  const Sign cr = sign(mul(d1.dx, d2.dy, e.c) - mul(d1.dy, d2.dx, e.c), e.c);
  if (cr != Sign::Zero) return below_if_positive(cr);
  // Parallel tangents: the same direction, or opposite (one straight up, one straight down).
  const Sign dot = sign(mul(d1.dx, d2.dx, e.c) + mul(d1.dy, d2.dy, e.c), e.c);
  if (dot == Sign::Negative) return cmp_of(sign(d1.dy, e.c));  // c1 goes up: c1 above
  // The same tangent: the curve that bends up more is above. Curvature +-1/r or 0.
  const int k1 = bend(c1), k2 = bend(c2);
  if (k1 != k2) return k1 < k2 ? Comparison::Smaller : Comparison::Larger;
  if (k1 == 0) return Comparison::Equal;  // collinear segments overlap
  const int r = cmp(c1.circle().r2(), c2.circle().r2());
  if (r == 0) return Comparison::Equal;  // same tangent, same side, same radius: the same circle
  // Lower arcs (k = +1/r): smaller radius above. Upper arcs (k = -1/r): larger radius above.
  const bool c1_above = (k1 > 0) ? (r < 0) : (r > 0);
  return c1_above ? Comparison::Larger : Comparison::Smaller;
}

// Order of two curves near p given their (mirrored) directions: Smaller when c1 is below c2.
Comparison order_near(const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right) {
  constexpr Predicate kPred = Predicate::CompareYNear;
  if (count_call(kPred)) {
    if (const auto r = order_near_static(c1, c2, right)) return *r;
    if (const auto r = order_near_ball(c1, c2, p, right)) return *r;
    if (const auto r = order_near_interval(c1, c2, p, right)) return *r;
  }
  count_exact(kPred);
  return order_near_exact(c1, c2, p, right);
}

// Exact comparison of one coordinate, without copying GMP numbers when both are rational (the
// common case among exact comparisons: equal points built in different ways).
[[gnu::noinline]] Comparison compare_exact(const RootPoint& p, const RootPoint& q, bool x) {
  if (!p.is_rational() || !q.is_rational()) return x ? compare(p.x(), q.x()) : compare(p.y(), q.y());
  // Both rational (a double point is one): compare the coordinates in place. A double side (a
  // crossing of grid lines against a grid point, say) is compared by mpq_cmp_si when it fits
  // (no rational made).
  const auto coordinate = [x](const RootPoint& r) -> const Rational& { return x ? r.exact_ref().ax : r.exact_ref().ay; };
  if (!p.is_double() && !q.is_double()) return to_comparison(sign_of(cmp(coordinate(p), coordinate(q))));
  const bool p_double = p.is_double();
  if (p_double && q.is_double()) {  // (when the filter is skipped: tests)
    const double pv = x ? p.x_approx().lo() : p.y_approx().lo(), qv = x ? q.x_approx().lo() : q.y_approx().lo();
    return pv < qv ? Comparison::Smaller : (qv < pv ? Comparison::Larger : Comparison::Equal);
  }
  const RootPoint& d = p_double ? p : q;
  const int c = dyadic::compare_to_double(coordinate(p_double ? q : p), x ? d.x_approx().lo() : d.y_approx().lo());
  const Sign s = sign_of(p_double ? -c : c);
  return to_comparison(s);
}

// What follows a failed first stage of compare_x / compare_y, out of line (so that the first stage
// ends in a tail call): the second stage, then the exact stage.
[[gnu::noinline]] Comparison compare_coordinate_slow(const RootPoint& p, const RootPoint& q, bool x, bool second_stage) {
  if (second_stage && !known_exactly(p) && !known_exactly(q))
    if (const auto r = compare_coordinate_tighter(p, q, x)) return *r;
  count_exact(x ? Predicate::CompareX : Predicate::CompareY);
  return compare_exact(p, q, x);
}

}  // namespace

// ---- orientation ---------------------------------------------------------------------------------

using detail::orientation_filter;  // (predicates.hpp: the inline compare_y_at_x, curve_ops.hpp, uses it too)

Orientation orientation(Point a, Point b, Point c) {
  constexpr Predicate kPred = Predicate::Orientation;
  if (count_call(kPred)) {
    if (const std::optional<Orientation> o = orientation_filter(a, b, c)) return *o;
  }
  count_exact(kPred);
  return cross_sign_exact(c, a, c, b);  // (a - c) x (b - c) on integers, out of line
}

Sign cross_sign(Point a1, Point b1, Point a2, Point b2) {
  constexpr Predicate kPred = Predicate::Orientation;
  if (count_call(kPred)) {
    if (const std::optional<Sign> s = cross_sign_filter(a1, b1, a2, b2)) return *s;
  }
  count_exact(kPred);
  return cross_sign_exact(a1, b1, a2, b2);
}

namespace {
[[gnu::always_inline]] inline std::optional<Sign> orientation_interval(const Interval& ax, const Interval& ay,
                                                                      const Interval& bx, const Interval& by,
                                                                      const Interval& cx, const Interval& cy) {
  const Interval d = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
  if (const auto s = d.sign(); s && *s != Sign::Zero) return *s;
  return std::nullopt;
}
[[gnu::noinline, gnu::cold]] std::optional<Sign> orientation_tighter(const RootPoint& a, const RootPoint& b, const RootPoint& c) {
  if (known_exactly(a) || known_exactly(b) || known_exactly(c)) return std::nullopt;
  const Enclosure ea = tightened(a), eb = tightened(b), ec = tightened(c);
  if (ea.narrower || eb.narrower || ec.narrower)
    if (const auto s = orientation_interval(ea.x, ea.y, eb.x, eb.y, ec.x, ec.y)) return s;
  // One lazy point and two doubles (a corner of a sliver): the orientation, rotated so that the
  // lazy point comes last (a rotation keeps it), over that point's long double box.
  const int lazy = !a.is_double() + !b.is_double() + !c.is_double();
  if (lazy != 1) return std::nullopt;
  const RootPoint& q = !a.is_double() ? a : (!b.is_double() ? b : c);
  const RootPoint& p0 = !a.is_double() ? b : (!b.is_double() ? c : a);
  const RootPoint& p1 = !a.is_double() ? c : (!b.is_double() ? a : b);
  RootPoint::TightBox box;
  if (!q.tight_box(&box)) return std::nullopt;
  return detail::orientation_box(p0.to_point(), p1.to_point(), box);
}
}  // namespace

// The exact stage for three rational points: the sign of (a - c) x (b - c) on integers. Every
// coordinate is n/d with d > 0 (GMP's canonical form), so with the differences
// (a - c).x = (n_ax d_cx - n_cx d_ax) / (d_ax d_cx) and so on, the sign is that of
// N(ax) N(by) D(ay) D(bx) - N(ay) N(bx) D(ax) D(by): products of integers, no gcd per
// operation (rational arithmetic canonicalises every intermediate result).
[[gnu::noinline, gnu::cold]] Sign orientation_rational(const RootPoint& a, const RootPoint& b, const RootPoint& c) {
  Rational own[6];  // double points' coordinates
  const Rational* q[6];
  const RootPoint* pts[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    if (pts[k]->is_double()) {
      own[2 * k] = Rational(pts[k]->x_approx().lo());
      own[2 * k + 1] = Rational(pts[k]->y_approx().lo());
      q[2 * k] = &own[2 * k];
      q[2 * k + 1] = &own[2 * k + 1];
    } else {
      const RootPoint::Exact& e = pts[k]->exact_ref();
      q[2 * k] = &e.ax;
      q[2 * k + 1] = &e.ay;
    }
  }
  const auto n = [&](int i) -> const mpz_class& { return q[i]->get_num(); };
  const auto d = [&](int i) -> const mpz_class& { return q[i]->get_den(); };
  enum { AX, AY, BX, BY, CX, CY };
  const mpz_class nxa = n(AX) * d(CX) - n(CX) * d(AX), dxa = d(AX) * d(CX);
  const mpz_class nya = n(AY) * d(CY) - n(CY) * d(AY), dya = d(AY) * d(CY);
  const mpz_class nxb = n(BX) * d(CX) - n(CX) * d(BX), dxb = d(BX) * d(CX);
  const mpz_class nyb = n(BY) * d(CY) - n(CY) * d(BY), dyb = d(BY) * d(CY);
  const mpz_class lhs = nxa * nyb * (dya * dxb), rhs = nya * nxb * (dxa * dyb);
  return sign_of(cmp(lhs, rhs));
}

std::optional<Orientation> orientation(const RootPoint& a, const RootPoint& b, const RootPoint& c) {
  constexpr Predicate kPred = Predicate::Orientation;
  if (a.is_double() && b.is_double() && c.is_double()) return orientation(a.to_point(), b.to_point(), c.to_point());
  if (count_call(kPred)) {
    if (const auto s = orientation_interval(a.x_approx(), a.y_approx(), b.x_approx(), b.y_approx(), c.x_approx(), c.y_approx()))
      return *s;
    if (const auto s = orientation_tighter(a, b, c)) return *s;
  }
  count_exact(kPred);
  if (!a.is_rational() || !b.is_rational() || !c.is_rational()) return std::nullopt;
  return orientation_rational(a, b, c);
}

// ---- comparisons of points ----------------------------------------------------------------------

Comparison compare_x(const RootPoint& p, const RootPoint& q) {
  constexpr Predicate kPred = Predicate::CompareX;
  if (p.shares_exact(q)) return Comparison::Equal;
  if (count_call(kPred)) {
    if (auto r = compare(p.x_approx(), q.x_approx())) return *r;
    return compare_coordinate_slow(p, q, /*x=*/true, /*second_stage=*/true);
  }
  return compare_coordinate_slow(p, q, /*x=*/true, /*second_stage=*/false);
}

Comparison compare_y(const RootPoint& p, const RootPoint& q) {
  constexpr Predicate kPred = Predicate::CompareY;
  if (p.shares_exact(q)) return Comparison::Equal;
  if (count_call(kPred)) {
    if (auto r = compare(p.y_approx(), q.y_approx())) return *r;
    return compare_coordinate_slow(p, q, /*x=*/false, /*second_stage=*/true);
  }
  return compare_coordinate_slow(p, q, /*x=*/false, /*second_stage=*/false);
}

namespace {

[[gnu::noinline, gnu::cold]] std::optional<Comparison> compare_to_centre_tighter(const RootPoint& p, const Circle& c, bool x) {
  if (known_exactly(p)) return std::nullopt;
  const Enclosure e = tightened(p);
  if (!e.narrower) return std::nullopt;
  return compare(x ? e.x : e.y, x ? c.cx_approx() : c.cy_approx());
}

// One coordinate of p against the same coordinate of c's centre (counted as compare_x / compare_y).
Comparison compare_to_centre(const RootPoint& p, const Circle& c, bool x) {
  const Predicate pred = x ? Predicate::CompareX : Predicate::CompareY;
  if (count_call(pred)) {
    if (auto r = compare(x ? p.x_approx() : p.y_approx(), x ? c.cx_approx() : c.cy_approx())) return *r;
    if (auto r = compare_to_centre_tighter(p, c, x)) return *r;
  }
  count_exact(pred);
  return x ? compare(p.x(), OneRoot(c.cx())) : compare(p.y(), OneRoot(c.cy()));
}

}  // namespace

Comparison compare_y_to_centre(const RootPoint& p, const Circle& c) { return compare_to_centre(p, c, /*x=*/false); }
Comparison compare_x_to_centre(const RootPoint& p, const Circle& c) { return compare_to_centre(p, c, /*x=*/true); }

Comparison compare_xy(const RootPoint& p, const RootPoint& q) {
  const Comparison cx = compare_x(p, q);
  return cx != Comparison::Equal ? cx : compare_y(p, q);
}

// ---- point against x-monotone curve --------------------------------------------------------------

namespace {

// The filter stages of compare_y_at_x against a segment, for a point given by its enclosure (the
// point's own, or the narrower one of the second stage), and the stage after them.
// The static filter at two corners: (b - a) x (p - a) is linear in p, so over p's enclosure it is
// least at one corner (lowest y; largest x when the line rises, else smallest) and greatest at the
// opposite one: the filter at those two double corners decides without interval products.
[[gnu::always_inline]] inline std::optional<Comparison> y_at_x_segment_corners(const Interval& px, const Interval& py,
                                                                              Point a, Point b) {
  const bool rises = b.y > a.y;
  if (orientation_filter(a, b, {rises ? px.hi() : px.lo(), py.lo()}) == LeftTurn) return cmp_of(LeftTurn);
  if (orientation_filter(a, b, {rises ? px.lo() : px.hi(), py.hi()}) == RightTurn) return cmp_of(RightTurn);
  return std::nullopt;
}
// The determinant over intervals.
[[gnu::always_inline]] inline std::optional<Comparison> y_at_x_segment_interval(const Interval& px, const Interval& py,
                                                                               Point a, Point b) {
  const Interval v = (Interval(b.x) - Interval(a.x)) * (py - Interval(a.y)) - (Interval(b.y) - Interval(a.y)) * (px - Interval(a.x));
  if (auto s = v.sign()) return cmp_of(*s);  // certified enclosure: even a zero is exact
  return std::nullopt;
}
// The two in turn. A double point skips the corners: the inline compare_y_at_x ran the static
// filter on it already.
[[gnu::always_inline]] inline std::optional<Comparison> y_at_x_segment_filter(const Interval& px, const Interval& py,
                                                                             bool is_double, Point a, Point b) {
  if (!is_double)
    if (const auto r = y_at_x_segment_corners(px, py, a, b)) return r;
  return y_at_x_segment_interval(px, py, a, b);
}
[[gnu::noinline]] Comparison y_at_x_segment_exact(const RootPoint& p, Point a, Point b);
// After a failed first stage (out of line, a tail call): the second stage, then the exact one.
[[gnu::noinline]] Comparison y_at_x_segment_slow(const RootPoint& p, Point a, Point b, bool second_stage) {
  if (second_stage && !known_exactly(p)) {
    const Enclosure e = tightened(p);
    if (e.narrower)
      if (const auto r = y_at_x_segment_filter(e.x, e.y, false, a, b)) return *r;
  }
  count_exact(Predicate::CompareYAtX);
  return y_at_x_segment_exact(p, a, b);
}

// Arc on the upper (lower) half: p is below (above) it when it is below (above) the centre's
// height; otherwise the power of p with respect to the circle decides.
[[gnu::always_inline]] inline std::optional<Comparison> y_at_x_arc_filter(const Interval& px, const Interval& py,
                                                                         const Circle& k, bool upper) {
  const Interval dy = py - k.cy_approx();
  const std::optional<Sign> sdy = dy.sign();
  if (sdy && upper && *sdy == Sign::Negative) return Comparison::Smaller;
  if (sdy && !upper && *sdy == Sign::Positive) return Comparison::Larger;
  if (sdy) {
    const Interval power = square(px - k.cx_approx()) + square(dy) - k.r2_approx();
    if (auto s = power.sign(); s && *s != Sign::Zero) {
      // Outside the circle: above an upper arc, below a lower one.
      const bool outside = *s == Sign::Positive;
      return (outside == upper) ? Comparison::Larger : Comparison::Smaller;
    }
  }
  return std::nullopt;
}
[[gnu::noinline]] Comparison y_at_x_arc_exact(const RootPoint& p, const Circle& k, bool upper);
[[gnu::noinline]] Comparison y_at_x_arc_slow(const RootPoint& p, const Circle& k, bool upper, bool second_stage) {
  if (second_stage && !known_exactly(p)) {
    const Enclosure e = tightened(p);
    if (e.narrower)
      if (const auto r = y_at_x_arc_filter(e.x, e.y, k, upper)) return *r;
  }
  count_exact(Predicate::CompareYAtX);
  return y_at_x_arc_exact(p, k, upper);
}

// The exact stages of compare_y_at_x, out of line so that the filtered path stays small.
[[gnu::noinline]] Comparison y_at_x_segment_exact(const RootPoint& p, Point a, Point b) {
  const RootPoint::Exact e = p.exact();
  const Rational dx = Rational(b.x) - Rational(a.x), dy = Rational(b.y) - Rational(a.y);
  const Rational ra = dx * (e.ay - Rational(a.y)) - dy * (e.ax - Rational(a.x));
  const Rational rb = dx * e.by - dy * e.bx;
  return cmp_of(sign_one_root(ra, rb, e.c));
}

[[gnu::noinline]] Comparison y_at_x_arc_exact(const RootPoint& p, const Circle& k, bool upper) {
  const RootPoint::Exact e = p.exact();
  const Q2 ux{e.ax - k.cx(), e.bx}, uy{e.ay - k.cy(), e.by};
  const Sign sdy = sign(uy, e.c);
  if (upper && sdy == Sign::Negative) return Comparison::Smaller;
  if (!upper && sdy == Sign::Positive) return Comparison::Larger;
  const Q2 power = mul(ux, ux, e.c) + mul(uy, uy, e.c) - Q2{k.r2(), 0};
  const Sign s = sign(power, e.c);
  if (s == Sign::Zero) return Comparison::Equal;
  const bool outside = s == Sign::Positive;
  return (outside == upper) ? Comparison::Larger : Comparison::Smaller;
}

}  // namespace

// What the inline compare_y_at_x (predicates.hpp) leaves: vertical segments, arcs, points that
// are not doubles, and double points that its static filter could not place (not tried again).
Comparison detail::compare_y_at_x_general(const RootPoint& p, const XCurve& c) {
  constexpr Predicate kPred = Predicate::CompareYAtX;
  if (c.is_vertical()) {
    if (compare_y(p, c.left()) == Comparison::Smaller) return Comparison::Smaller;
    if (compare_y(p, c.right()) == Comparison::Larger) return Comparison::Larger;
    return Comparison::Equal;
  }
  if (c.is_segment()) {
    const auto [a, b] = c.line_points();  // a.x < b.x
    if (count_call(kPred)) {
      if (const auto r = y_at_x_segment_filter(p.x_approx(), p.y_approx(), p.is_double(), a, b)) return *r;
      return y_at_x_segment_slow(p, a, b, /*second_stage=*/true);
    }
    return y_at_x_segment_slow(p, a, b, /*second_stage=*/false);
  }
  const Circle& k = c.circle();
  const bool upper = c.is_upper();
  if (count_call(kPred)) {
    if (const auto r = y_at_x_arc_filter(p.x_approx(), p.y_approx(), k, upper)) return *r;
    return y_at_x_arc_slow(p, k, upper, /*second_stage=*/true);
  }
  return y_at_x_arc_slow(p, k, upper, /*second_stage=*/false);
}

// ---- two curves near a common point ----------------------------------------------------------------

Comparison compare_y_right_of(const XCurve& c1, const XCurve& c2, const RootPoint& p) {
  // A vertical segment going up from p is above everything (the symbolic rotation of the sweep).
  if (c1.is_vertical() || c2.is_vertical()) {
    if (c1.is_vertical() && c2.is_vertical()) return Comparison::Equal;
    return c1.is_vertical() ? Comparison::Larger : Comparison::Smaller;
  }
  return order_near(c1, c2, p, /*right=*/true);
}

Comparison compare_y_left_of(const XCurve& c1, const XCurve& c2, const RootPoint& p) {
  // A vertical segment coming up to p from below is below everything.
  if (c1.is_vertical() || c2.is_vertical()) {
    if (c1.is_vertical() && c2.is_vertical()) return Comparison::Equal;
    return c1.is_vertical() ? Comparison::Smaller : Comparison::Larger;
  }
  return order_near(c1, c2, p, /*right=*/false);
}

bool on_curve(const RootPoint& p, const XCurve& c) {
  if (compare_x(p, c.left()) == Comparison::Smaller || compare_x(p, c.right()) == Comparison::Larger)
    return false;
  if (c.is_vertical())
    return compare_y(p, c.left()) != Comparison::Smaller && compare_y(p, c.right()) != Comparison::Larger;
  return compare_y_at_x(p, c) == Comparison::Equal;
}

}  // namespace arcsweep
