#include "certified_area.hpp"

#include <mpfr.h>

#include <cassert>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace arcsweep::detail {
namespace {

// A closed interval [lo, hi] of MPFR numbers. Every operation below rounds lo down and hi up, so
// the exact value of what it computes lies inside: certified interval arithmetic.
struct Big {
  mpfr_t lo, hi;
  explicit Big(mpfr_prec_t p) {
    mpfr_init2(lo, p);
    mpfr_init2(hi, p);
  }
  ~Big() {
    mpfr_clear(lo);
    mpfr_clear(hi);
  }
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;
};

void set(Big& r, double lo, double hi) {
  mpfr_set_d(r.lo, lo, MPFR_RNDD);
  mpfr_set_d(r.hi, hi, MPFR_RNDU);
}
void set(Big& r, const Rational& q) {
  mpfr_set_q(r.lo, q.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(r.hi, q.get_mpq_t(), MPFR_RNDU);
}
void copy(Big& r, const Big& a) {
  mpfr_set(r.lo, a.lo, MPFR_RNDD);
  mpfr_set(r.hi, a.hi, MPFR_RNDU);
}
// r = a + b (r may be a or b).
void add(Big& r, const Big& a, const Big& b) {
  mpfr_add(r.lo, a.lo, b.lo, MPFR_RNDD);
  mpfr_add(r.hi, a.hi, b.hi, MPFR_RNDU);
}
// r = a - b (r may be a, not b).
void sub(Big& r, const Big& a, const Big& b) {
  assert(&r != &b);
  mpfr_sub(r.lo, a.lo, b.hi, MPFR_RNDD);
  mpfr_sub(r.hi, a.hi, b.lo, MPFR_RNDU);
}
// r = a * b (r distinct from both); t: scratch of the same precision.
void mul(Big& r, const Big& a, const Big& b, mpfr_t t) {
  assert(&r != &a && &r != &b);
  // By the signs of the ends (Moore's table): two products unless both intervals hold 0.
  const int al = mpfr_sgn(a.lo), ah = mpfr_sgn(a.hi), bl = mpfr_sgn(b.lo), bh = mpfr_sgn(b.hi);
  const auto ends = [&](mpfr_srcptr x0, mpfr_srcptr y0, mpfr_srcptr x1, mpfr_srcptr y1) {
    mpfr_mul(r.lo, x0, y0, MPFR_RNDD);
    mpfr_mul(r.hi, x1, y1, MPFR_RNDU);
  };
  if (al >= 0) {
    if (bl >= 0) return ends(a.lo, b.lo, a.hi, b.hi);
    if (bh <= 0) return ends(a.hi, b.lo, a.lo, b.hi);
    return ends(a.hi, b.lo, a.hi, b.hi);
  }
  if (ah <= 0) {
    if (bl >= 0) return ends(a.lo, b.hi, a.hi, b.lo);
    if (bh <= 0) return ends(a.hi, b.hi, a.lo, b.lo);
    return ends(a.lo, b.hi, a.lo, b.lo);
  }
  if (bl >= 0) return ends(a.lo, b.hi, a.hi, b.hi);
  if (bh <= 0) return ends(a.hi, b.lo, a.lo, b.lo);
  // Both hold 0: the smaller of the two negative products, the larger of the two positive ones.
  mpfr_mul(r.lo, a.lo, b.hi, MPFR_RNDD);
  mpfr_mul(t, a.hi, b.lo, MPFR_RNDD);
  if (mpfr_less_p(t, r.lo)) mpfr_set(r.lo, t, MPFR_RNDD);
  mpfr_mul(r.hi, a.lo, b.lo, MPFR_RNDU);
  mpfr_mul(t, a.hi, b.hi, MPFR_RNDU);
  if (mpfr_greater_p(t, r.hi)) mpfr_set(r.hi, t, MPFR_RNDU);
}
// r = a^2 (r distinct from a).
void square(Big& r, const Big& a) {
  assert(&r != &a);
  if (mpfr_sgn(a.lo) >= 0) {
    mpfr_sqr(r.lo, a.lo, MPFR_RNDD);
    mpfr_sqr(r.hi, a.hi, MPFR_RNDU);
  } else if (mpfr_sgn(a.hi) <= 0) {
    mpfr_sqr(r.lo, a.hi, MPFR_RNDD);
    mpfr_sqr(r.hi, a.lo, MPFR_RNDU);
  } else {
    mpfr_set_zero(r.lo, 1);
    mpfr_sqr(r.hi, mpfr_cmpabs(a.lo, a.hi) > 0 ? a.lo : a.hi, MPFR_RNDU);
  }
}
// r = sqrt(max(a, 0)) (r may be a).
void sqrt_nonneg(Big& r, const Big& a) {
  if (mpfr_sgn(a.lo) <= 0) mpfr_set_zero(r.lo, 1);
  else mpfr_sqrt(r.lo, a.lo, MPFR_RNDD);
  if (mpfr_sgn(a.hi) <= 0) mpfr_set_zero(r.hi, 1);
  else mpfr_sqrt(r.hi, a.hi, MPFR_RNDU);
}
// r = a / b for b > 0 (r distinct from both).
void div_positive(Big& r, const Big& a, const Big& b) {
  assert(&r != &a && &r != &b && mpfr_sgn(b.lo) > 0);
  mpfr_div(r.lo, a.lo, mpfr_sgn(a.lo) >= 0 ? b.hi : b.lo, MPFR_RNDD);
  mpfr_div(r.hi, a.hi, mpfr_sgn(a.hi) >= 0 ? b.lo : b.hi, MPFR_RNDU);
}

enum class Mode { Enclosures, Exact };

// The registers of one evaluation at one precision, kept per thread (MPFR numbers allocate).
struct Registers {
  explicit Registers(mpfr_prec_t prec) : p(prec) {
    mpfr_init2(t, p);
    mpfr_init2(u, p);
    mpfr_init2(half, p / 2 + 16);
  }
  ~Registers() {
    mpfr_clear(t);
    mpfr_clear(u);
    mpfr_clear(half);
  }
  Registers(const Registers&) = delete;
  Registers& operator=(const Registers&) = delete;
  mpfr_prec_t p;
  mpfr_t t, u;
  // asin at about half the precision: a circular segment is a small part of a region's area, so
  // its bits below half the working precision rarely decide (and a later level has more).
  mpfr_t half;
  Big ox{p}, oy{p};
  Big ux{p}, uy{p}, vx{p}, vy{p};
  Big a{p}, b{p}, c{p}, d{p}, e{p};
  Big s{p}, f{p};  // a circular segment's sin(theta / 2) and theta - sin theta
  mpz_class X, Y, D;  // a crossing's unreduced fraction
  Big seg{p}, term{p};
  Big sum[4] = {Big{p}, Big{p}, Big{p}, Big{p}};
  // Each circle's exact values as intervals, made once per evaluation (a circle bounds many sides).
  struct CircleBig {
    explicit CircleBig(mpfr_prec_t q) : cx(q), cy(q), r2(q) {}
    Big cx, cy, r2;
  };
  std::unordered_map<const Circle*, CircleBig*> circles;
  std::vector<std::unique_ptr<CircleBig>> circle_pool;
  std::size_t circles_used = 0;
  mpz_class cX, cY, cR, cD;  // a circle's integer form
  std::vector<std::unique_ptr<Big>> series;  // the circular segment's coefficients (see below)
};

constexpr int kLevels = 8;  // precisions 128, 256, ..., 16384 bits
constexpr mpfr_prec_t kFirstPrecision = 128;

// Per thread; when the thread ends, MPFR's own per-thread caches (constants, the pools asin and
// sin draw from) go with the registers.
struct Kept {
  std::unique_ptr<Registers> level[kLevels];
  ~Kept() {
    for (auto& r : level) r.reset();
    mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
  }
};

Registers& registers(int level) {
  thread_local Kept kept;
  if (!kept.level[level]) kept.level[level] = std::make_unique<Registers>(kFirstPrecision << level);
  return *kept.level[level];
}

// x = ax + bx sqrt(c), exactly enclosed.
void one_root(Registers& g, Big& x, const Rational& a, const Rational& b, const Big& root) {
  set(x, a);
  if (sgn(b) == 0) return;
  set(g.e, b);
  mul(g.d, g.e, root, g.t);
  add(x, x, g.d);
}

// q / d for integers (d != 0), enclosed.
void quotient(Registers& g, Big& out, const mpz_class& q, const mpz_class& d) {
  mpfr_set_z(g.e.lo, d.get_mpz_t(), MPFR_RNDD);
  mpfr_set_z(g.e.hi, d.get_mpz_t(), MPFR_RNDU);
  mpfr_set_z(g.d.lo, q.get_mpz_t(), MPFR_RNDD);
  mpfr_set_z(g.d.hi, q.get_mpz_t(), MPFR_RNDU);
  if (sgn(d) < 0) {  // q / d = (-q) / (-d): negate both intervals, [lo, hi] -> [-hi, -lo] (exact)
    mpfr_swap(g.e.lo, g.e.hi);
    mpfr_neg(g.e.lo, g.e.lo, MPFR_RNDD);
    mpfr_neg(g.e.hi, g.e.hi, MPFR_RNDU);
    mpfr_swap(g.d.lo, g.d.hi);
    mpfr_neg(g.d.lo, g.d.lo, MPFR_RNDD);
    mpfr_neg(g.d.hi, g.d.hi, MPFR_RNDU);
  }
  div_positive(out, g.d, g.e);
}

// The coordinates of an exact point.
void point(Registers& g, const RootPoint& p, Mode m, Big& x, Big& y) {
  if (p.is_double()) {
    const Point q = p.to_point();
    set(x, q.x, q.x);
    set(y, q.y, q.y);
    return;
  }
  if (m == Mode::Enclosures) {
    set(x, p.x_approx().lo(), p.x_approx().hi());
    set(y, p.y_approx().lo(), p.y_approx().hi());
    return;
  }
  long E = 0;
  if (p.exact_fraction(g.X, g.Y, g.D, E)) {  // x = X 2^E / D: no gcd, no rationals
    for (auto [n, out] : {std::pair{&g.X, &x}, std::pair{&g.Y, &y}}) {
      quotient(g, *out, *n, g.D);
      mpfr_mul_2si(out->lo, out->lo, E, MPFR_RNDD);
      mpfr_mul_2si(out->hi, out->hi, E, MPFR_RNDU);
    }
    return;
  }
  const RootPoint::Exact e = p.exact_uncached();
  set(g.c, e.c);
  sqrt_nonneg(g.c, g.c);
  one_root(g, x, e.ax, e.bx, g.c);
  one_root(g, y, e.ay, e.by, g.c);
}

// A circle's centre and squared radius: from its enclosures, or exactly (from its integer form
// for circles through three points: no gcd, nothing cached in the circle), once per evaluation.
const Registers::CircleBig& circle_values(Registers& g, const Circle& k, Mode m) {
  const auto found = g.circles.find(&k);
  if (found != g.circles.end()) return *found->second;
  if (g.circles_used == g.circle_pool.size()) g.circle_pool.push_back(std::make_unique<Registers::CircleBig>(g.p));
  Registers::CircleBig& c = *g.circle_pool[g.circles_used++];
  g.circles.emplace(&k, &c);
  if (m == Mode::Enclosures) {
    set(c.cx, k.cx_approx().lo(), k.cx_approx().hi());
    set(c.cy, k.cy_approx().lo(), k.cy_approx().hi());
    set(c.r2, k.r2_approx().lo(), k.r2_approx().hi());
  } else if (!k.has_exact() && k.integer_form(g.cX, g.cY, g.cR, g.cD)) {
    quotient(g, c.cx, g.cX, g.cD);
    quotient(g, c.cy, g.cY, g.cD);
    g.cD *= g.cD;
    quotient(g, c.r2, g.cR, g.cD);
  } else {
    set(c.cx, k.cx());
    set(c.cy, k.cy());
    set(c.r2, k.r2());
  }
  return c;
}

// A side's end: the point, or the curve at the point's x.
void end(Registers& g, const AreaEnd& e, Mode m, Big& x, Big& y) {
  point(g, *e.point, m, x, y);
  if (!e.on) return;
  if (!e.on->is_arc()) {  // y = a.y + (x - a.x) (b.y - a.y) / (b.x - a.x), a.x < b.x
    const Point a = e.on->a(), b = e.on->b();
    set(g.a, a.x, a.x);
    sub(g.b, x, g.a);  // x - a.x
    set(g.c, b.y, b.y);
    set(g.d, a.y, a.y);
    sub(g.c, g.c, g.d);  // b.y - a.y
    mul(g.e, g.b, g.c, g.t);
    set(g.b, b.x, b.x);
    sub(g.b, g.b, g.a);  // b.x - a.x > 0
    div_positive(y, g.e, g.b);
    add(y, y, g.d);
    return;
  }
  // y = cy +- sqrt(r2 - (x - cx)^2) on the upper (+) or lower half.
  const Registers::CircleBig& c = circle_values(g, *e.on->circle(), m);
  sub(g.d, x, c.cx);
  square(g.e, g.d);
  sub(g.c, c.r2, g.e);
  sqrt_nonneg(g.c, g.c);
  if (e.on->upper()) {
    add(y, c.cy, g.c);
  } else {
    sub(y, c.cy, g.c);
  }
}

// theta - sin theta for theta = 2 asin s, s in [0, 1]: 4 sum_k C(2k, k) / (4^k (2k + 3)) s^(2k + 3),
// every term positive. For s <= 1/2 the series, with its tail bounded: the terms after the K-th
// shrink by s^2 <= 2^-bits each, so their sum is below term_K / (1 - 2^-bits), a certified bound
// added to the upper end; above, from asin (theta - sin theta is increasing on [0, pi]).
void theta_minus_sin(Registers& g, const Big& s, Big& f) {
  // Bits each further term gains: -2 log2 s, at least 8, 4 or 2 below 1/16, 1/4, 1/2. (The series
  // costs fewer operations than two asin calls up to s = 1/2, theta = 60 degrees.)
  const int bits = mpfr_cmp_d(s.hi, 1.0 / 16) <= 0 ? 8 : mpfr_cmp_d(s.hi, 0.25) <= 0 ? 4 : mpfr_cmp_d(s.hi, 0.5) <= 0 ? 2 : 0;
  if (bits > 0) {
    const int K = static_cast<int>(g.p) / bits + 2;
    while (static_cast<int>(g.series.size()) < K + 1) {
      const int k = static_cast<int>(g.series.size());
      // c_k = C(2k, k) / (4^k (2k + 3)), exactly enclosed.
      mpz_class binom;
      mpz_bin_uiui(binom.get_mpz_t(), static_cast<unsigned long>(2 * k), static_cast<unsigned long>(k));
      mpz_class den = 2 * k + 3;
      mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(2 * k));
      auto c = std::make_unique<Big>(g.p);
      Rational q(binom, den);
      q.canonicalize();
      set(*c, q);
      g.series.push_back(std::move(c));
    }
    square(g.a, s);  // sigma = s^2
    // Horner on [0, K): p = c_{K-1}; p = p sigma + c_k.
    copy(f, *g.series[static_cast<std::size_t>(K - 1)]);
    for (int k = K - 2; k >= 0; --k) {
      mul(g.b, f, g.a, g.t);
      add(f, g.b, *g.series[static_cast<std::size_t>(k)]);
    }
    // Tail: sum_{k >= K} c_k s^(2k) <= c_K sigma^K / (1 - 2^-bits) (c_k decreases, sigma <=
    // 2^-bits), added to the upper end.
    mpfr_pow_ui(g.u, g.a.hi, static_cast<unsigned long>(K), MPFR_RNDU);
    mpfr_mul(g.u, g.u, g.series[static_cast<std::size_t>(K)]->hi, MPFR_RNDU);
    const double q = std::ldexp(1.0, -bits);
    mpfr_div_d(g.u, g.u, 1 - q, MPFR_RNDU);  // 1 - 2^-bits is a double exactly
    mpfr_add(f.hi, f.hi, g.u, MPFR_RNDU);
    // times 4 s^3
    square(g.b, s);
    mul(g.c, g.b, s, g.t);
    mul(g.b, f, g.c, g.t);
    mpfr_mul_2ui(f.lo, g.b.lo, 2, MPFR_RNDD);
    mpfr_mul_2ui(f.hi, g.b.hi, 2, MPFR_RNDU);
    return;
  }
  // theta - sin theta = 2 (asin s - s sqrt(1 - s^2)) (sin theta = 2 s cos(theta / 2)): one
  // transcendental function per end instead of two; asin is increasing, the rest an interval.
  square(g.a, s);
  mpfr_ui_sub(g.b.lo, 1, g.a.hi, MPFR_RNDD);  // 1 - s^2
  mpfr_ui_sub(g.b.hi, 1, g.a.lo, MPFR_RNDU);
  sqrt_nonneg(g.b, g.b);
  mul(g.c, s, g.b, g.t);  // s sqrt(1 - s^2)
  mpfr_asin(g.half, s.lo, MPFR_RNDD);
  mpfr_sub(f.lo, g.half, g.c.hi, MPFR_RNDD);
  mpfr_asin(g.half, s.hi, MPFR_RNDU);
  mpfr_sub(f.hi, g.half, g.c.lo, MPFR_RNDU);
  if (mpfr_sgn(f.lo) < 0) mpfr_set_zero(f.lo, 1);  // (it is >= 0)
  mpfr_mul_2ui(f.lo, f.lo, 1, MPFR_RNDD);
  mpfr_mul_2ui(f.hi, f.hi, 1, MPFR_RNDU);
}

// The area between the chord u -> v and the arc over it (r^2 (theta - sin theta) / 2 >= 0), with
// the side's sign, into g.seg. Reads g.ux..g.vy.
void segment_term(Registers& g, const Circle& k, bool ccw, Mode m) {
  Big& d2 = g.a;  // |v - u|^2
  sub(g.b, g.vx, g.ux);
  square(d2, g.b);
  sub(g.b, g.vy, g.uy);
  square(g.c, g.b);
  add(d2, d2, g.c);
  Big& r2 = g.e;
  copy(r2, circle_values(g, k, m).r2);
  // s = sqrt(d2 / (4 r2)), at most 1 (a chord is no longer than the diameter).
  mpfr_mul_2ui(r2.lo, r2.lo, 2, MPFR_RNDD);
  mpfr_mul_2ui(r2.hi, r2.hi, 2, MPFR_RNDU);
  if (mpfr_sgn(r2.lo) > 0) {
    div_positive(g.d, d2, r2);
    sqrt_nonneg(g.d, g.d);
  } else {  // an enclosure of r2 down to 0 (a radius near the smallest doubles): s anywhere in [0, 1]
    mpfr_set_zero(g.d.lo, 1);
    mpfr_set_ui(g.d.hi, 1, MPFR_RNDU);
  }
  if (mpfr_cmp_ui(g.d.lo, 1) > 0) mpfr_set_ui(g.d.lo, 1, MPFR_RNDD);
  if (mpfr_cmp_ui(g.d.hi, 1) > 0) mpfr_set_ui(g.d.hi, 1, MPFR_RNDU);
  copy(g.s, g.d);
  theta_minus_sin(g, g.s, g.f);  // (uses a, b, c: r2 in e stays)
  // r^2 f / 2 = (4 r2) f / 8
  mul(g.b, r2, g.f, g.t);
  if (ccw) {
    mpfr_div_2ui(g.seg.lo, g.b.lo, 3, MPFR_RNDD);
    mpfr_div_2ui(g.seg.hi, g.b.hi, 3, MPFR_RNDU);
  } else {  // -(r2 f / 8)
    mpfr_div_2ui(g.seg.lo, g.b.hi, 3, MPFR_RNDU);
    mpfr_div_2ui(g.seg.hi, g.b.lo, 3, MPFR_RNDD);
    mpfr_neg(g.seg.lo, g.seg.lo, MPFR_RNDD);
    mpfr_neg(g.seg.hi, g.seg.hi, MPFR_RNDU);
  }
}

// The sums' intervals at g's precision, about the origin o (a double point, any: it only moves
// the terms), into g.sum[0 .. n).
void evaluate(Registers& g, const AreaSides& sides, int n, Point o, Mode m) {
  set(g.ox, o.x, o.x);
  set(g.oy, o.y, o.y);
  for (int k = 0; k < n; ++k) {
    mpfr_set_zero(g.sum[k].lo, 1);
    mpfr_set_zero(g.sum[k].hi, 1);
  }
  g.circles.clear();
  g.circles_used = 0;
  sides([&](const AreaSide& s) {
    end(g, s.u, m, g.ux, g.uy);
    end(g, s.v, m, g.vx, g.vy);
    // term = ((u - o) x (v - o)) / 2 + the circular segment
    if (s.circle) segment_term(g, *s.circle, s.ccw, m);
    sub(g.ux, g.ux, g.ox);
    sub(g.uy, g.uy, g.oy);
    sub(g.vx, g.vx, g.ox);
    sub(g.vy, g.vy, g.oy);
    mul(g.a, g.ux, g.vy, g.t);
    mul(g.b, g.vx, g.uy, g.t);
    sub(g.term, g.a, g.b);
    mpfr_div_2ui(g.term.lo, g.term.lo, 1, MPFR_RNDD);
    mpfr_div_2ui(g.term.hi, g.term.hi, 1, MPFR_RNDU);
    if (s.circle) add(g.term, g.term, g.seg);
    for (int k = 0; k < n; ++k) {
      if (s.weight[k] > 0) add(g.sum[k], g.sum[k], g.term);
      else if (s.weight[k] < 0) sub(g.sum[k], g.sum[k], g.term);
    }
  });
}

}  // namespace

