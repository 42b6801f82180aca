#include "certified_area.hpp"

#include <mpfr.h>

#include <arcsweep/kernel/double_word.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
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
struct RegisterLevels {
  std::unique_ptr<Registers> level[kLevels];
  ~RegisterLevels() {
    for (auto& r : level) r.reset();
    mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
  }
};

Registers& registers(int level) {
  thread_local RegisterLevels kept;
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

// C(2k, k) / (4^k (2k + 1 + 2 shift)), exactly: the k-th coefficient of asin x / x in x^2 (shift
// 0) and of theta_minus_sin's series below (shift 1).
Rational series_coefficient(int k, int shift) {
  mpz_class binom, den = 2 * k + 1 + 2 * shift;
  mpz_bin_uiui(binom.get_mpz_t(), static_cast<unsigned long>(2 * k), static_cast<unsigned long>(k));
  mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(2 * k));
  Rational q(binom, den);
  q.canonicalize();
  return q;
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
      auto c = std::make_unique<Big>(g.p);
      set(*c, series_coefficient(k, 1));  // exactly enclosed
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

// The double-word stage (kernel/double_word.hpp): every term in about 106 bits with a certified
// error bound, no allocation. It decides the rounding of most regions; where it cannot (a point or
// circle without a double-word formula, a bound too wide, an arc wider than 60 degrees) the MPFR
// stages above take over.

// Coefficients of two series as double words (to_double_word): c_k = C(2k, k) / (4^k (2k + 1 +
// 2 shift)), shift 1 for theta_minus_sin's, 0 for asin x = x sum_k c_k x^(2k).
constexpr int kSeriesTerms = 40;
std::vector<dw::Num> coefficients(int shift) {
  std::vector<dw::Num> c(kSeriesTerms);
  for (int k = 0; k < kSeriesTerms; ++k) c[static_cast<std::size_t>(k)] = to_double_word(series_coefficient(k, shift));
  return c;
}

// Circles' double-word values (Circle::double_word) about one origin, in one evaluation: a small
// direct-mapped table, since a circle bounds several sides (both sides of an edge, the corners of
// trapezoids on it).
class CircleWords {
 public:
  explicit CircleWords(Point o) : origin_(o) {}
  bool get(const Circle& k, dw::Num* x, dw::Num* y, dw::Num* r) {
    Slot& s = slots_[(reinterpret_cast<std::uintptr_t>(&k) >> 4) % kSlots];
    if (s.circle != &k) {
      s.circle = &k;
      s.has = k.double_word(origin_, &s.cx, &s.cy, &s.r2);
    }
    *x = s.cx, *y = s.cy, *r = s.r2;
    return s.has;
  }

 private:
  static constexpr std::size_t kSlots = 64;
  struct Slot {
    const Circle* circle = nullptr;
    dw::Num cx, cy, r2;
    bool has = false;
  };
  Point origin_;
  Slot slots_[kSlots];
};

// An upper bound of the exact number x stands for (kGrow covers the two roundings: certified).
double upper(const dw::Num& x) { return (std::fabs(x.hi) + std::fabs(x.lo) + x.err) * dw::detail::kGrow; }

// sum_k c_k t^k for the exact t >= 0 that t stands for, t <= 2^-b with b >= 4; false otherwise. The
// terms shrink by t at least (c_k decreases), so those from the K-th on sum to below
// c_K t^K / (1 - t) <= 2 c_K 2^-bK, under 2^-110 of the first: a certified bound added to err.
bool series(const std::vector<dw::Num>& c, const dw::Num& t, dw::Num* out) {
  int e = 0;
  std::frexp(upper(t), &e);  // t < 2^e
  const int b = -e;
  if (b < 4) return false;
  const int K = (112 + b - 1) / b + 1;  // <= 30
  assert(K < kSeriesTerms);
  dw::Num f = c[static_cast<std::size_t>(K - 1)];
  for (int k = K - 2; k >= 0; --k) f = f * t + c[static_cast<std::size_t>(k)];
  f.err += std::ldexp(2 * c[static_cast<std::size_t>(K)].hi, -b * K) * dw::detail::kGrow;  // the certified tail
  *out = f;
  return true;
}

// Twice the area between the chord u -> v (about the origin of words) and its arc: r^2 (theta - sin theta), theta the
// arc's angle (at most pi: sides are x-monotone), s = sin(theta / 2) = d / (2r) for the chord d.
// - s^2 <= 2^-8: d^2 s f(s^2), theta - sin theta = 4 s^3 f(s^2) by theta_minus_sin's series,
//   every term positive (no cancellation however flat the arc), at most 15 terms.
// - above: theta = 32 asin(sin(theta / 32)), halving the angle four times by
//   sin^2(a / 2) = sin^2 a / (2 (1 + cos a)), and sin theta = 2 s cos(theta / 2), where
//   cos(theta / 2) = |m - c| / r for the chord's middle m (no cancellation near a half circle);
//   asin's series on sin^2(theta / 32) <= 2^-6 takes at most 20 terms. theta - sin theta loses
//   at most 9 of the 106 bits to cancellation (theta^2 / 6 >= 2^-9 here).
bool segment_dw(const dw::Num& ux, const dw::Num& uy, const dw::Num& vx, const dw::Num& vy, const Circle& k,
                CircleWords& words, dw::Num* out) {
  static const std::vector<dw::Num> theta_terms = coefficients(1), asin_terms = coefficients(0);
  dw::Num cx, cy, r2;
  if (!words.get(k, &cx, &cy, &r2)) return false;
  const dw::Num ex = vx - ux, ey = vy - uy;
  const dw::Num d2 = ex * ex + ey * ey;
  const dw::Num sigma = d2 / dw::scaled(r2, 2);  // s^2
  if (!dw::ok(sigma) || !(sigma.hi > 0)) return false;
  dw::Num f;
  if (upper(sigma) <= 0x1p-8) {  // picks a formula, not a bound: both are certified
    if (!series(theta_terms, sigma, &f)) return false;
    *out = d2 * dw::sqrt(sigma) * f;
    return dw::ok(*out);
  }
  const dw::Num mx = dw::scaled(ux + vx, -1) - cx, my = dw::scaled(uy + vy, -1) - cy;
  const dw::Num half_cos = dw::sqrt((mx * mx + my * my) / r2);  // cos(theta / 2)
  dw::Num h = sigma, cos_a = half_cos;  // sin^2 and cos of the angle a, from theta / 2 down
  for (int i = 0; i < 4; ++i) {
    h = h / dw::scaled(dw::exact(1) + cos_a, 1);
    if (i < 3) cos_a = dw::sqrt(dw::exact(1) - h);
  }
  if (!series(asin_terms, h, &f)) return false;
  const dw::Num theta = dw::scaled(dw::sqrt(h) * f, 5);
  *out = r2 * (theta - dw::scaled(dw::sqrt(sigma) * half_cos, 1));
  return dw::ok(*out);
}

// A side's end minus o (words' origin when words is given).
bool end_dw(const AreaEnd& e, Point o, VertexWords* words, CircleWords& circles, dw::Num* x, dw::Num* y) {
  if (!(words && e.vertex != AreaEnd::kNoVertex ? words->get(e, x, y) : e.point->double_word(o, x, y))) return false;
  if (!e.on) return true;
  if (!e.on->is_arc()) {
    const Point a = e.on->a(), b = e.on->b();
    *y = dw::line_at_x(a.x, a.y, b.x, b.y, o.x, o.y, *x);
    return dw::ok(*y);
  }
  dw::Num cx, cy, r2;
  if (!circles.get(*e.on->circle(), &cx, &cy, &r2)) return false;
  *y = dw::circle_at_x(cx, cy, r2, e.on->upper() ? 1 : -1, *x);
  return dw::ok(*y);
}

// Twice each sum, about o (words' origin when words is given), into sum[0 .. n); false when some
// side has no double-word form. With errors, each side's error bound is appended to it (in the
// order of the sides); sides i with skip[i] are left out.
bool evaluate_dw(const AreaSides& sides, int n, Point o, VertexWords* words, dw::Num* sum,
                 std::vector<double>* errors = nullptr, const std::vector<char>* skip = nullptr) {
  bool good = true;
  for (int k = 0; k < n; ++k) sum[k] = dw::exact(0);
  // Several sums: one per pattern of weights (3^n of them), each side added once, the patterns
  // into the sums at the end.
  constexpr int kPatterns = 81;
  dw::Num pattern[kPatterns];
  bool used[kPatterns] = {};
  std::size_t i = 0;
  CircleWords circles(o);
  sides([&](const AreaSide& s) {
    if (!good || (skip && (*skip)[i++])) return;
    dw::Num ux, uy, vx, vy, seg;
    if (!end_dw(s.u, o, words, circles, &ux, &uy) || !end_dw(s.v, o, words, circles, &vx, &vy) ||
        (s.circle && !segment_dw(ux, uy, vx, vy, *s.circle, circles, &seg))) {
      good = false;
      return;
    }
    dw::Num term = ux * vy - vx * uy;
    if (s.circle) term = s.ccw ? term + seg : term - seg;
    if (errors) errors->push_back(term.err);
    if (n == 1) {
      if (s.weight[0] > 0) sum[0] = sum[0] + term;
      else if (s.weight[0] < 0) sum[0] = sum[0] - term;
      return;
    }
    int p = 0;
    for (int k = n - 1; k >= 0; --k) p = 3 * p + s.weight[k] + 1;
    pattern[p] = used[p] ? pattern[p] + term : term;
    used[p] = true;
  });
  if (n > 1) {
    for (int p = 0; p < kPatterns; ++p) {
      if (!used[p]) continue;
      for (int k = 0, q = p; k < n; ++k, q /= 3) {
        if (q % 3 == 2) sum[k] = sum[k] + pattern[p];
        else if (q % 3 == 0) sum[k] = sum[k] - pattern[p];
      }
    }
  }
  return good;
}

// Half the smaller of the gaps between h and its neighbours (exact).
double half_gap(double h) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double below = std::fabs(h - std::nextafter(h, 0.0)), above = std::fabs(std::nextafter(h, h > 0 ? inf : -inf) - h);
  return std::min(below, above) / 2;
}

