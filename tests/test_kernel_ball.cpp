// Ball (kernel/src/ball.hpp), the midpoint-radius arithmetic of the circle constructions: every
// operation's result encloses the exact result of the same operation on exact values anywhere in
// its operands (subnormal to huge magnitudes, cancellation, wide radii), without being loose; and
// the constructions that use it (circles through three points, whose enclosures are not exact)
// enclose their exact crossings.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/one_root.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "../kernel/src/ball.hpp"  // white box: the arithmetic itself
#include "kernel_test_util.hpp"

using namespace arcsweep;
using arcsweep::detail::Ball;
using testutil::any_double;
using testutil::Rng;

namespace {

Rational exact(double d) { return Rational(d); }

// Whether q lies in b. A ball that is not finite claims nothing (the constructions then defer).
bool holds(const Ball& b, const Rational& q) {
  if (!detail::finite(b)) return true;
  return exact(b.m) - exact(b.r) <= q && q <= exact(b.m) + exact(b.r);
}

// Exact values inside b: both ends, the middle and an inner point.
std::vector<Rational> inside(const Ball& b) {
  const Rational m = exact(b.m), r = exact(b.r);
  return {m - r, m + r, m, m + r * Rational(3) / Rational(7)};
}

Ball random_ball(Rng& rng) {
  std::uniform_int_distribution<int> kind(0, 4), shift(1, 60);
  const double m = any_double(rng);
  switch (kind(rng)) {
    case 0: return detail::ball(m);                                // exact
    case 1: return {m, std::ldexp(std::fabs(m), -shift(rng))};     // relative width 2^-1 .. 2^-60
    case 2: return {m, std::ldexp(1.0, -1074 + shift(rng) / 4)};   // subnormal width
    case 3: return {m, std::fabs(any_double(rng))};                // anything
    default: return {m, std::fabs(m) * 0.999};                     // nearly reaching zero
  }
}

}  // namespace

TEST_CASE("ball operations enclose the exact results of their operands' values", "[kernel][ball]") {
  Rng rng(20261217);
  int checked = 0, divisions = 0, roots = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const Ball a = random_ball(rng), b = random_ball(rng);
    const Ball sum = a + b, diff = a - b, prod = a * b, sq = square(a), quot = a / b, root = sqrt(a);
    const Interval as_interval = detail::to_interval(a);
    for (const Rational& x : inside(a)) {
      if (detail::finite(a)) {
        CHECK(Rational(as_interval.lo()) <= x);
        CHECK(x <= Rational(as_interval.hi()));
      }
      CHECK(holds(sq, x * x));
      if (detail::finite(root)) {  // only for a surely positive a
        REQUIRE(sgn(x) > 0);
        const Rational lo = exact(root.m) - exact(root.r), hi = exact(root.m) + exact(root.r);
        CHECK((sgn(lo) <= 0 || lo * lo <= x));
        CHECK(x <= hi * hi);
        ++roots;
      }
      for (const Rational& y : inside(b)) {
        CHECK(holds(sum, x + y));
        CHECK(holds(diff, x - y));
        CHECK(holds(prod, x * y));
        if (detail::finite(quot)) {  // only for a surely nonzero, finite b
          REQUIRE(sgn(y) != 0);
          CHECK(holds(quot, x / y));
          ++divisions;
        }
        ++checked;
      }
    }
  }
  CHECK(checked > 50000);
  CHECK(divisions > 20000);
  CHECK(roots > 5000);
}

TEST_CASE("ball operations on exact doubles are a few units in the last place wide", "[kernel][ball]") {
  // Not loose: on exact inputs of moderate size each result's radius is about 2^-52 of it.
  Rng rng(20261218);
  std::uniform_real_distribution<double> u(-1000, 1000);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Ball a = detail::ball(u(rng)), b = detail::ball(u(rng) + 2000);  // b far from zero
    for (const Ball& c : {a + b, a - b, a * b, square(a), a / b, sqrt(b)}) {
      CHECK(c.r <= std::ldexp(std::fabs(c.m), -51) + 1e-300);
      ++checked;
    }
  }
  CHECK(checked == 120000);
}