double certified_area(const AreaSides& sides) {
  double out = 0;
  certified_areas(sides, 1, &out);
  return out;
}

void certified_areas(const AreaSides& sides, int n, double* out) {
  assert(n >= 1 && n <= 4);
  Point o{0, 0};
  bool any = false;
  // Whether the enclosures can decide at all: in doubles, each sum's size against how far the
  // enclosures of the constructed ends let it move. This only picks the stage to start from (the
  // 2^-50 below is a cost heuristic, not a bound: every stage's answer is certified).
  double area[4] = {0, 0, 0, 0}, spread = 0;
  const auto width = [](const RootPoint& p) {
    return p.is_double() ? 0.0 : (p.x_approx().hi() - p.x_approx().lo()) + (p.y_approx().hi() - p.y_approx().lo());
  };
  sides([&](const AreaSide& s) {
    const Point u = s.u.point->approx(), v = s.v.point->approx();
    if (!any) o = u;
    any = true;
    const double ux = u.x - o.x, uy = u.y - o.y, vx = v.x - o.x, vy = v.y - o.y;
    for (int k = 0; k < n; ++k) area[k] += s.weight[k] * (ux * vy - vx * uy);
    spread += width(*s.u.point) * (std::fabs(vx) + std::fabs(vy)) + width(*s.v.point) * (std::fabs(ux) + std::fabs(uy));
  });
  bool decided[4] = {false, false, false, false};
  int left = n;
  if (!any) {
    for (int k = 0; k < n; ++k) out[k] = 0;
    return;
  }
  bool try_enclosures = false;
  for (int k = 0; k < n; ++k) try_enclosures = try_enclosures || !(spread > 0x1p-50 * std::fabs(area[k]));
  for (int level = 0; level < kLevels && left > 0; ++level) {
    Registers& g = registers(level);
    for (const Mode m : {Mode::Enclosures, Mode::Exact}) {
      if (left == 0) break;
      if (m == Mode::Enclosures && (level > 0 || !try_enclosures)) continue;  // more bits do not narrow an enclosure
      evaluate(g, sides, n, o, m);
      for (int k = 0; k < n; ++k) {
        if (decided[k]) continue;
        const Big& r = g.sum[k];
        const double lo = mpfr_get_d(r.lo, MPFR_RNDN), hi = mpfr_get_d(r.hi, MPFR_RNDN);
        if (lo == hi) {  // both ends round to it: the exact value does too
          out[k] = lo;
        } else if (level == kLevels - 1 && m == Mode::Exact) {
          // The cap: the interval is far narrower than an ulp, so its middle's rounding is a
          // double next to the exact value (faithful).
          mpfr_add(g.t, r.lo, r.hi, MPFR_RNDN);
          mpfr_div_2ui(g.t, g.t, 1, MPFR_RNDN);
          out[k] = mpfr_get_d(g.t, MPFR_RNDN);
        } else {
          continue;
        }
        decided[k] = true;
        --left;
      }
    }
  }
}

AreaSide halfedge_side(const Arrangement& a, HalfedgeId h) {
  const Arrangement::Edge& e = a.edge(Arrangement::edge_of(h));
  const bool ltr = Arrangement::is_left_to_right(h);
  const Arrangement::Support& s = a.support(e.support);
  AreaSide side;
  side.u.point = &a.vertex(ltr ? e.left : e.right).point;
  side.v.point = &a.vertex(ltr ? e.right : e.left).point;
  if (s.is_arc()) {
    side.circle = s.circle();
    side.ccw = s.upper() != ltr;  // lower halves run counterclockwise left to right
  }
  return side;
}

void cycle_sides(const Arrangement& a, HalfedgeId start, const AreaSideSink& sink) {
  HalfedgeId h = start;
  do {
    sink(halfedge_side(a, h));
    h = a.halfedge(h).next;
  } while (h != start);
}

}  // namespace arcsweep::detail