// The double nearest to the number s stands for, when s's bound proves it (false otherwise).
bool rounded_dw(const dw::Num& s, double* out) {
  if (s.hi == 0 && s.lo == 0 && s.err == 0) {  // no operation: a sum of no terms
    *out = 0;
    return true;
  }
  if (!dw::ok(s)) return false;
  const double h = s.hi;
  // Zero, or near the subnormals (where kAbs would dominate): left to the MPFR stages. This only
  // picks the stage; it is not a bound.
  if (!(std::fabs(h) > 0x1p-960)) return false;  // picks a stage, not a bound (certified either way)
  // Closer to h than half the smaller gap to its neighbours: rounds to h (no tie).
  if (!((std::fabs(s.lo) + s.err) * dw::detail::kGrow < half_gap(h))) return false;  // (kGrow: certified)
  *out = h;
  return true;
}

thread_local AreaStages stages_used = AreaStages::All;
thread_local AreaStageCounts counts;

// The mixed stage, for sums the double-word stage (about origin d) left undecided because a few
// sides' bounds are wide (a crossing of nearly tangent curves, a corner where an arc is nearly
// vertical): those sides in MPFR from their exact values, the others' double-word sum as an
// interval beside them. A side is exact here when its bound exceeds its share of a quarter of
// the smallest half-gap among the undecided sums; when more than an eighth of the sides are (a
// sum far smaller than its terms), the MPFR stages take the whole region instead.
void mixed_stage(const AreaSides& sides, int n, Point d, VertexWords* words, const dw::Num* twice,
                 const std::vector<double>& errors, bool* decided, double* out, int& left) {
  double target = std::numeric_limits<double>::infinity();  // in units of twice the area
  for (int k = 0; k < n; ++k) {
    if (decided[k]) continue;
    if (!dw::ok(twice[k]) || !(std::fabs(twice[k].hi) > 0x1p-900)) return;  // picks a stage, not a bound (certified)
    target = std::min(target, half_gap(twice[k].hi) / 4);
  }
  const double share = target / static_cast<double>(errors.size());
  std::vector<char> exact_side(errors.size());
  std::size_t count = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) count += (exact_side[i] = errors[i] > share ? 1 : 0);
  if (count == 0 || count > errors.size() / 8 + 4) return;
  dw::Num rest[4];  // twice the sums of the other sides
  if (!evaluate_dw(sides, n, d, words, rest, nullptr, &exact_side)) return;
  const AreaSides chosen = [&](const AreaSideSink& sink) {
    std::size_t i = 0;
    sides([&](const AreaSide& s) {
      if (exact_side[i++]) sink(s);
    });
  };
  for (int level = 0; level < 2 && left > 0; ++level) {
    Registers& g = registers(level);
    evaluate(g, chosen, n, d, Mode::Exact);
    for (int k = 0; k < n; ++k) {
      if (decided[k]) continue;
      Big& r = g.sum[k];
      // r + rest / 2, rest within [hi + lo - err, hi + lo + err], rounded outwards.
      mpfr_set_d(g.t, rest[k].hi, MPFR_RNDD);
      mpfr_add_d(g.t, g.t, rest[k].lo, MPFR_RNDD);
      mpfr_sub_d(g.t, g.t, rest[k].err, MPFR_RNDD);
      mpfr_div_2ui(g.t, g.t, 1, MPFR_RNDD);
      mpfr_add(r.lo, r.lo, g.t, MPFR_RNDD);
      mpfr_set_d(g.u, rest[k].hi, MPFR_RNDU);
      mpfr_add_d(g.u, g.u, rest[k].lo, MPFR_RNDU);
      mpfr_add_d(g.u, g.u, rest[k].err, MPFR_RNDU);
      mpfr_div_2ui(g.u, g.u, 1, MPFR_RNDU);
      mpfr_add(r.hi, r.hi, g.u, MPFR_RNDU);
      const double lo = mpfr_get_d(r.lo, MPFR_RNDN), hi = mpfr_get_d(r.hi, MPFR_RNDN);
      if (lo != hi) continue;  // both ends round to it: the exact value does too
      out[k] = lo;
      decided[k] = true;
      --left;
      ++counts.mixed;
    }
  }
}

}  // namespace