TEST_CASE("crossings of circles through three points lie in their first enclosures", "[kernel][ball][constructions]") {
  // Such circles have enclosures, not exact doubles, so the candidates run in balls. The exact
  // crossing (computed after the enclosures were read) must lie in them: generic circles, circles
  // through grid points, and huge circles through nearly collinear points.
  Rng rng(20261219);
  std::uniform_real_distribution<double> u(-100, 100), tiny(-1e-6, 1e-6);
  std::uniform_int_distribution<int> grid(-6, 6), kind(0, 2);
  const auto circle = [&]() -> std::shared_ptr<const Circle> {
    for (;;) {
      const int k = kind(rng);
      Point a, b, c;
      if (k == 0) {
        a = {u(rng), u(rng)}, b = {u(rng), u(rng)}, c = {u(rng), u(rng)};
      } else if (k == 1) {
        a = {double(grid(rng)), double(grid(rng))}, b = {double(grid(rng)), double(grid(rng))},
        c = {double(grid(rng)), double(grid(rng))};
      } else {
        a = {u(rng), u(rng)}, b = {u(rng), u(rng)};
        c = {(a.x + b.x) / 2 + tiny(rng), (a.y + b.y) / 2 + tiny(rng)};
      }
      if (orientation(a, b, c) == Sign::Zero) continue;
      return std::make_shared<const Circle>(Circle::through(a, b, c));
    }
  };
  const auto in = [](const Interval& e, const OneRoot& v) {
    return compare(OneRoot(Rational(e.lo())), v) != Comparison::Larger && compare(v, OneRoot(Rational(e.hi()))) != Comparison::Larger;
  };
  int points = 0, inexact_circles = 0, line_points = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const auto c1 = circle(), c2 = circle();
    inexact_circles += !c1->cx_approx().is_point() || !c1->r2_approx().is_point();
    if (*c1 == *c2) continue;
    for (const auto& r : intersect(c1, c2).points) {
      const Interval ex = r.point.x_approx(), ey = r.point.y_approx();  // before the exact value
      CHECK(in(ex, r.point.x()));
      CHECK(in(ey, r.point.y()));
      ++points;
    }
    const Point a{u(rng), u(rng)};
    const Point b = trial % 4 == 0 ? Point{a.x, u(rng)} : Point{u(rng), u(rng)};  // vertical lines too
    if (a == b) continue;
    for (const auto& r : intersect_line(a, b, c1)) {
      const Interval ex = r.point.x_approx(), ey = r.point.y_approx();
      CHECK(in(ex, r.point.x()));
      CHECK(in(ey, r.point.y()));
      if (a.x == b.x) CHECK((ex.is_point() && ex.lo() == a.x));  // a vertical line's x stays exact
      ++line_points;
    }
  }
  CHECK(inexact_circles > 1000);
  CHECK(points > 1000);
  CHECK(line_points > 1000);
}

