// Exact predicates: random and constructed near-degenerate inputs, checked against the independent
// reference (tests/reference.cpp), plus identities that must hold exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "kernel_test_util.hpp"
#include "reference.hpp"

using namespace arcsweep;
using testutil::any_double;
using testutil::coord;
using testutil::Rng;
using testutil::to_ref;

namespace {

XCurve seg(Point a, Point b) { return make_x_monotone(Segment{a, b}).front(); }

XCurve half(const Circle& c, bool upper) {
  auto k = std::make_shared<const Circle>(c);
  return XCurve::arc(k, upper, c.leftmost(), c.rightmost(), true);
}

// y of a non-vertical x-monotone curve at x, in long double (for order checks away from ties).
long double y_at(const XCurve& c, long double x) {
  if (c.is_segment()) {
    const Point a = c.line_a(), b = c.line_b();
    return a.y + (static_cast<long double>(b.y) - a.y) * (x - a.x) / (static_cast<long double>(b.x) - a.x);
  }
  const long double cx = c.circle().cx().get_d(), cy = c.circle().cy().get_d(), r2 = c.circle().r2().get_d();
  const long double h = std::sqrt(std::max(0.0L, r2 - (x - cx) * (x - cx)));
  return c.is_upper() ? cy + h : cy - h;
}

// Order of c1 and c2 at p.x +- delta, numerically; 0 when too close to call.
int numeric_order(const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right, long double delta) {
  const long double x = static_cast<long double>(p.approx().x) + (right ? delta : -delta);
  const long double d = y_at(c1, x) - y_at(c2, x);
  const long double scale = 1 + std::fabs(y_at(c1, x));
  if (std::fabs(d) < 1e-13L * scale) return 0;
  return d < 0 ? -1 : 1;
}

// Reference position of p against an arc half (rule: below the centre -> below an upper arc,
// otherwise the power decides), written over the reference's exact signs.
int ref_arc_side(const RootPoint& p, const Circle& k, bool upper) {
  const ref::RPoint r = to_ref(p);
  const int sdy = ref::sign_sum(r.ay - k.cy(), r.by, r.c);
  if (upper && sdy < 0) return -1;
  if (!upper && sdy > 0) return 1;
  const int pw = ref::power(r, k.cx(), k.cy(), k.r2());
  if (pw == 0) return 0;
  return (pw > 0) == upper ? 1 : -1;
}

Point rot90(Point p) { return {-p.y, p.x}; }

}  // namespace

TEST_CASE("orientation agrees with the reference on random inputs", "[kernel][predicates]") {
  Rng rng(11);
  for (int i = 0; i < 30000; ++i) {
    const bool wide = i % 2 == 0;
    const Point a{wide ? any_double(rng) : coord(rng), wide ? any_double(rng) : coord(rng)};
    const Point b{wide ? any_double(rng) : coord(rng), wide ? any_double(rng) : coord(rng)};
    const Point c{wide ? any_double(rng) : coord(rng), wide ? any_double(rng) : coord(rng)};
    INFO(a.x << " " << a.y << " " << b.x << " " << b.y << " " << c.x << " " << c.y);
    CHECK(to_int(orientation(a, b, c)) == ref::orient(a, b, c));
  }
}

TEST_CASE("orientation near the line y = x (Shewchuk's grid) uses and counts the exact stage",
          "[kernel][predicates][degenerate]") {
  reset_filter_stats();
  const Point a{12, 12}, b{24, 24};
  int zeros = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const Point c{0.5 + std::ldexp(i, -53), 0.5 + std::ldexp(j, -53)};
      const int expected = ref::orient(a, b, c);
      zeros += expected == 0;
      CHECK(to_int(orientation(a, b, c)) == expected);
      CHECK(to_int(orientation(c, a, b)) == expected);
    }
  CHECK(zeros > 0);
  const FilterStats& s = filter_stats(Predicate::Orientation);
  CHECK(s.calls == 2 * 64 * 64);
  CHECK(s.exact > 0);
  // Every point of that grid is within the filter's error bound of the line: all went exact.
  // A point clearly off the line is decided by the filter alone.
  const std::uint64_t exact_before = s.exact;
  CHECK(orientation(a, b, Point{0.5, 0.5 + 0x1p-20}) == LeftTurn);
  CHECK(s.exact == exact_before);
}