void set_area_stages(AreaStages stages) { stages_used = stages; }
AreaStageCounts area_stage_counts() { return counts; }

VertexWords::VertexWords(const Arrangement& a)
    : entries_(static_cast<Entry*>(std::calloc(a.number_of_vertices() + 1, sizeof(Entry)))) {
  static_assert(std::is_trivially_copyable_v<Entry>);
  if (!entries_) throw std::bad_alloc();
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (std::uint32_t v = 0; v < a.number_of_vertices(); ++v) {
    const Point p = a.vertex(VertexId(v)).point.approx();
    if (v == 0 || p.x < x0) x0 = p.x;
    if (v == 0 || p.x > x1) x1 = p.x;
    if (v == 0 || p.y < y0) y0 = p.y;
    if (v == 0 || p.y > y1) y1 = p.y;
  }
  origin_ = {x0 / 2 + x1 / 2, y0 / 2 + y1 / 2};
}

bool VertexWords::get(const AreaEnd& e, dw::Num* x, dw::Num* y) {
  if (e.point->is_double()) return e.point->double_word(origin_, x, y);  // (exact, two additions)
  Entry& k = entries_[e.vertex];
  if (k.state == 0) k.state = e.point->double_word(origin_, &k.x, &k.y) ? 1 : -1;
  *x = k.x;
  *y = k.y;
  return k.state > 0;
}

