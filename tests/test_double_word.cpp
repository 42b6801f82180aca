// The double-word stage of areas (kernel/double_word.hpp): every operation's error bound holds
// against the exact result computed here in MPFR, on random and cancelling operands that carry
// errors of their own; every point's and circle's double-word form is within its bound of the
// exact value; and areas decided by that stage are bit for bit those of the MPFR stages.
#include <catch2/catch.hpp>

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/double_word.hpp>

#include "arrangement_families.hpp"
#include "certified_area.hpp"

using namespace arcsweep;
using namespace families;

namespace {

// An MPFR number at 2048 bits (every exact value below fits: sums and products of a few double
// words, quotients and roots rounded far below the bounds tested), RAII.
struct Big {
  mpfr_t v;
  Big() { mpfr_init2(v, 2048); }
  ~Big() { mpfr_clear(v); }
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;
};

void set(Big& b, const dw::Num& x) {  // hi + lo, exactly
  mpfr_set_d(b.v, x.hi, MPFR_RNDN);
  mpfr_add_d(b.v, b.v, x.lo, MPFR_RNDN);
}

// Whether |exact - x| <= x.err.
bool within(const Big& exact, const dw::Num& x) {
  Big d;
  set(d, x);
  mpfr_sub(d.v, d.v, exact.v, MPFR_RNDN);
  mpfr_abs(d.v, d.v, MPFR_RNDN);
  return mpfr_cmp_d(d.v, x.err) <= 0;
}

// The exact value of a RootPoint's coordinate, ax + bx sqrt(c).
void exact_coordinate(Big& out, const Rational& a, const Rational& b, const Rational& c) {
  Big r, t;
  mpfr_set_q(out.v, a.get_mpq_t(), MPFR_RNDN);
  mpfr_set_q(r.v, c.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(r.v, r.v, MPFR_RNDN);
  mpfr_set_q(t.v, b.get_mpq_t(), MPFR_RNDN);
  mpfr_mul(t.v, t.v, r.v, MPFR_RNDN);
  mpfr_add(out.v, out.v, t.v, MPFR_RNDN);
}

using Rng = std::mt19937_64;

// A random double word of magnitude about 2^e, carrying an error of its own, and the exact number
// it stands for (within that error).
dw::Num operand(Rng& rng, int e, Big& exact) {
  std::uniform_real_distribution<double> unit(-1, 1);
  dw::Num x = dw::exact(std::ldexp(unit(rng), e)) + dw::exact(std::ldexp(unit(rng), e - 60));
  x.err = std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? 0 : std::ldexp(std::fabs(unit(rng)), e - 100);
  set(exact, x);
  Big d;
  mpfr_set_d(d.v, x.err * unit(rng), MPFR_RNDN);
  mpfr_add(exact.v, exact.v, d.v, MPFR_RNDN);
  return x;
}

}  // namespace

TEST_CASE("double words: every operation's bound holds against the exact result", "[areas][double-word]") {
  Rng rng(20261223);
  std::uniform_int_distribution<int> exponent(-40, 40);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    Big X, Y, Z;
    const dw::Num x = operand(rng, exponent(rng), X);
    dw::Num y = operand(rng, exponent(rng), Y);
    if (i % 4 == 0) {  // cancelling: y close to -x
      y = -x + dw::exact(std::ldexp(x.hi, -70 - i % 30));
      y.err = x.err;
      set(Y, y);
    }
    INFO("x " << x.hi << " + " << x.lo << " +- " << x.err << ", y " << y.hi << " + " << y.lo << " +- " << y.err);
    mpfr_add(Z.v, X.v, Y.v, MPFR_RNDN);
    CHECK(within(Z, x + y));
    mpfr_sub(Z.v, X.v, Y.v, MPFR_RNDN);
    CHECK(within(Z, x - y));
    mpfr_mul(Z.v, X.v, Y.v, MPFR_RNDN);
    CHECK(within(Z, x * y));
    const dw::Num q = x / y;
    if (dw::ok(q)) {
      mpfr_div(Z.v, X.v, Y.v, MPFR_RNDN);
      CHECK(within(Z, q));
    }
    mpfr_abs(X.v, X.v, MPFR_RNDN);
    const dw::Num ax = x.hi < 0 ? -x : x;
    if (mpfr_sgn(X.v) >= 0) {
      const dw::Num r = dw::sqrt(ax);
      REQUIRE(dw::ok(r));
      mpfr_sqrt(Z.v, X.v, MPFR_RNDN);
      CHECK(within(Z, r));
    }
    ++checked;
  }
  // Square roots near 0, where the exact radicand may be 0 while the value held is not.
  for (int k = 0; k < 200; ++k) {
    dw::Num x = dw::exact(std::ldexp(1.0, -k));
    x.err = std::ldexp(1.0, -k / 2);
    for (const double t : {0.0, 0.5, 1.0}) {
      Big X, Z, d;
      set(X, x);
      mpfr_set_d(d.v, x.err * t, MPFR_RNDN);
      mpfr_sub(X.v, X.v, d.v, MPFR_RNDN);
      if (mpfr_sgn(X.v) < 0) mpfr_set_zero(X.v, 1);
      mpfr_sqrt(Z.v, X.v, MPFR_RNDN);
      CHECK(within(Z, dw::sqrt(x)));
    }
  }
  CHECK(checked == 20000);
}