TEST_CASE("orientation of grid points, scaled and near the 2^31 limit: the integer exact stage",
          "[kernel][predicates][degenerate]") {
  // Collinear grid triples fail the filter and run the exact stage on integers: in 128 bits while
  // the aligned coordinates are below 2^31 in magnitude, on GMP integers beyond.
  Rng rng(31);
  std::uniform_int_distribution<int> small(-20, 20), scale(0, 3);
  int collinear = 0;
  for (int i = 0; i < 20000; ++i) {
    const int k = scale(rng);
    const auto make = [&]() -> double {
      switch (k) {
        case 0: return small(rng);
        case 1: return std::ldexp(small(rng), -60);
        case 2: return std::ldexp(small(rng), 26);              // up to 20 * 2^26: below 2^31
        default: return std::ldexp(1.0, 31) + small(rng);      // across the limit
      }
    };
    const Point a{make(), make()}, b{make(), make()};
    // Every other triple collinear on purpose: c = a + 2 (b - a) (exact on these grids).
    const Point c = i % 2 == 0 ? Point{a.x + 2 * (b.x - a.x), a.y + 2 * (b.y - a.y)} : Point{make(), make()};
    const int expected = ref::orient(a, b, c);
    collinear += expected == 0;
    INFO(a.x << " " << a.y << " " << b.x << " " << b.y << " " << c.x << " " << c.y);
    CHECK(to_int(orientation(a, b, c)) == expected);
    CHECK(to_int(orientation(b, c, a)) == expected);
  }
  CHECK(collinear > 9000);
}

TEST_CASE("orientation at the ends of the double range", "[kernel][predicates][degenerate]") {
  for (int e : {-1074, -1070, -1022, -1000, -500, 0, 500, 1000, 1020}) {
    const double t = std::ldexp(1.0, e);
    // Exactly collinear on y = 2x when representable; then one coordinate nudged by one ulp.
    const Point a{t, 2 * t}, b{3 * t, 6 * t}, c{4 * t, 8 * t};
    INFO("2^" << e);
    CHECK(to_int(orientation(a, b, c)) == ref::orient(a, b, c));
    const Point c2{c.x, std::nextafter(c.y, 0.0)};
    CHECK(to_int(orientation(a, b, c2)) == ref::orient(a, b, c2));
    const Point c3{std::nextafter(c.x, 0.0), c.y};
    CHECK(to_int(orientation(a, b, c3)) == ref::orient(a, b, c3));
  }
  const double big = std::numeric_limits<double>::max();
  const Point p{big, big}, q{-big, -big}, r{big, -big};
  CHECK(to_int(orientation(p, q, r)) == ref::orient(p, q, r));
  CHECK(orientation(p, q, Point{0, 0}) == Collinear);
}

TEST_CASE("orientation is invariant under permutation, exact translation and 90-degree rotation",
          "[kernel][predicates][identities]") {
  Rng rng(12);
  std::uniform_int_distribution<int> grid(-256, 256);
  auto gp = [&] { return Point{std::ldexp(grid(rng), -8), std::ldexp(grid(rng), -8)}; };
  for (int i = 0; i < 5000; ++i) {
    const Point a = gp(), b = gp();
    Point c = gp();
    if (i % 3 == 0) {  // exactly collinear: c = a + (b - a) k / 4, exact on this grid
      const int k = grid(rng) % 9;
      c = Point{a.x + (b.x - a.x) * k / 4, a.y + (b.y - a.y) * k / 4};
    }
    const Orientation o = orientation(a, b, c);
    CHECK(to_int(o) == ref::orient(a, b, c));
    CHECK(orientation(b, c, a) == o);
    CHECK(orientation(c, a, b) == o);
    CHECK(orientation(b, a, c) == -o);
    const double shift = std::ldexp(1.0, 10 + i % 20);  // exact: grid values need few bits
    const auto tr = [&](Point p) { return Point{p.x + shift, p.y - shift}; };
    CHECK(orientation(tr(a), tr(b), tr(c)) == o);
    CHECK(orientation(rot90(a), rot90(b), rot90(c)) == o);
  }
}