TEST_CASE("crossings and extreme points of three-point circles: a second stage from the exact circles",
          "[kernel][ball][constructions]") {
  // Their tight boxes (Recipe::tighter: the candidates again from the enclosures of the circles'
  // exact values) contain the exact point; for large, nearly tangent circles they are far narrower
  // than the first enclosures and decide comparisons those cannot, without exact arithmetic.
  Rng rng(20261220);
  std::uniform_real_distribution<double> u(-100, 100), tiny(-1e-5, 1e-5);
  const auto huge_circle = [&] {  // through two points and one near their middle: a large radius
    for (;;) {
      const Point a{u(rng), u(rng)}, b{u(rng), u(rng)};
      const Point c{(a.x + b.x) / 2 + tiny(rng), (a.y + b.y) / 2 + tiny(rng)};
      if (orientation(a, b, c) != Sign::Zero) return std::make_shared<const Circle>(Circle::through(a, b, c));
    }
  };
  const auto in_box = [](long double lo, long double hi, const OneRoot& v) {
    return compare(OneRoot(Rational(double(lo))), v) != Comparison::Larger && compare(v, OneRoot(Rational(double(hi)))) != Comparison::Larger;
  };
  int boxes = 0, much_narrower = 0, decided = 0, extremes = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto c1 = huge_circle(), c2 = huge_circle();
    std::vector<RootPoint> points;
    for (const auto& r : intersect(c1, c2).points) points.push_back(r.point);
    const std::size_t crossings = points.size();
    if (trial % 10 == 0) {
      points.push_back(c1->leftmost());
      points.push_back(c2->rightmost());
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const RootPoint& p = points[i];
      const Interval ex = p.x_approx();
      RootPoint::TightBox box;
      if (p.is_double() || !p.tight_box(&box)) continue;
      ++boxes;
      if ((box.x1 - box.x0) * 100 < ex.hi() - ex.lo()) ++much_narrower;
      // A double inside the first enclosure and outside the box: compared without exact arithmetic
      // (before anything computes the point's exact value).
      const double q = double(box.x1) < ex.hi() ? std::nextafter(double(box.x1), HUGE_VAL) : std::nextafter(double(box.x0), -HUGE_VAL);
      if (ex.lo() < q && q < ex.hi() && !(q > double(box.x0) && q < double(box.x1))) {
        // Against a double point, and against a lazy point at that x whose recipe has no second
        // stage (its own enclosure stands in for its box).
        const RootPoint d(Point{q, 0.0});
        const RootPoint lazy = point_on_line_at_x(Point{q - 1, -1}, Point{q + 1, 1}, d);
        REQUIRE(!lazy.is_double());
        reset_filter_stats();
        const Comparison c = compare_x(p, d), cl = compare_x(lazy, p);
        CHECK(filter_stats_total().exact == 0);
        const Comparison want = compare(p.x(), OneRoot(Rational(q)));
        CHECK(c == want);
        CHECK(cl == (want == Comparison::Smaller ? Comparison::Larger : Comparison::Smaller));
        ++decided;
      }
      CHECK(in_box(box.x0, box.x1, p.x()));
      CHECK(in_box(box.y0, box.y1, p.y()));
      extremes += i >= crossings;
    }
  }
  CHECK(boxes > 2000);
  CHECK(much_narrower > 500);
  CHECK(decided > 500);
  CHECK(extremes > 300);
}

TEST_CASE("the order of two curves leaving their crossing: the ball stage agrees with the exact one",
          "[kernel][ball][predicates]") {
  // compare_y_right_of / compare_y_left_of of two arcs (three-point circles, generic and huge) or
  // an arc and a segment at their crossing: the first stage (the tangents' cross product in balls)
  // against the exact stage alone (set_force_exact).
  Rng rng(20261221);
  std::uniform_real_distribution<double> u(-100, 100), tiny(-1e-5, 1e-5);
  const auto circle = [&](bool huge) {
    for (;;) {
      const Point a{u(rng), u(rng)}, b{u(rng), u(rng)};
      const Point c = huge ? Point{(a.x + b.x) / 2 + tiny(rng), (a.y + b.y) / 2 + tiny(rng)} : Point{u(rng), u(rng)};
      if (orientation(a, b, c) != Sign::Zero) return std::make_shared<const Circle>(Circle::through(a, b, c));
    }
  };
  const auto half_of = [](const std::shared_ptr<const Circle>& c, const RootPoint& p) {
    const bool upper = compare(p.y(), OneRoot(c->cy())) != Comparison::Smaller;
    return XCurve::arc(c, upper, c->leftmost(), c->rightmost(), true);
  };
  int checked = 0, decided_first = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const auto c1 = circle(trial % 3 == 0), c2 = circle(trial % 5 == 0);
    std::vector<std::pair<RootPoint, XCurve>> with;  // crossings, and the other curve through them
    for (const auto& r : intersect(c1, c2).points) with.emplace_back(r.point, half_of(c2, r.point));
    const Point a{u(rng), -150}, b{u(rng), 150};
    for (const auto& r : intersect_line(a, b, c1)) with.emplace_back(r.point, x_monotone_segment(Segment{a, b}));
    for (const auto& [p, other] : with) {
      const XCurve first = half_of(c1, p);
      for (const bool right : {true, false}) {
        const RootPoint q = p;  // (a copy: the exact stage below computes p's exact value)
        reset_filter_stats();
        const Comparison fast = right ? compare_y_right_of(first, other, q) : compare_y_left_of(first, other, q);
        decided_first += filter_stats_total().exact == 0;
        set_force_exact(true);
        const Comparison exact = right ? compare_y_right_of(first, other, p) : compare_y_left_of(first, other, p);
        set_force_exact(false);
        CHECK(fast == exact);
        ++checked;
      }
    }
  }
  CHECK(checked > 5000);
  CHECK(decided_first > 4000);
}