void certified_cycle_areas(std::size_t cycles, const std::function<void(std::size_t, const AreaSideSink&)>& sides,
                           const std::vector<std::uint32_t>& group_of, std::size_t groups, VertexWords* words,
                           double* cycle_out, double* group_out) {
  const bool use_dw = stages_used == AreaStages::All && words != nullptr;
  std::vector<dw::Num> total(groups, dw::exact(0));
  std::vector<char> total_ok(groups, use_dw ? 1 : 0);
  for (std::size_t i = 0; i < cycles; ++i) {
    const AreaSides one = [&](const AreaSideSink& sink) { sides(i, sink); };
    dw::Num twice;
    double v = 0;
    const bool ok = use_dw && evaluate_dw(one, 1, words->origin(), words, &twice);
    if (ok && rounded_dw(dw::scaled(twice, -1), &v)) {
      cycle_out[i] = v;
      ++counts.double_word;
    } else {
      cycle_out[i] = certified_area(one, words);
    }
    const std::uint32_t g = group_of[i];
    if (ok) total[g] = total[g] + twice;
    else total_ok[g] = 0;
  }
  for (std::size_t g = 0; g < groups; ++g) {
    double v = 0;
    if (total_ok[g] && rounded_dw(dw::scaled(total[g], -1), &v)) {
      group_out[g] = v;
      ++counts.double_word;
      continue;
    }
    group_out[g] = certified_area(
        [&](const AreaSideSink& sink) {
          for (std::size_t i = 0; i < cycles; ++i)
            if (group_of[i] == g) sides(i, sink);
        },
        words);
  }
}

