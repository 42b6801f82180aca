// Areas against closed forms evaluated here in MPFR at high precision, on near-degenerate
// families: reported areas are the exact value rounded to the nearest double (at worst a double
// next to it), whatever the scale or translation.
#include <catch2/catch.hpp>

#include <mpfr.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/arrangement/region.hpp>

#include "arrangement_families.hpp"

using namespace arcsweep;

namespace {

// An MPFR number at 4096 bits (enough for every closed form below), RAII.
struct Real {
  mpfr_t v;
  Real() { mpfr_init2(v, 4096); }
  explicit Real(double d) : Real() { mpfr_set_d(v, d, MPFR_RNDN); }
  ~Real() { mpfr_clear(v); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  double nearest() const { return mpfr_get_d(v, MPFR_RNDN); }
};

// Whether got is the double nearest to the exact value, or a double next to it (faithful).
bool faithful(double got, const Real& exact) {
  const double n = exact.nearest();
  if (got == n) return true;
  return got == std::nextafter(n, std::numeric_limits<double>::infinity()) ||
         got == std::nextafter(n, -std::numeric_limits<double>::infinity());
}

// The lens of two circles of radius r whose centres are d apart:
// 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2).
void lens(Real& out, double r, double d) {
  Real t, u, w;
  mpfr_set_d(t.v, d, MPFR_RNDN);
  mpfr_div_d(t.v, t.v, 2 * r, MPFR_RNDN);  // d / 2r (exact: 2r is a power of two times r)
  mpfr_acos(t.v, t.v, MPFR_RNDN);
  mpfr_set_d(u.v, r, MPFR_RNDN);
  mpfr_sqr(u.v, u.v, MPFR_RNDN);
  mpfr_mul(t.v, t.v, u.v, MPFR_RNDN);
  mpfr_mul_2ui(t.v, t.v, 1, MPFR_RNDN);  // 2 r^2 acos
  mpfr_mul_2ui(u.v, u.v, 2, MPFR_RNDN);  // 4 r^2
  mpfr_set_d(w.v, d, MPFR_RNDN);
  mpfr_sqr(w.v, w.v, MPFR_RNDN);
  mpfr_sub(u.v, u.v, w.v, MPFR_RNDN);
  mpfr_sqrt(u.v, u.v, MPFR_RNDN);
  mpfr_mul_d(u.v, u.v, d / 2, MPFR_RNDN);
  mpfr_sub(out.v, t.v, u.v, MPFR_RNDN);
}

// pi r^2
void disk(Real& out, double r) {
  mpfr_const_pi(out.v, MPFR_RNDN);
  Real s(r);
  mpfr_sqr(s.v, s.v, MPFR_RNDN);
  mpfr_mul(out.v, out.v, s.v, MPFR_RNDN);
}

Arrangement arrange(const std::vector<CurveRecord>& c) { return build_arrangement(c).value(); }

}  // namespace

TEST_CASE("areas: two equal circles whose centres are 2^-k apart, both directions, both rules", "[areas]") {
  for (const double r : {1.0, 1000.0, 1e10}) {
    for (int k = 10; k <= 52; k += 3) {
      const double d = std::ldexp(1.0, -k);
      for (const bool vertical : {false, true}) {
        INFO("r " << r << " d 2^-" << k << (vertical ? " vertical" : " horizontal"));
        const Arrangement a =
            arrange({CircleRecord{{0, 0}, r}, CircleRecord{vertical ? Point{0, d} : Point{d, 0}, r}});
        Real l, pi_r2, nonzero, evenodd;
        lens(l, r, d);
        disk(pi_r2, r);
        mpfr_mul_2ui(nonzero.v, pi_r2.v, 1, MPFR_RNDN);
        mpfr_sub(nonzero.v, nonzero.v, l.v, MPFR_RNDN);  // 2 pi r^2 - lens
        mpfr_sub(evenodd.v, nonzero.v, l.v, MPFR_RNDN);  // 2 pi r^2 - 2 lens: the two crescents
        CHECK(faithful(a.filled_area(FillRule::NonZero).value(), nonzero));
        CHECK(faithful(a.filled_area(FillRule::EvenOdd).value(), evenodd));
        // The face whose winding is 2 is the lens.
        for (std::uint32_t f = 1; f < a.number_of_faces(); ++f)
          if (a.face(FaceId(f)).winding == 2) CHECK(faithful(a.face_area(FaceId(f)), l));
      }
    }
  }
}

TEST_CASE("areas: nested circles one ulp apart in radius", "[areas]") {
  for (const double r : {1.0, 3.0, 1e-10, 1e10}) {
    const double s = std::nextafter(r, 2 * r);
    INFO("r " << r);
    const Arrangement a = arrange({CircleRecord{{0, 0}, r}, CircleRecord{{0, 0}, s}});
    Real ring, inner;
    disk(ring, s);
    disk(inner, r);
    mpfr_sub(ring.v, ring.v, inner.v, MPFR_RNDN);
    CHECK(faithful(a.filled_area(FillRule::EvenOdd).value(), ring));
  }
}

TEST_CASE("areas: a bow tie translated by 2^k and scaled by 2^k", "[areas]") {
  // (0,0) -> (3,3) -> (3,0) -> (0,2): crossing at (6/5, 6/5); triangles of area 1.2 (winding +1)
  // and 2.7 (winding -1, clockwise); even-odd 3.9.
  const auto bow_tie = [](double scale, double shift) {
    const Point p[4] = {{0, 0}, {3, 3}, {3, 0}, {0, 2}};
    std::vector<CurveRecord> c;
    for (int i = 0; i < 4; ++i) {
      const Point u = p[i], v = p[(i + 1) % 4];
      c.push_back(Segment{{u.x * scale + shift, u.y * scale + shift}, {v.x * scale + shift, v.y * scale + shift}});
    }
    return c;
  };
  for (int k = 0; k <= 60; k += 2) {
    // Below 2^50 the shape moves as it is; beyond, it is scaled by 2^(k - 48) as well, so that
    // its corners stay doubles.
    const double scale = k <= 50 ? 1 : std::ldexp(1.0, k - 48);
    INFO("translated by 2^" << k);
    const Arrangement a = arrange(bow_tie(scale, std::ldexp(1.0, k)));
    const double s2 = scale * scale;
    CHECK(a.filled_area(FillRule::EvenOdd).value() == 3.9 * s2);  // RN(3.9) * 4^j is RN(3.9 4^j)
    CHECK(a.filled_area(FillRule::Positive).value() == 1.2 * s2);
    CHECK(a.filled_area(FillRule::Negative).value() == 2.7 * s2);
    const Decomposition d = decompose(a, FillRule::EvenOdd).value();
    CHECK(total_area(a, d) == 3.9 * s2);
  }
  for (int k = -1000; k <= 1000; k += 37) {
    INFO("scaled by 2^" << k);
    const Arrangement a = arrange(bow_tie(std::ldexp(1.0, k), 0));
    const double got = a.filled_area(FillRule::EvenOdd).value();
    // 3.9 * 4^k: the double nearest, +infinity beyond the largest double, and near or below the
    // smallest normal the nearest subnormal (ldexp rounds once more there: allow its neighbour).
    Real exact;
    mpfr_set_ui(exact.v, 39, MPFR_RNDN);
    mpfr_div_ui(exact.v, exact.v, 10, MPFR_RNDN);
    mpfr_mul_2si(exact.v, exact.v, 2 * k, MPFR_RNDN);
    if (2 * k > 1024) {
      CHECK(got == std::numeric_limits<double>::infinity());
    } else {
      CHECK(faithful(got, exact));
      if (2 * k > -1020) CHECK(got == std::ldexp(3.9, 2 * k));
    }
  }
}

TEST_CASE("areas: subnormal and huge coordinates", "[areas]") {
  const auto square = [](double s) {
    return std::vector<CurveRecord>{Segment{{0, 0}, {s, 0}}, Segment{{s, 0}, {s, s}}, Segment{{s, s}, {0, s}},
                                    Segment{{0, s}, {0, 0}}};
  };
  // Side 2^-537: area 2^-1074, the smallest subnormal; side 2^-538: 2^-1076, nearest double 0.
  CHECK(arrange(square(std::ldexp(1.0, -537))).filled_area(FillRule::NonZero).value() == std::ldexp(1.0, -1074));
  CHECK(arrange(square(std::ldexp(1.0, -538))).filled_area(FillRule::NonZero).value() == 0);
  // Side 2^600: area 2^1200, beyond the largest double.
  const Arrangement huge = arrange(square(std::ldexp(1.0, 600)));
  CHECK(huge.filled_area(FillRule::NonZero).value() == std::numeric_limits<double>::infinity());
  CHECK(huge.face_area(FaceId(1)) == std::numeric_limits<double>::infinity());
}

TEST_CASE("areas: a flat lens (an arc of sagitta h over a unit chord) down to 1e-300", "[areas]") {
  for (const double h : {1e-3, 1e-9, 1e-100, 1e-300}) {
    INFO("h " << h);
    // The arc through (0,0), (1/2, h), (1,0), closed by the chord back: the circular segment of a
    // circle of radius r = (1/4 + h^2) / 2h: r^2 (theta - sin theta) / 2, theta = 2 asin(1 / 2r).
    const Arrangement a = arrange({ArcRecord{{1, 0}, {0.5, h}, {0, 0}}, Segment{{0, 0}, {1, 0}}});
    Real r, theta, s, area;
    mpfr_set_d(r.v, h, MPFR_RNDN);
    mpfr_sqr(r.v, r.v, MPFR_RNDN);
    mpfr_add_d(r.v, r.v, 0.25, MPFR_RNDN);
    Real h2(2 * h);
    mpfr_div(r.v, r.v, h2.v, MPFR_RNDN);
    mpfr_ui_div(theta.v, 1, r.v, MPFR_RNDN);
    mpfr_div_2ui(theta.v, theta.v, 1, MPFR_RNDN);
    mpfr_asin(theta.v, theta.v, MPFR_RNDN);
    mpfr_mul_2ui(theta.v, theta.v, 1, MPFR_RNDN);
    mpfr_sin(s.v, theta.v, MPFR_RNDN);
    mpfr_sub(area.v, theta.v, s.v, MPFR_RNDN);
    mpfr_sqr(r.v, r.v, MPFR_RNDN);
    mpfr_mul(area.v, area.v, r.v, MPFR_RNDN);
    mpfr_div_2ui(area.v, area.v, 1, MPFR_RNDN);
    CHECK(faithful(a.filled_area(FillRule::NonZero).value(), area));
    const Decomposition d = decompose(a, FillRule::NonZero).value();
    CHECK(faithful(total_area(a, d), area));
  }
}

TEST_CASE("areas: exact under scaling by powers of two; the pieces' sum is the faces'", "[areas]") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const std::vector<CurveRecord> c = families::closed_arc_paths(6, 5, seed, 100, 40);
    const Arrangement a = arrange(c);
    const double base = a.filled_area(FillRule::NonZero).value();
    const Decomposition d = decompose(a, FillRule::NonZero).value();
    CHECK(total_area(a, d) == base);  // both the exact value, rounded
    for (const int k : {-300, -7, 5, 200}) {
      INFO("seed " << seed << " scale 2^" << k);
      CHECK(arrange(families::scaled(c, k)).filled_area(FillRule::NonZero).value() == std::ldexp(base, 2 * k));
    }
  }
}