TEST_CASE("double words: every vertex and circle of random arrangements within its bound", "[areas][double-word]") {
  long with_form = 0, constructed = 0;
  for (const unsigned seed : {1u, 2u, 3u}) {
    for (const auto& input : {random_segments(60, seed), random_arcs(40, seed), mixed(60, seed), grid_circles(40, seed, 6, 3),
                              closed_arc_paths(20, 5, seed)}) {
      const Arrangement a = build_arrangement(input).value();
      for (std::uint32_t v = 0; v < a.number_of_vertices(); ++v) {
        const RootPoint& p = a.vertex(VertexId(v)).point;
        const Point o{std::ldexp(std::round(p.approx().x), 0) + 0.25, -3.5};  // any double point
        dw::Num x, y;
        if (!p.double_word(o, &x, &y)) continue;
        ++with_form;
        if (!p.is_double()) ++constructed;
        const RootPoint::Exact e = p.exact();
        Big X, Y, O;
        exact_coordinate(X, e.ax, e.bx, e.c);
        exact_coordinate(Y, e.ay, e.by, e.c);
        mpfr_set_d(O.v, o.x, MPFR_RNDN);
        mpfr_sub(X.v, X.v, O.v, MPFR_RNDN);
        mpfr_set_d(O.v, o.y, MPFR_RNDN);
        mpfr_sub(Y.v, Y.v, O.v, MPFR_RNDN);
        INFO("vertex " << v << " " << p.to_string());
        CHECK(within(X, x));
        CHECK(within(Y, y));
      }
    }
  }
  CHECK(constructed > 1000);  // crossings of every kind were checked, not only input points
  CHECK(with_form > constructed);
  // Circles through three points and circles given by centre and radius.
  Rng rng(7);
  std::uniform_real_distribution<double> coordinate(-1000, 1000);
  for (int i = 0; i < 2000; ++i) {
    const Point a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)}, c{coordinate(rng), coordinate(rng)};
    const Circle k = i % 2 ? Circle::through(a, b, c) : Circle(a, std::fabs(b.x) + 1);
    const Point o{c.x, b.y};
    dw::Num cx, cy, r2;
    REQUIRE(k.double_word(o, &cx, &cy, &r2));
    Big X, Y, R, O;
    mpfr_set_q(X.v, k.cx().get_mpq_t(), MPFR_RNDN);
    mpfr_sub_d(X.v, X.v, o.x, MPFR_RNDN);
    mpfr_set_q(Y.v, k.cy().get_mpq_t(), MPFR_RNDN);
    mpfr_sub_d(Y.v, Y.v, o.y, MPFR_RNDN);
    mpfr_set_q(R.v, k.r2().get_mpq_t(), MPFR_RNDN);
    CHECK(within(X, cx));
    CHECK(within(Y, cy));
    CHECK(within(R, r2));
  }
}

TEST_CASE("double words: areas decided by the double-word stage equal the MPFR stages' bit for bit", "[areas][double-word]") {
  // A new arrangement each time: face and filled areas are computed once per arrangement.
  const auto areas = [](const std::vector<CurveRecord>& input, detail::AreaStages stages, long* decided_dw) {
    const Arrangement a = build_arrangement(input).value();
    detail::set_area_stages(stages);
    const long before = detail::area_stage_counts().double_word;
    std::vector<double> out;
    for (std::uint32_t f = 1; f < a.number_of_faces(); ++f) out.push_back(a.face_area(FaceId(f)));
    if (a.closed())
      for (const FillRule r : {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive, FillRule::Negative})
        out.push_back(a.filled_area(r).value());
    const Result<Decomposition> d = decompose(a, FillRule::EvenOdd);
    if (d) out.push_back(total_area(a, *d));
    *decided_dw += detail::area_stage_counts().double_word - before;
    detail::set_area_stages(detail::AreaStages::All);
    return out;
  };
  long by_dw = 0, unused = 0, compared = 0;
  for (const unsigned seed : {4u, 5u}) {
    for (const auto& input : {closed_polygons(30, 6, seed), closed_arc_paths(20, 5, seed), scaled(closed_arc_paths(10, 4, seed), -300),
                              translated(closed_polygons(20, 5, seed), 40), grid_circles(30, seed, 5, 2), random_arcs(30, seed)}) {
      const std::vector<double> fast = areas(input, detail::AreaStages::All, &by_dw);
      const std::vector<double> slow = areas(input, detail::AreaStages::MultiplePrecisionOnly, &unused);
      REQUIRE(fast.size() == slow.size());
      for (std::size_t i = 0; i < fast.size(); ++i) {
        INFO("area " << i);
        CHECK(fast[i] == slow[i]);  // both exact, rounded to nearest (NaN never occurs)
      }
      compared += static_cast<long>(fast.size());
    }
  }
  CHECK(unused == 0);
  CHECK(by_dw > compared / 2);  // the double-word stage decided most of them
}