double certified_area(const AreaSides& sides, VertexWords* words) {
  double out = 0;
  certified_areas(sides, 1, &out, words);
  return out;
}

void certified_areas(const AreaSides& sides, int n, double* out, VertexWords* words) {
  assert(n >= 1 && n <= 4);
  bool decided[4] = {false, false, false, false};
  int left = n;
  const auto settle = [&](int k, double v, long& counter) {
    out[k] = v;
    decided[k] = true;
    --left;
    ++counter;
  };
  // The double-word stage about origin d (words' when w is given): each sum's rounding decided by
  // its bound, or left to what follows. twice and errors keep what the mixed stage needs.
  const bool use_dw = stages_used == AreaStages::All;
  thread_local std::vector<double> errors;
  dw::Num twice[4];
  Point d{0, 0};
  VertexWords* dw_words = nullptr;
  const auto double_words = [&](Point origin, VertexWords* w) {
    errors.clear();
    d = origin;
    dw_words = w;
    if (!evaluate_dw(sides, n, origin, w, twice, &errors)) return false;
    for (int k = 0; k < n; ++k) {
      double v = 0;
      if (!decided[k] && rounded_dw(dw::scaled(twice[k], -1), &v)) settle(k, v, counts.double_word);
    }
    return true;
  };
  bool has_form = true;  // every side has a double-word form
  if (use_dw && words) has_form = double_words(words->origin(), words);
  if (left == 0) return;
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
  if (!any) {
    for (int k = 0; k < n; ++k) out[k] = 0;
    return;
  }
  // About the region's own first point: its terms as small as they can be.
  if (use_dw && has_form) has_form = double_words(o, nullptr);
  if (left == 0) return;
  if (use_dw && has_form) mixed_stage(sides, n, d, dw_words, twice, errors, decided, out, left);
  if (left == 0) return;
  bool try_enclosures = false;
  for (int k = 0; k < n; ++k) try_enclosures = try_enclosures || !(spread > 0x1p-50 * std::fabs(area[k]));  // a cost heuristic, not a bound: every stage is certified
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
        ++counts.multiple_precision;
      }
    }
  }
}

AreaSide halfedge_side(const Arrangement& a, HalfedgeId h) {
  const Arrangement::Edge& e = a.edge(Arrangement::edge_of(h));
  const bool ltr = Arrangement::is_left_to_right(h);
  const Arrangement::Support& s = a.support(e.support);
  AreaSide side;
  side.u.vertex = (ltr ? e.left : e.right).index;
  side.v.vertex = (ltr ? e.right : e.left).index;
  side.u.point = &a.vertex(VertexId(side.u.vertex)).point;
  side.v.point = &a.vertex(VertexId(side.v.vertex)).point;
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