namespace {

// A pool of vertices of every representation, with many coincidences between representations.
std::vector<RootPoint> vertex_pool(Rng& rng) {
  std::vector<RootPoint> pool;
  // Double points, some repeated.
  for (int i = 0; i < 10; ++i) pool.emplace_back(Point{std::ldexp(static_cast<double>(rng() % 9), -1), 0.25 * (rng() % 5)});
  // Rational crossing points of segments; (2/3, 2/3) is reached by three different pairs.
  const Segment s1{{0, 0}, {3, 3}}, s2{{0, 1}, {2, 0}}, s3{{0, 2}, {1, 0}};
  pool.push_back(intersect(s1, s2).first);
  pool.push_back(intersect(s1, s3).first);
  pool.push_back(intersect(s2, s3).first);
  for (int i = 0; i < 8; ++i) {
    const Segment a{{coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    const Segment b{{coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    const SegmentIntersection x = intersect(a, b);
    if (x.kind == SegmentIntersection::Kind::Point) pool.push_back(x.first);
  }
  // Circles through the two points (+-sqrt 2, 0): every pair meets there, each pair with its own
  // root (2 / (t2 - t1)^2), so equal points come in different representations.
  std::vector<Circle> family;
  for (int t : {-3, -1, 1, 2, 5}) family.emplace_back(mpq_class(0), mpq_class(t), mpq_class(2 + t * t));
  for (std::size_t i = 0; i < family.size(); ++i)
    for (std::size_t j = i + 1; j < family.size(); ++j)
      for (const RootIntersection& r : intersect(family[i], family[j]).points) pool.push_back(r.point);
  // Extreme points, and one-root points of random circles.
  for (int i = 0; i < 6; ++i) {
    const Circle c(Point{coord(rng), coord(rng)}, 1 + std::fabs(coord(rng)));
    pool.push_back(c.leftmost());
    pool.push_back(c.rightmost());
    const Circle d(Point{coord(rng) / 10, coord(rng) / 10}, 1 + std::fabs(coord(rng)));
    for (const RootIntersection& r : intersect(c, d).points) pool.push_back(r.point);
    for (const RootIntersection& r : intersect_line(Point{coord(rng), coord(rng)}, Point{coord(rng), coord(rng)}, c))
      pool.push_back(r.point);
  }
  // The leftmost point of the circle of radius sqrt 2 around the origin is (-sqrt 2, 0) again.
  pool.push_back(Circle(mpq_class(0), mpq_class(0), mpq_class(2)).leftmost());
  return pool;
}

}  // namespace

TEST_CASE("compare_xy of vertices agrees with the reference; antisymmetric and transitive",
          "[kernel][predicates][identities]") {
  Rng rng(13);
  reset_filter_stats();
  std::vector<RootPoint> pool = vertex_pool(rng);
  int equal_pairs = 0;
  for (std::size_t i = 0; i < pool.size(); ++i)
    for (std::size_t j = 0; j < pool.size(); ++j) {
      const Comparison c = compare_xy(pool[i], pool[j]);
      INFO(pool[i].to_string() << " vs " << pool[j].to_string());
      CHECK(to_int(c) == testutil::ref_compare_xy(pool[i], pool[j]));
      CHECK(c == opposite(compare_xy(pool[j], pool[i])));
      equal_pairs += (i != j && c == Comparison::Equal);
    }
  CHECK(equal_pairs >= 20);  // the coincidences above
  CHECK(filter_stats(Predicate::CompareX).exact > 0);
  std::sort(pool.begin(), pool.end(),
            [](const RootPoint& a, const RootPoint& b) { return compare_xy(a, b) == Comparison::Smaller; });
  for (std::size_t i = 0; i < pool.size(); ++i)
    for (std::size_t j = i; j < pool.size(); ++j) CHECK(testutil::ref_compare_xy(pool[i], pool[j]) <= 0);
}

TEST_CASE("compare_y_at_x against segments", "[kernel][predicates]") {
  Rng rng(14);
  reset_filter_stats();
  std::uniform_int_distribution<int> grid(-64, 64);
  for (int i = 0; i < 4000; ++i) {
    const Point a{std::ldexp(grid(rng), -4), std::ldexp(grid(rng), -4)};
    const Point b{a.x + std::ldexp(1 + std::abs(grid(rng)), -3), std::ldexp(grid(rng), -4)};
    const XCurve c = seg(a, b);
    // Exactly on the segment (dyadic), and one ulp above / below.
    const int k = std::abs(grid(rng)) % 17;
    const Point on{a.x + (b.x - a.x) * k / 16, a.y + (b.y - a.y) * k / 16};
    for (const Point p : {on, Point{on.x, std::nextafter(on.y, 1e300)}, Point{on.x, std::nextafter(on.y, -1e300)}}) {
      CHECK(to_int(compare_y_at_x(p, c)) == ref::orient(a, b, p));
    }
    CHECK(compare_y_at_x(on, c) == Comparison::Equal);
    // Random points in the x-range.
    const Point r{a.x + (b.x - a.x) * std::uniform_real_distribution<double>(0, 1)(rng), coord(rng) / 10};
    CHECK(to_int(compare_y_at_x(r, c)) == ref::orient(a, b, r));
  }
  CHECK(filter_stats(Predicate::CompareYAtX).exact > 0);
  // Vertical segments: below, on (including the ends), above.
  const XCurve v = seg({1, 0}, {1, 2});
  CHECK(compare_y_at_x(Point{1, -1}, v) == Comparison::Smaller);
  CHECK(compare_y_at_x(Point{1, 0}, v) == Comparison::Equal);
  CHECK(compare_y_at_x(Point{1, 1.5}, v) == Comparison::Equal);
  CHECK(compare_y_at_x(Point{1, 2}, v) == Comparison::Equal);
  CHECK(compare_y_at_x(Point{1, std::nextafter(2.0, 3.0)}, v) == Comparison::Larger);
}

TEST_CASE("three segments through one rational point", "[kernel][predicates][degenerate]") {
  // y = x, x + 2y = 2 and 2x + y = 2 meet at (2/3, 2/3); scaled by powers of two and translated.
  for (int e = -30; e <= 30; e += 6) {
    const double s = std::ldexp(1.0, e), t = std::ldexp(3.0, e);
    auto P = [&](double x, double y) { return Point{x * s + t, y * s - t}; };
    const Segment s1{P(0, 0), P(3, 3)}, s2{P(0, 1), P(2, 0)}, s3{P(0, 2), P(1, 0)};
    const SegmentIntersection x12 = intersect(s1, s2);
    REQUIRE(x12.kind == SegmentIntersection::Kind::Point);
    CHECK_FALSE(x12.first.is_double());
    CHECK(compare_y_at_x(x12.first, seg(s3.source, s3.target)) == Comparison::Equal);
    CHECK(equal(x12.first, intersect(s1, s3).first));
    CHECK(equal(x12.first, intersect(s2, s3).first));
    CHECK(ref::orient(s3.source, s3.target, to_ref(x12.first)) == 0);
    // A fourth line 1 ulp away misses it.
    const Segment s4{P(0, 2), Point{std::nextafter(P(1, 0).x, 1e300), P(1, 0).y}};
    const Comparison c4 = compare_y_at_x(x12.first, seg(s4.source, s4.target));
    CHECK(c4 != Comparison::Equal);
    CHECK(to_int(c4) == ref::orient(s4.source, s4.target, to_ref(x12.first)));
  }
}

TEST_CASE("compare_y_at_x against arcs: points exactly on circles and one ulp off",
          "[kernel][predicates][degenerate]") {
  Rng rng(15);
  reset_filter_stats();
  std::uniform_int_distribution<int> grid(-1000, 1000);
  for (int i = 0; i < 500; ++i) {
    const double k = std::ldexp(1.0, static_cast<int>(rng() % 40) - 20);
    const Point centre{std::ldexp(grid(rng), -5), std::ldexp(grid(rng), -5)};
    const Circle c(centre, 5 * k);
    const XCurve up = half(c, true), low = half(c, false);
    const double pts[][2] = {{3, 4}, {4, 3}, {-3, 4}, {-4, 3}, {3, -4}, {-3, -4}, {0, 5}, {0, -5}, {5, 0}, {-5, 0}};
    for (const auto& d : pts) {
      const Point p{centre.x + d[0] * k, centre.y + d[1] * k};  // exact: few significant bits
      const XCurve& on = d[1] >= 0 ? up : low;
      CHECK(compare_y_at_x(p, on) == Comparison::Equal);
      for (const Point q : {p, Point{p.x, std::nextafter(p.y, 1e300)}, Point{p.x, std::nextafter(p.y, -1e300)}}) {
        CHECK(to_int(compare_y_at_x(q, up)) == ref_arc_side(q, c, true));
        CHECK(to_int(compare_y_at_x(q, low)) == ref_arc_side(q, c, false));
      }
    }
  }
  CHECK(filter_stats(Predicate::CompareYAtX).exact > 0);
}

TEST_CASE("compare_y_at_x with one-root points: circles through the same two points",
          "[kernel][predicates][degenerate]") {
  Rng rng(16);
  std::vector<Circle> family;
  for (int t : {-7, -2, 1, 3, 4}) family.emplace_back(mpq_class(0), mpq_class(t, 3), mpq_class(2) + mpq_class(t * t, 9));
  std::vector<RootPoint> pts;
  for (std::size_t i = 0; i < family.size(); ++i)
    for (std::size_t j = i + 1; j < family.size(); ++j)
      for (const RootIntersection& r : intersect(family[i], family[j]).points) pts.push_back(r.point);
  REQUIRE(pts.size() == 20);
  for (const RootPoint& p : pts) {
    for (const Circle& c : family) {
      // (+-sqrt 2, 0) lies on every circle; whether on its upper or lower half depends on the centre.
      const bool upper = sgn(c.cy()) <= 0;
      CHECK(compare_y_at_x(p, half(c, upper)) == Comparison::Equal);
      CHECK(to_int(compare_y_at_x(p, half(c, !upper))) == ref_arc_side(p, c, !upper));
    }
    // Other curves, random: against the reference.
    for (int i = 0; i < 20; ++i) {
      const Circle c(Point{coord(rng) / 50, coord(rng) / 50}, 2 + std::fabs(coord(rng)) / 10);
      const bool upper = rng() % 2;
      if (compare_x(p, c.leftmost()) == Comparison::Smaller || compare_x(p, c.rightmost()) == Comparison::Larger) continue;
      CHECK(to_int(compare_y_at_x(p, half(c, upper))) == ref_arc_side(p, c, upper));
      const Point a{-100, coord(rng)}, b{100, coord(rng)};
      CHECK(to_int(compare_y_at_x(p, seg(a, b))) == ref::orient(a, b, to_ref(p)));
    }
  }
}

TEST_CASE("order of curves next to a common point: tangencies by curvature",
          "[kernel][predicates][degenerate]") {
  reset_filter_stats();
  const Circle A(Point{0, 0}, 5);
  const XCurve Aup = half(A, true), Alow = half(A, false);
  const auto expect_numeric = [](const XCurve& c1, const XCurve& c2, const RootPoint& p, bool right) {
    const Comparison c = right ? compare_y_right_of(c1, c2, p) : compare_y_left_of(c1, c2, p);
    const Comparison back = right ? compare_y_right_of(c2, c1, p) : compare_y_left_of(c2, c1, p);
    CHECK(back == opposite(c));
    const int n = numeric_order(c1, c2, p, right, 1e-3L);
    CHECK(n != 0);
    CHECK(to_int(c) == n);
    return c;
  };
  // Segment tangent at the top, and at the bottom.
  const RootPoint top = Point{0, 5}, bottom = Point{0, -5};
  CHECK(expect_numeric(Aup, seg({-3, 5}, {3, 5}), top, true) == Comparison::Smaller);
  CHECK(expect_numeric(Aup, seg({-3, 5}, {3, 5}), top, false) == Comparison::Smaller);
  CHECK(expect_numeric(seg({-3, -5}, {3, -5}), Alow, bottom, true) == Comparison::Smaller);
  // External tangency at (3, 4): A's upper half and the lower half of the circle around (6, 8).
  const Circle D(Point{6, 8}, 5);
  const RootPoint t34 = Point{3, 4};
  CHECK(expect_numeric(Aup, half(D, false), t34, true) == Comparison::Smaller);
  CHECK(expect_numeric(Aup, half(D, false), t34, false) == Comparison::Smaller);
  // Internal tangency at (3, 4) with the circle of radius 2.5 around (1.5, 2): both upper halves.
  const Circle E(Point{1.5, 2}, 2.5);
  CHECK(expect_numeric(Aup, half(E, true), t34, true) == Comparison::Larger);
  CHECK(expect_numeric(Aup, half(E, true), t34, false) == Comparison::Larger);
  // The tangent line at (3, 4) lies between the two: above E and A.
  const XCurve tangent = seg({-1, 7}, {7, 1});  // direction (4, -3)
  CHECK(expect_numeric(tangent, Aup, t34, true) == Comparison::Larger);
  CHECK(expect_numeric(tangent, half(D, false), t34, false) == Comparison::Smaller);
  // Internal tangency at the rightmost point (5, 0) with the circle of radius 3 around (2, 0).
  const Circle C(Point{2, 0}, 3);
  const RootPoint r50 = Point{5, 0};
  CHECK(expect_numeric(Aup, half(C, true), r50, false) == Comparison::Larger);
  CHECK(expect_numeric(Alow, half(C, false), r50, false) == Comparison::Smaller);
  CHECK(expect_numeric(half(C, true), Alow, r50, false) == Comparison::Larger);
  // External tangency at (5, 0) with the circle around (10, 0): to the right only B exists.
  const Circle B(Point{10, 0}, 5);
  CHECK(expect_numeric(half(B, true), half(B, false), r50, true) == Comparison::Larger);
  CHECK(expect_numeric(Aup, Alow, r50, false) == Comparison::Larger);
  // Overlaps: the same circle, collinear segments.
  CHECK(compare_y_right_of(Aup, half(Circle(Point{0, 0}, 5), true), t34) == Comparison::Equal);
  CHECK(compare_y_right_of(seg({0, 0}, {2, 1}), seg({-2, -1}, {4, 2}), RootPoint(Point{0, 0})) == Comparison::Equal);
  // Vertical segments: above everything to the right of their lower end, below everything to the
  // left of their upper end -- also against an arc whose tangent is vertical there.
  const RootPoint left = A.leftmost();
  const XCurve up_from_left = seg({-5, 0}, {-5, 3});
  CHECK(compare_y_right_of(up_from_left, Aup, left) == Comparison::Larger);
  CHECK(compare_y_right_of(Aup, up_from_left, left) == Comparison::Smaller);
  CHECK(compare_y_left_of(seg({5, -3}, {5, 0}), Alow, r50) == Comparison::Smaller);
  // At the leftmost point the upper half goes up, the lower half down.
  CHECK(compare_y_right_of(Aup, Alow, left) == Comparison::Larger);
  CHECK(compare_y_right_of(seg({-5, 0}, {0, 1}), Alow, left) == Comparison::Larger);
  CHECK(compare_y_right_of(seg({-5, 0}, {0, 1}), Aup, left) == Comparison::Smaller);
  CHECK(filter_stats(Predicate::CompareYNear).exact > 0);
}

TEST_CASE("order of random curves next to a common point agrees with a numeric check",
          "[kernel][predicates]") {
  Rng rng(17);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Point p{coord(rng), coord(rng)};
    const bool right = i % 2 == 0;
    std::vector<XCurve> curves;
    for (int k = 0; k < 3; ++k) {
      const double dir = right ? 1 : -1;
      const Point q{p.x + dir * (1 + std::fabs(coord(rng))), coord(rng)};
      if (k == 0 || rng() % 2) {
        curves.push_back(seg(p, q));
      } else {
        // A three-point arc starting at p; keep its piece that has p as an end on the wanted side.
        const Point m{(p.x + q.x) / 2 + coord(rng) / 10, (p.y + q.y) / 2 + coord(rng) / 10};
        const ArcRecord rec{p, m, q};
        if (classify(rec) != ArcKind::Arc) continue;
        const XCurve first = make_x_monotone(make_arc(rec)).front();
        const RootPoint& end = right ? first.left() : first.right();
        if (!equal(end, RootPoint(p))) continue;
        curves.push_back(first);
      }
    }
    const RootPoint rp = p;
    for (const XCurve& a : curves)
      for (const XCurve& b : curves) {
        const Comparison c = right ? compare_y_right_of(a, b, rp) : compare_y_left_of(a, b, rp);
        const Comparison back = right ? compare_y_right_of(b, a, rp) : compare_y_left_of(b, a, rp);
        CHECK(c == opposite(back));
        const int n1 = numeric_order(a, b, rp, right, 1e-6L), n2 = numeric_order(a, b, rp, right, 1e-7L);
        if (n1 != 0 && n1 == n2) {
          CHECK(to_int(c) == n1);
          ++checked;
        }
      }
  }
  CHECK(checked > 5000);
}

TEST_CASE("order of segments leaving a common point in nearly the same direction: the exact cross product",
          "[kernel][predicates][degenerate]") {
  // The second direction is the first scaled by a factor that is not a power of two and rounded,
  // so the two are parallel up to rounding: the sign of the cross product is in the last bits of
  // its products, where a filter with too small an error bound answers from noise.
  Rng rng(20261216);
  std::uniform_real_distribution<double> unit(-1, 1), factor(1.1, 7.9);
  int decided = 0, equal_dirs = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point p{unit(rng) * 100, unit(rng) * 100};
    // Every 50th a power of two: exactly parallel (one overlapping line, Equal).
    const double dx = 1 + std::fabs(unit(rng)) * 50, dy = unit(rng) * 50, k = i % 50 == 0 ? 4 : factor(rng);
    const bool right = i % 2 == 0;
    const double s = right ? 1 : -1;
    const Point q1{p.x + s * dx, p.y + dy}, q2{p.x + s * (k * dx), p.y + k * dy};
    const XCurve c1 = seg(p, q1), c2 = seg(p, q2);
    const Rational ux1 = Rational(q1.x) - Rational(p.x), uy1 = Rational(q1.y) - Rational(p.y);
    const Rational ux2 = Rational(q2.x) - Rational(p.x), uy2 = Rational(q2.y) - Rational(p.y);
    const int cross = sgn(ux1 * uy2 - uy1 * ux2);  // > 0: c2 turns left of c1
    // Right of p, c2 turning left of c1 is above it; left of p (mirrored) below it.
    const int expected = cross == 0 ? 0 : ((cross > 0) == right ? -1 : 1);
    const RootPoint rp = p;
    const Comparison c = right ? compare_y_right_of(c1, c2, rp) : compare_y_left_of(c1, c2, rp);
    CHECK(to_int(c) == expected);
    decided += expected != 0;
    equal_dirs += expected == 0;
  }
  CHECK(decided > 15000);
  CHECK(equal_dirs > 10);
}

TEST_CASE("cross_sign of two nearly parallel directions agrees with rationals", "[kernel][predicates][degenerate]") {
  // Directions of two segments with different ends (as the decomposition compares two edges
  // through one vertex), the second a rounded multiple of the first: the sign lies in the last bits.
  Rng rng(20261217);
  std::uniform_real_distribution<double> unit(-1, 1), factor(1.1, 7.9);
  int zero = 0, nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point a1{unit(rng) * 100, unit(rng) * 100}, a2{unit(rng) * 100, unit(rng) * 100};
    const double dx = unit(rng) * 50, dy = i % 7 == 0 ? 0.0 : unit(rng) * 50;  // some horizontal
    const double k = i % 40 == 0 ? -2 : factor(rng);                           // some exactly parallel
    const Point b1{a1.x + dx, a1.y + dy}, b2{a2.x + k * dx, a2.y + k * dy};
    const Rational cross = (Rational(b1.x) - Rational(a1.x)) * (Rational(b2.y) - Rational(a2.y)) -
                           (Rational(b1.y) - Rational(a1.y)) * (Rational(b2.x) - Rational(a2.x));
    const int expected = sgn(cross);
    const Sign s = cross_sign(a1, b1, a2, b2);
    CHECK((s == Sign::Positive ? 1 : s == Sign::Negative ? -1 : 0) == expected);
    (expected == 0 ? zero : nonzero)++;
  }
  CHECK(zero > 100);
  CHECK(nonzero > 15000);
}

TEST_CASE("filtered answers equal forced-exact answers", "[kernel][predicates]") {
  Rng rng(18);
  std::vector<RootPoint> pool = vertex_pool(rng);
  std::vector<XCurve> curves;
  for (int i = 0; i < 20; ++i) {
    const Circle c(Point{coord(rng) / 50, coord(rng) / 50}, 1 + std::fabs(coord(rng)) / 10);
    curves.push_back(half(c, i % 2));
    curves.push_back(seg({-200, coord(rng)}, {200, coord(rng)}));
  }
  std::vector<int> filtered, exact;
  for (bool force : {false, true}) {
    set_force_exact(force);
    std::vector<int>& out = force ? exact : filtered;
    for (const RootPoint& p : pool) {
      for (const RootPoint& q : pool) out.push_back(to_int(compare_xy(p, q)));
      for (const XCurve& c : curves) {
        if (compare_x(p, c.left()) == Comparison::Smaller || compare_x(p, c.right()) == Comparison::Larger) continue;
        out.push_back(to_int(compare_y_at_x(p, c)));
      }
    }
  }
  set_force_exact(false);
  CHECK(filtered == exact);
}

TEST_CASE("compare_x of a rational point against double points of every exponent", "[kernel][predicates][degenerate]") {
  // The exact stage compares a rational coordinate with a double one without making the double a
  // rational when it fits mpq_cmp_si (i / 2^k or i * 2^k): check it against rational arithmetic
  // at and next to the double, over the whole exponent range.
  Rng rng(77);
  std::uniform_int_distribution<int> expo(-1070, 1020), small(-40, 40);
  std::uniform_real_distribution<double> unit(0.5, 1);
  int equal = 0;
  set_force_exact(true);
  for (int i = 0; i < 6000; ++i) {
    const int e = i % 3 == 0 ? small(rng) : expo(rng);
    const double v = (i % 2 ? -1 : 1) * (i % 5 == 0 ? std::ldexp(small(rng), e / 20) : std::ldexp(unit(rng), e));
    const Point dp{v, 0};
    // A rational point (not a double: a third of a tiny amount away) and one exactly at v.
    const Rational off = Rational(1, 3) * Rational(std::ldexp(1.0, e - 60));
    for (const Rational& rx : {Rational(Rational(v) + off), Rational(Rational(v) - off)}) {
      const RootPoint rp(rx, Rational(1, 3));
      REQUIRE_FALSE(rp.is_double());
      const int expected = sgn(rx - Rational(v));
      CHECK(to_int(compare_x(rp, RootPoint(dp))) == expected);
      CHECK(to_int(compare_x(RootPoint(dp), rp)) == -expected);
    }
    const RootPoint at(Rational(v), Rational(1, 3));  // x exactly v, y not a double
    REQUIRE_FALSE(at.is_double());
    equal += compare_x(at, RootPoint(dp)) == Comparison::Equal;
  }
  set_force_exact(false);
  CHECK(equal == 6000);
}

TEST_CASE("orientation's exact stage for rational points agrees with rational arithmetic", "[kernel][predicates][degenerate]") {
  // The exact stage multiplies numerators and denominators out (no rational arithmetic): check it,
  // with the filters off, against the determinant in rationals, on rational points with unrelated
  // denominators, mixed with double points, and on exactly collinear triples (a point a rational
  // fraction of the way between two others, and the same with the points permuted).
  Rng rng(91);
  std::uniform_int_distribution<int> num(-1000000, 1000000), den(1, 999983);
  const auto rational = [&] { return Rational(num(rng), den(rng)); };
  const auto det = [](const Rational* p) {
    return sgn((p[0] - p[4]) * (p[3] - p[5]) - (p[1] - p[5]) * (p[2] - p[4]));
  };
  int collinear = 0, checked = 0;
  set_force_exact(true);
  for (int i = 0; i < 3000; ++i) {
    Rational c[6];
    for (Rational& v : c) v = rational();
    if (i % 5 == 1) {  // one double point
      c[2] = Rational(std::ldexp(num(rng), -num(rng) % 40));
      c[3] = Rational(double(num(rng)));
    }
    if (i % 3 == 0) {  // c on the line through a and b: c = a + t (b - a)
      const Rational t = rational();
      c[4] = c[0] + t * (c[2] - c[0]);
      c[5] = c[1] + t * (c[3] - c[1]);
    }
    const RootPoint a(c[0], c[1]), b(c[2], c[3]), p(c[4], c[5]);
    const int expected = det(c);
    collinear += expected == 0;
    CHECK(to_int(orientation(a, b, p).value()) == expected);
    CHECK(to_int(orientation(b, p, a).value()) == expected);  // a rotation keeps the sign
    CHECK(to_int(orientation(b, a, p).value()) == -expected);
    ++checked;
  }
  set_force_exact(false);
  CHECK(checked == 3000);
  CHECK(collinear >= 1000);
}
