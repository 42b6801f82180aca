// Exact constructions: intersection points lie exactly on both curves (checked by the reference),
// counts and multiplicities follow from exact distance comparisons, x-monotone pieces are exact.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "../kernel/src/tighter.hpp"  // white box: the long double stage itself
#include "kernel_test_util.hpp"
#include "reference.hpp"

using namespace arcsweep;
using testutil::coord;
using testutil::Rng;
using testutil::to_ref;

namespace {
bool on_circle(const RootPoint& p, const Circle& c) { return ref::power(to_ref(p), c.cx(), c.cy(), c.r2()) == 0; }
bool on_line(const RootPoint& p, Point a, Point b) { return ref::orient(a, b, to_ref(p)) == 0; }
// A long double as the exact rational it is: the double nearest it plus the rest, which is a double
// too (x87's 64-bit significand); a Rational, not a gmpxx expression of temporaries.
Rational exact_value(long double v) {
  const double hi = static_cast<double>(v);
  return Rational(hi) + Rational(static_cast<double>(v - hi));
}
// intersect(c1, c2), both overloads (the reused one given stale content), against the crossings of
// the two supports (`general`) that lie on both pieces; returns the first.
XIntersection intersect_checked(const std::vector<RootIntersection>& general, const XCurve& c1, const XCurve& c2) {
  std::vector<RootIntersection> expected;
  for (const RootIntersection& q : general)
    if (on_curve(q.point, c1) && on_curve(q.point, c2)) expected.push_back(q);
  const XIntersection x = intersect(c1, c2);
  XIntersection reused;
  reused.points.push_back({RootPoint(Point{1e300, 1e300}), 1});
  intersect(c1, c2, &reused);
  for (const XIntersection* got : {&x, static_cast<const XIntersection*>(&reused)}) {
    REQUIRE(got->points.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      CHECK(equal(got->points[i].point, expected[i].point));
      CHECK(got->points[i].multiplicity == expected[i].multiplicity);
    }
  }
  return x;
}
// For each point of x strictly inside c: c split there, as (the part after it, the part before).
std::vector<std::pair<XCurve, XCurve>> splits_at(const XIntersection& x, const XCurve& c) {
  std::vector<std::pair<XCurve, XCurve>> out;
  for (const RootIntersection& q : x.points)
    if (compare_xy(q.point, c.left()) == Comparison::Larger && compare_xy(q.point, c.right()) == Comparison::Smaller)
      out.push_back({c.with_ends(q.point, c.right()), c.with_ends(c.left(), q.point)});
  return out;
}
}  // namespace

TEST_CASE("segment pieces keep their line: whole, split in place, re-ended, made with other ends", "[kernel][constructions]") {
  // A whole piece keeps its line in its ends; every other one in a shared line. Either way
  // line_a/line_b (and line_points) are the input segment's points, and predicates see one line.
  const Point a{-3.5, 1.25}, b{7.0, -2.0};
  const XCurve whole = x_monotone_segment(Segment{b, a});
  const auto same_line = [&](const XCurve& c) {
    CHECK(c.line_a() == a);
    CHECK(c.line_b() == b);
    CHECK(c.line_points().a == a);
    CHECK(c.line_points().b == b);
    CHECK_FALSE(c.directed_right());
    CHECK(c.is_segment());
  };
  same_line(whole);
  const XCurve other = x_monotone_segment(Segment{{0.1, 3.0}, {0.3, -3.0}});
  const XIntersection x = intersect(whole, other);
  REQUIRE(x.points.size() == 1);
  const RootPoint& p = x.points[0].point;
  REQUIRE_FALSE(p.is_double());
  const XCurve after = whole.with_ends(p, whole.right());
  const XCurve before = whole.with_ends(whole.left(), p);
  same_line(after);
  same_line(before);
  XCurve split = whole;
  split.set_left(p);
  same_line(split);
  CHECK(equal(split.left(), p));
  const XCurve made = XCurve::segment(a, b, p, Point{7.0, -2.0}, false);
  same_line(made);
  // The same line to the predicates: the crossing is on every part, the other's ends are not.
  // The same line to the predicates: the crossing is on every part; above b is above the parts
  // that reach b.
  for (const XCurve* c : {&after, &before, static_cast<const XCurve*>(&split), &made})
    CHECK(compare_y_at_x(p, *c) == Comparison::Equal);
  for (const XCurve* c : {&after, static_cast<const XCurve*>(&split), &made}) {
    CHECK(compare_y_at_x(RootPoint(Point{7.0, 0.0}), *c) == Comparison::Larger);
    CHECK(compare_y_at_x(RootPoint(Point{7.0, -2.0}), *c) == Comparison::Equal);
  }
}

TEST_CASE("segment intersections: crossing, touching, overlapping, disjoint", "[kernel][constructions]") {
  Rng rng(21);
  std::uniform_int_distribution<int> grid(0, 6);
  int kinds[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    // A small integer grid half the time: shared ends, collinear overlaps, T-junctions.
    const bool g = i % 2 == 0;
    auto P = [&] { return g ? Point{double(grid(rng)), double(grid(rng))} : Point{coord(rng), coord(rng)}; };
    const Segment s{P(), P()}, t{P(), P()};
    if (s.is_degenerate() || t.is_degenerate()) continue;
    const SegmentIntersection x = intersect(s, t);
    ++kinds[static_cast<int>(x.kind)];
    const SegmentIntersection y = intersect(t, s);  // symmetric
    REQUIRE(x.kind == y.kind);
    // Reference: the closed segments meet iff ...
    const int o1 = ref::orient(s.source, s.target, t.source), o2 = ref::orient(s.source, s.target, t.target);
    const int o3 = ref::orient(t.source, t.target, s.source), o4 = ref::orient(t.source, t.target, s.target);
    if (x.kind == SegmentIntersection::Kind::None) {
      const bool separated = o1 * o2 > 0 || o3 * o4 > 0 || (o1 == 0 && o2 == 0);
      CHECK(separated);
      continue;
    }
    CHECK(equal(x.first, y.first));
    for (const RootPoint* p : {&x.first, x.kind == SegmentIntersection::Kind::Overlap ? &x.second : nullptr}) {
      if (!p) continue;
      CHECK(on_line(*p, s.source, s.target));
      CHECK(on_line(*p, t.source, t.target));
      CHECK(on_curve(*p, make_x_monotone(s).front()));
      CHECK(on_curve(*p, make_x_monotone(t).front()));
    }
    if (x.kind == SegmentIntersection::Kind::Overlap) {
      CHECK((o1 == 0 && o2 == 0));
      CHECK(compare_xy(x.first, x.second) == Comparison::Smaller);
      CHECK(equal(x.second, y.second));
    }
  }
  CHECK(kinds[0] > 100);
  CHECK(kinds[1] > 100);
  CHECK(kinds[2] > 20);
}

TEST_CASE("intersect_input_segments: the input segments' crossing, which intersect() also gives where it is on the pieces",
          "[kernel][constructions]") {
  // Pieces as a sweep has them: from a point of the input segment (a crossing with a third
  // segment, or its left end) to the input's right end.
  Rng rng(23);
  std::uniform_int_distribution<int> grid(0, 6);
  int extra = 0, same = 0, apart = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool g = i % 2 == 0;
    auto P = [&] { return g ? Point{double(grid(rng)), double(grid(rng))} : Point{coord(rng), coord(rng)}; };
    const Segment s{P(), P()}, t{P(), P()}, u{P(), P()};
    if (s.is_degenerate() || t.is_degenerate() || u.is_degenerate()) continue;
    const XCurve cu = x_monotone_segment(u);
    const auto cut = [&](const Segment& in) {  // the piece from its crossing with u, if any
      const XCurve c = x_monotone_segment(in);
      const XIntersection x = intersect(c, cu);
      if (x.overlap || x.points.empty() || equal(x.points.front().point, c.right())) return c;
      return c.with_ends(x.points.front().point, c.right());
    };
    const XCurve a = cut(s), b = cut(t);
    XIntersection got;
    intersect_input_segments(a, b, &got);
    const XIntersection want = intersect(a, b);
    REQUIRE(got.overlap == want.overlap);
    if (got.overlap) {
      CHECK(equal(got.overlap_left, want.overlap_left));
      CHECK(equal(got.overlap_right, want.overlap_right));
      continue;
    }
    REQUIRE(got.points.size() <= 1);
    REQUIRE(want.points.size() <= got.points.size());
    if (got.points.empty()) {
      // No common point only where the reference separates the input segments (closed); on one
      // line the pieces themselves decide (their overlap, compared with intersect() above).
      const Point p1 = a.line_a(), p2 = a.line_b(), q1 = b.line_a(), q2 = b.line_b();
      const int o1 = ref::orient(p1, p2, q1), o2 = ref::orient(p1, p2, q2);
      const int o3 = ref::orient(q1, q2, p1), o4 = ref::orient(q1, q2, p2);
      CHECK((o1 * o2 > 0 || o3 * o4 > 0 || (o1 == 0 && o2 == 0)));
      ++apart;
      continue;
    }
    const RootPoint& q = got.points.front().point;
    // On both input segments (closed), by exact predicates.
    for (const XCurve* c : {&a, &b}) {
      CHECK(orientation(c->line_a(), c->line_b(), q) == Collinear);
      CHECK(compare_xy(q, RootPoint(c->line_a())) != Comparison::Smaller);
      CHECK(compare_xy(q, RootPoint(c->line_b())) != Comparison::Larger);
    }
    const bool before_a_piece = compare_xy(q, a.left()) == Comparison::Smaller || compare_xy(q, b.left()) == Comparison::Smaller;
    if (want.points.empty()) {
      CHECK(before_a_piece);  // only a crossing left of a piece is missing from intersect()
      ++extra;
    } else {
      CHECK(equal(q, want.points.front().point));
      CHECK(!before_a_piece);
      ++same;
    }
  }
  CHECK(extra > 100);
  CHECK(same > 100);
  CHECK(apart > 100);
}

TEST_CASE("line and circle: secant, tangent, miss", "[kernel][constructions]") {
  Rng rng(22);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 5000; ++i) {
    const bool g = i % 2 == 0;
    std::uniform_int_distribution<int> small(-6, 6);
    auto P = [&] { return g ? Point{double(small(rng)), double(small(rng))} : Point{coord(rng), coord(rng)}; };
    const Point a = P(), b = P();
    if (a == b) continue;
    const Circle c(P(), g ? double(1 + std::abs(small(rng))) : 1 + std::fabs(coord(rng)));
    const std::vector<RootIntersection> pts = intersect_line(a, b, c);
    // Reference count: squared distance of the centre to the line against r^2, exactly.
    const mpq_class dx = mpq_class(b.x) - a.x, dy = mpq_class(b.y) - a.y;
    const mpq_class cr = dx * (c.cy() - a.y) - dy * (c.cx() - a.x);
    const int s = cmp(cr * cr, c.r2() * (dx * dx + dy * dy));
    const std::size_t expected = s > 0 ? 0 : (s == 0 ? 1 : 2);
    REQUIRE(pts.size() == expected);
    ++counts[expected];
    for (const RootIntersection& r : pts) {
      CHECK(on_circle(r.point, c));
      CHECK(on_line(r.point, a, b));
      CHECK(r.multiplicity == (expected == 1 ? 2 : 1));
    }
    if (pts.size() == 2) CHECK(compare_xy(pts[0].point, pts[1].point) == Comparison::Smaller);
    // The segment keeps exactly the points between its ends.
    const std::vector<RootIntersection> on_seg = intersect(Segment{a, b}, c);
    std::size_t inside = 0;
    for (const RootIntersection& r : pts) inside += on_curve(r.point, make_x_monotone(Segment{a, b}).front());
    CHECK(on_seg.size() == inside);
  }
  CHECK(counts[1] > 20);  // tangencies on the integer grid
}

TEST_CASE("circle and circle: tangent with integer data, secant, disjoint, same", "[kernel][constructions]") {
  // External and internal tangency with integer data.
  const Circle A(Point{0, 0}, 5);
  const CircleIntersection ext = intersect(A, Circle(Point{10, 0}, 5));
  REQUIRE(ext.points.size() == 1);
  CHECK(ext.points[0].multiplicity == 2);
  CHECK(ext.points[0].point.is_double());
  CHECK(ext.points[0].point.to_point() == Point{5, 0});
  const CircleIntersection inner = intersect(A, Circle(Point{1.5, 2}, 2.5));
  REQUIRE(inner.points.size() == 1);
  CHECK(inner.points[0].point.to_point() == Point{3, 4});
  CHECK(intersect(A, Circle(Point{0, 0}, 5)).same_circle);
  CHECK(intersect(A, Circle(Point{0, 0}, 4)).points.empty());
  CHECK_FALSE(intersect(A, Circle(Point{0, 0}, 4)).same_circle);
  Rng rng(23);
  std::uniform_int_distribution<int> small(-5, 5);
  int tangent = 0;
  for (int i = 0; i < 5000; ++i) {
    const bool g = i % 2 == 0;
    auto P = [&] { return g ? Point{double(small(rng)), double(small(rng))} : Point{coord(rng), coord(rng)}; };
    const double r1 = g ? 1 + std::abs(small(rng)) : 1 + std::fabs(coord(rng));
    const double r2 = g ? 1 + std::abs(small(rng)) : 1 + std::fabs(coord(rng));
    const Circle c1(P(), r1), c2(P(), r2);
    const CircleIntersection x = intersect(c1, c2);
    const mpq_class dx = c2.cx() - c1.cx(), dy = c2.cy() - c1.cy(), D = dx * dx + dy * dy;
    if (D == 0) {
      CHECK(x.same_circle == (r1 == r2));
      CHECK(x.points.empty());
      continue;
    }
    // Reference count from |r1 - r2| <= d <= r1 + r2, compared exactly on squares.
    const mpq_class sum = mpq_class(r1) + r2, diff = mpq_class(r1) - r2;
    const int out = cmp(D, sum * sum), in = cmp(D, diff * diff);
    const std::size_t expected = (out > 0 || in < 0) ? 0 : ((out == 0 || in == 0) ? 1 : 2);
    REQUIRE(x.points.size() == expected);
    tangent += expected == 1;
    for (const RootIntersection& r : x.points) {
      CHECK(on_circle(r.point, c1));
      CHECK(on_circle(r.point, c2));
    }
  }
  CHECK(tangent > 20);
}

TEST_CASE("circles through a common defining point: crossings equal the general construction",
          "[kernel][constructions][degenerate]") {
  // Circles through three points that share one of them (consecutive arcs of a path) or two meet
  // there and at the mirror image (or only there, tangent): the filtered intersect() takes that
  // shortcut when its candidates cannot decide (tangent or nearly tangent circles), and must agree
  // with the general construction (forced exact) point for point, multiplicities included.
  // Tangent pairs: centres p + t u (t of either sign), each through p, p + 2 t u and p + t (u + u').
  Rng rng(20261222);
  std::uniform_int_distribution<int> small(-6, 6), tk(-4, 4);
  std::uniform_real_distribution<double> nudge(-1e-9, 1e-9);
  int compared = 0, tangent = 0, near = 0, two_shared = 0, same = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Point p{double(small(rng)), double(small(rng))};
    const Point u{double(small(rng)), double(small(rng))};
    const int t1 = tk(rng), t2 = tk(rng);
    const int kind = trial % 4;
    Point a1, b1, a2, b2;
    if (kind <= 1) {  // tangent at p (kind 1: one point nudged off, nearly tangent)
      if ((u.x == 0 && u.y == 0) || t1 == 0 || t2 == 0 || t1 == t2) continue;
      const Point w{-u.y, u.x};
      a1 = {p.x + 2 * t1 * u.x, p.y + 2 * t1 * u.y}, b1 = {p.x + t1 * (u.x + w.x), p.y + t1 * (u.y + w.y)};
      a2 = {p.x + 2 * t2 * u.x, p.y + 2 * t2 * u.y}, b2 = {p.x + t2 * (u.x + w.x), p.y + t2 * (u.y + w.y)};
      // Nudged by about 1e-9, or by one ulp (then only the rational cross product tells).
      if (kind == 1 && trial % 8 == 1) b2 = {b2.x + nudge(rng), b2.y + nudge(rng)};
      if (kind == 1 && trial % 8 == 5) b2 = {std::nextafter(b2.x, HUGE_VAL), b2.y};
    } else if (kind == 2) {  // through p and one more common point
      a1 = a2 = {double(small(rng)), double(small(rng))};
      b1 = {double(small(rng)), double(small(rng))}, b2 = {double(small(rng)), double(small(rng))};
    } else {  // through p only, generic
      a1 = {coord(rng), coord(rng)}, b1 = {coord(rng), coord(rng)}, a2 = {coord(rng), coord(rng)}, b2 = {coord(rng), coord(rng)};
    }
    if (orientation(p, a1, b1) == Sign::Zero || orientation(p, a2, b2) == Sign::Zero) continue;
    // The common point in any position among each circle's three.
    const auto k1 = std::make_shared<const Circle>(trial % 3 == 0 ? Circle::through(a1, p, b1) : Circle::through(p, a1, b1));
    const auto k2 = std::make_shared<const Circle>(trial % 5 == 0 ? Circle::through(a2, b2, p) : Circle::through(p, a2, b2));
    const CircleIntersection fast = intersect(k1, k2);
    set_force_exact(true);
    const CircleIntersection general = intersect(k1, k2);
    set_force_exact(false);
    REQUIRE(fast.same_circle == general.same_circle);
    REQUIRE(fast.points.size() == general.points.size());
    for (std::size_t i = 0; i < fast.points.size(); ++i) {
      CHECK(compare_xy(fast.points[i].point, general.points[i].point) == Comparison::Equal);
      CHECK(fast.points[i].multiplicity == general.points[i].multiplicity);
      CHECK(on_circle(fast.points[i].point, *k1));
      CHECK(on_circle(fast.points[i].point, *k2));
    }
    ++compared;
    same += general.same_circle;
    tangent += kind == 0 && general.points.size() == 1;
    near += kind == 1 && general.points.size() == 2;
    two_shared += kind == 2 && general.points.size() == 2;
  }
  CHECK(compared > 2500);
  CHECK(tangent > 300);
  CHECK(near > 300);
  CHECK(two_shared > 300);
  CHECK(same > 0);
}

TEST_CASE("arcs cut into x-monotone pieces at the leftmost and rightmost points", "[kernel][constructions]") {
  Rng rng(24);
  std::uniform_int_distribution<int> small(-4, 4);
  int by_count[4] = {0, 0, 0, 0};
  for (int i = 0; i < 5000; ++i) {
    const bool g = i % 2 == 0;
    auto P = [&] { return g ? Point{double(small(rng)), double(small(rng))} : Point{coord(rng), coord(rng)}; };
    const ArcRecord rec{P(), P(), P()};
    if (classify(rec) != ArcKind::Arc) continue;
    const CircularArc arc = make_arc(rec);
    const std::vector<XCurve> pieces = make_x_monotone(arc);
    REQUIRE(!pieces.empty());
    REQUIRE(pieces.size() <= 3);
    ++by_count[pieces.size()];
    // The pieces chain from source to target with exactly shared ends.
    CHECK(equal(pieces.front().source(), RootPoint(rec.source)));
    CHECK(equal(pieces.back().target(), RootPoint(rec.target)));
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) CHECK(equal(pieces[k].target(), pieces[k + 1].source()));
    // Each piece: left < right, both ends on the circle and on the piece's half.
    for (const XCurve& p : pieces) {
      CHECK(compare_xy(p.left(), p.right()) == Comparison::Smaller);
      CHECK(compare_y_at_x(p.left(), p) == Comparison::Equal);
      CHECK(compare_y_at_x(p.right(), p) == Comparison::Equal);
      // A counterclockwise arc runs left along upper halves and right along lower halves.
      CHECK(p.directed_right() == (p.is_upper() != arc.counterclockwise));
    }
    // Reference: the number of extreme points strictly inside the arc (on the mid point's side of
    // the chord source-target) plus one.
    int inside = 0;
    const int side_mid = ref::orient(rec.source, rec.target, rec.mid);
    for (const RootPoint& e : {arc.circle.leftmost(), arc.circle.rightmost()}) {
      if (equal(e, RootPoint(rec.source)) || equal(e, RootPoint(rec.target))) continue;
      inside += ref::orient(rec.source, rec.target, to_ref(e)) == side_mid;
    }
    CHECK(pieces.size() == static_cast<std::size_t>(inside + 1));
    // The mid point lies on exactly one piece's interior or at a joint.
    int holding = 0;
    for (const XCurve& p : pieces) holding += on_curve(RootPoint(rec.mid), p);
    CHECK(holding >= 1);
  }
  CHECK(by_count[1] > 100);
  CHECK(by_count[2] > 100);
  CHECK(by_count[3] > 10);
}

TEST_CASE("a full circle is two pieces between its leftmost and rightmost points", "[kernel][constructions]") {
  const Circle c(Point{0.1, 0.2}, 0.3);
  const std::vector<XCurve> p = make_x_monotone_circle(c);
  REQUIRE(p.size() == 2);
  CHECK_FALSE(p[0].is_upper());
  CHECK(p[0].directed_right());
  CHECK(p[1].is_upper());
  CHECK_FALSE(p[1].directed_right());
  CHECK(equal(p[0].target(), p[1].source()));
  CHECK(equal(p[1].target(), p[0].source()));
  // The squared radius is 0.3 * 0.3 exactly, so the extreme points are rational: 0.1 -+ 0.3 exactly.
  CHECK(p[0].left().is_rational());
  CHECK(p[0].left().x().a() == mpq_class(0.1) - mpq_class(0.3));
  CHECK(p[0].right().x().a() == mpq_class(0.1) + mpq_class(0.3));
}

TEST_CASE("Circle::through equals the rational circumcentre formula", "[kernel][constructions]") {
  // The integer-scaled computation against the plain rational formula, on points of every scale
  // (subnormal to huge), mixed scales in one circle, and zero coordinates.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> expo(-1074, 1000);
  const auto coord = [&](int e) { return std::ldexp(unit(rng), e); };
  int checked = 0;
  for (int round = 0; round < 3000; ++round) {
    const int mode = round % 4;
    const int e0 = mode == 0 ? 0 : expo(rng);
    const auto pick = [&] {
      if (mode == 3 && rng() % 5 == 0) return 0.0;
      return coord(mode == 2 ? expo(rng) : e0);
    };
    const Point a{pick(), pick()}, b{pick(), pick()}, c{pick(), pick()};
    if (orientation(a, b, c) == Collinear) continue;
    const Rational ax(a.x), ay(a.y);
    const Rational vx = Rational(b.x) - ax, vy = Rational(b.y) - ay, wx = Rational(c.x) - ax, wy = Rational(c.y) - ay;
    const Rational d = 2 * (vx * wy - vy * wx);
    const Rational v2 = vx * vx + vy * vy, w2 = wx * wx + wy * wy;
    const Rational ux = (wy * v2 - vy * w2) / d, uy = (vx * w2 - wx * v2) / d;
    const Circle k = Circle::through(a, b, c);
    REQUIRE(k.cx() == ax + ux);
    REQUIRE(k.cy() == ay + uy);
    REQUIRE(k.r2() == ux * ux + uy * uy);
    ++checked;
  }
  CHECK(checked > 2500);
}

TEST_CASE("arcs sharing an end: the mirror point and tangency, against the general construction", "[kernel][constructions][degenerate]") {
  // Pieces of arcs that all start at P (grid points, so tangencies and common second points are
  // frequent): intersect() takes the shared-end shortcut; the expected answer is the general
  // circle-circle construction filtered by "on both pieces". Filtered and forced-exact.
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> g(-4, 4);
  int tangent = 0, two = 0, checked = 0;
  for (const bool force : {false, true}) {
    set_force_exact(force);
    for (int round = 0; round < 3000; ++round) {
      const Point p{0, 0};
      const ArcRecord r1{p, {double(g(rng)), double(g(rng))}, {double(g(rng)), double(g(rng))}};
      const ArcRecord r2{p, {double(g(rng)), double(g(rng))}, {double(g(rng)), double(g(rng))}};
      if (classify(r1) != ArcKind::Arc || classify(r2) != ArcKind::Arc) continue;
      const CircularArc a1 = make_arc(r1), a2 = make_arc(r2);
      if (a1.circle == a2.circle) continue;
      const auto xs1 = make_x_monotone(a1), xs2 = make_x_monotone(a2);
      const CircleIntersection general = intersect(a1.circle, a2.circle);
      for (const XCurve& c1 : xs1)
        for (const XCurve& c2 : xs2) {
          const bool shares = (c1.left().is_double() && c1.left().to_point() == p) || (c1.right().is_double() && c1.right().to_point() == p);
          const bool shares2 = (c2.left().is_double() && c2.left().to_point() == p) || (c2.right().is_double() && c2.right().to_point() == p);
          if (!shares || !shares2) continue;
          const XIntersection x = intersect(c1, c2);
          std::vector<RootIntersection> expected;
          for (const RootIntersection& q : general.points)
            if (on_curve(q.point, c1) && on_curve(q.point, c2)) expected.push_back(q);
          REQUIRE(x.points.size() == expected.size());
          for (std::size_t i = 0; i < expected.size(); ++i) {
            CHECK(equal(x.points[i].point, expected[i].point));
            CHECK(x.points[i].multiplicity == expected[i].multiplicity);
          }
          tangent += expected.size() == 1 && expected[0].multiplicity == 2;
          two += expected.size() == 2;
          ++checked;
        }
    }
  }
  set_force_exact(false);
  CHECK(tangent > 20);
  CHECK(two > 20);
  CHECK(checked > 1000);
}

TEST_CASE("crossings of arcs on different circles equal the general construction filtered by the pieces",
          "[kernel][constructions]") {
  // intersect() of two arc pieces drops a circle crossing that is visibly off a piece before making
  // a point for it; the expected answer is every crossing of the two circles that lies on both
  // pieces. Pieces are also split at their crossings (as the sweep does), so that a crossing is a
  // piece end made by the same construction; both overloads, filtered and forced-exact.
  Rng rng(20261217);
  std::uniform_int_distribution<int> small(-6, 6);
  int checked = 0, found = 0, split = 0;
  for (const bool force : {false, true}) {
    set_force_exact(force);
    for (int round = 0; round < 1500; ++round) {
      const bool grid = round % 3 == 0;
      auto P = [&] { return grid ? Point{double(small(rng)), double(small(rng))} : Point{coord(rng), coord(rng)}; };
      const ArcRecord r1{P(), P(), P()}, r2{P(), P(), P()};
      if (classify(r1) != ArcKind::Arc || classify(r2) != ArcKind::Arc) continue;
      const CircularArc a1 = make_arc(r1), a2 = make_arc(r2);
      if (a1.circle == a2.circle) continue;
      const CircleIntersection general = intersect(a1.circle, a2.circle);
      const auto check = [&](const XCurve& c1, const XCurve& c2) {
        ++checked;
        return intersect_checked(general.points, c1, c2);
      };
      for (const XCurve& c1 : make_x_monotone(a1))
        for (const XCurve& c2 : make_x_monotone(a2)) {
          const XIntersection x = check(c1, c2);
          found += static_cast<int>(x.points.size());
          for (const auto& [after, before] : splits_at(x, c1)) {
            check(after, c2);
            check(before, c2);
            split += 2;
          }
        }
    }
  }
  set_force_exact(false);
  CHECK(checked > 3000);
  CHECK(found > 500);
  CHECK(split > 500);
}

TEST_CASE("crossings of a segment and an arc equal the line's crossings filtered by the pieces", "[kernel][constructions]") {
  // As above, for a segment piece (vertical ones included) against arc pieces: the expected answer
  // is every crossing of the line and the circle that lies on both pieces.
  Rng rng(20261218);
  std::uniform_int_distribution<int> small(-6, 6);
  int checked = 0, found = 0, split = 0, vertical = 0;
  for (const bool force : {false, true}) {
    set_force_exact(force);
    for (int round = 0; round < 2000; ++round) {
      const bool grid = round % 3 == 0;
      auto P = [&] { return grid ? Point{double(small(rng)), double(small(rng))} : Point{coord(rng), coord(rng)}; };
      const ArcRecord r{P(), P(), P()};
      Point s0 = P(), s1 = P();
      if (round % 5 == 0) s1.x = s0.x;  // vertical
      if (classify(r) != ArcKind::Arc || s0 == s1) continue;
      const CircularArc arc = make_arc(r);
      const XCurve seg = x_monotone_segment(Segment{s0, s1});
      const std::vector<RootIntersection> general = intersect_line(s0, s1, arc.circle);
      const auto check = [&](const XCurve& c1, const XCurve& c2) {
        ++checked;
        return intersect_checked(general, c1, c2);
      };
      for (const XCurve& a : make_x_monotone(arc)) {
        for (const bool seg_first : {true, false}) {
          const XIntersection x = seg_first ? check(seg, a) : check(a, seg);
          found += static_cast<int>(x.points.size());
          vertical += seg.is_vertical();
          for (const auto& [after, before] : splits_at(x, a)) {
            check(seg, after);
            check(before, seg);
            split += 2;
          }
        }
      }
    }
  }
  set_force_exact(false);
  CHECK(checked > 4000);
  CHECK(found > 500);
  CHECK(split > 300);
  CHECK(vertical > 500);
}

TEST_CASE("forget_exact: a lazy point recomputes the same exact value", "[kernel][constructions]") {
  // (0,0)-(3,1) and (0,1)-(3,0) cross at (3/2, 1/2); (0,0)-(1,3) and (0,1)-(3,0) at (3/10, 9/10).
  for (const auto& [a, b, c, d] : {std::array<Point, 4>{Point{0, 0}, Point{3, 1}, Point{0, 1}, Point{3, 0}},
                                   std::array<Point, 4>{Point{0, 0}, Point{1, 3}, Point{0, 1}, Point{3, 0}}}) {
    RootPoint p;
    REQUIRE(intersect_lines(a, b, c, d, &p));
    const RootPoint copy = p;  // shares the recipe
    const RootPoint::Exact before = p.exact();
    const bool lazy = !p.is_double();
    if (lazy) CHECK(p.has_exact());
    p.forget_exact();
    if (lazy) CHECK_FALSE(copy.has_exact());  // dropped for every sharer
    const RootPoint::Exact after = copy.exact();
    CHECK(after.ax == before.ax);
    CHECK(after.ay == before.ay);
    CHECK(after.c == before.c);
    CHECK(compare_xy(p, copy) == Comparison::Equal);
  }
  // A point given by its exact coordinates keeps them (nothing to recompute from).
  const RootPoint given(Rational(1, 3), Rational(2, 3));
  given.forget_exact();
  CHECK(given.has_exact());
  CHECK(given.exact().ax == Rational(1, 3));
}

TEST_CASE("intersect_lines: crossings agree with rational arithmetic and lie in their enclosures", "[kernel][constructions]") {
  // The exact crossing runs on integers (in 128 bits when the aligned coordinates are small, on
  // GMP integers otherwise); the reference here is the textbook formula in rationals.
  Rng rng(20261214);
  const auto reference = [](Point a, Point b, Point c, Point d, Rational* x, Rational* y) {
    const Rational ax(a.x), ay(a.y), ux = Rational(b.x) - ax, uy = Rational(b.y) - ay;
    const Rational vx = Rational(d.x) - Rational(c.x), vy = Rational(d.y) - Rational(c.y);
    const Rational den = ux * vy - uy * vx;
    if (sgn(den) == 0) return false;
    const Rational l = ((Rational(c.x) - ax) * vy - (Rational(c.y) - ay) * vx) / den;
    *x = ax + l * ux;
    *y = ay + l * uy;
    return true;
  };
  std::uniform_int_distribution<int> small(-20, 20), kind(0, 7);
  std::uniform_real_distribution<double> unit(-1, 1);
  int fast = 0, checked = 0, parallel = 0, enclosed = 0, narrow = 0, tightened = 0, much_tighter = 0;
  for (int i = 0; i < 8000; ++i) {
    const int k = kind(rng);
    const auto make = [&]() -> double {
      switch (k >= 6 ? 4 : k) {  // kinds 6 and 7: generic points, made ill-conditioned below
        case 0: return small(rng);                                   // a grid
        case 1: return std::ldexp(small(rng), -7);                   // a grid scaled by 2^-7
        case 2: return std::ldexp(small(rng), 28);                   // near the 2^31 limit
        case 3: return (1 << 30) + small(rng);                       // across it (differences small)
        case 4: return unit(rng) * 1000;                             // generic doubles
        default: return std::ldexp(unit(rng), small(rng) * 40);      // wild exponents
      }
    };
    const Point a{make(), make()}, b{make(), make()}, c{make(), make()};
    Point d{make(), make()};
    if (k <= 1 && i % 10 == 0) d = Point{c.x + (b.x - a.x), c.y + (b.y - a.y)};  // parallel on purpose (exact there)
    // Nearly parallel lines (the crossing far from its inputs' accuracy: the enclosure is wide), and
    // lines crossing near an end of one of them (N nearly zero).
    if (k == 6) d = Point{c.x + (b.x - a.x) * (1 + std::ldexp(unit(rng), -small(rng) - 30)), c.y + (b.y - a.y)};
    const Point c2 = k == 7 ? Point{a.x + std::ldexp(unit(rng), -40), a.y + std::ldexp(unit(rng), -40)} : c;
    Rational rx, ry;
    const bool crosses = reference(a, b, c2, d, &rx, &ry);
    for (const bool exact_only : {false, true}) {
      set_force_exact(exact_only);
      RootPoint p;
      const bool got = intersect_lines(a, b, c2, d, &p);
      set_force_exact(false);
      if (!crosses) {
        // Parallel lines: the exact path says so; the filtered one never claims a crossing it
        // cannot certify (it defers to the exact path when the determinant's sign is unknown).
        CHECK_FALSE(got);
        parallel += exact_only;
        continue;
      }
      REQUIRE(got);
      // The enclosure made before any exact arithmetic contains the exact crossing.
      const Interval ex = p.x_approx(), ey = p.y_approx();
      const auto in = [](const Interval& v, const Rational& r) {  // (overflowed bounds are infinite)
        if (std::isnan(v.lo()) || std::isnan(v.hi())) return true;  // no enclosure: every filter defers
        return (std::isinf(v.lo()) || Rational(v.lo()) <= r) && (std::isinf(v.hi()) || r <= Rational(v.hi()));
      };
      const bool inside = in(ex, rx) && in(ey, ry);
      CHECK(inside);
      enclosed += inside && !exact_only;
      const double w = std::max(ex.hi() - ex.lo(), ey.hi() - ey.lo());
      const double m = std::max({std::fabs(rx.get_d()), std::fabs(ry.get_d()), 1e-300});
      narrow += !exact_only && w <= 1e-13 * m;
      // The second stage (RootPoint::tightened): still contains the crossing, within the first.
      if (!exact_only && !p.is_double()) {
        RootPoint::TightBox box;
        if (p.tight_box(&box)) {  // its long double bounds too (as two doubles each: exact)
          const bool okb = exact_value(box.x0) <= rx && rx <= exact_value(box.x1) && exact_value(box.y0) <= ry && ry <= exact_value(box.y1);
          CHECK(okb);
        }
        Interval tx, ty;
        if (p.tightened(&tx, &ty)) {
          CHECK(in(tx, rx));
          CHECK(in(ty, ry));
          CHECK((ex.lo() <= tx.lo() && tx.hi() <= ex.hi() && ey.lo() <= ty.lo() && ty.hi() <= ey.hi()));
          ++tightened;
          much_tighter += std::max(tx.hi() - tx.lo(), ty.hi() - ty.lo()) * 100 <= w;
        }
      }
      const RootPoint::Exact e = p.exact();
      CHECK(e.ax == rx);
      CHECK(e.ay == ry);
      CHECK(sgn(e.c) == 0);
      ++checked;
    }
    fast += k <= 2;
  }
  CHECK(checked > 14000);
  CHECK(parallel > 100);
  CHECK(fast > 1500);
  CHECK(enclosed > 7000);
  CHECK(narrow > 4000);  // most enclosures are a few ulps wide (the generic and grid cases)
  if (std::numeric_limits<long double>::digits >= 64) {  // x87 extended: the second stage exists
    CHECK(tightened > 2000);
    CHECK(much_tighter > 1000);  // wide first enclosures (ill-conditioned kinds) shrink the most
  }
}

TEST_CASE("a crossing a few ulps from a vertex is told apart without exact arithmetic", "[kernel][constructions][degenerate]") {
  // From the tiger (SVG relative coordinates): a path closes 7e-15 below its start, so two of its
  // segments cross about 4 ulps left of x = 50.399. The first enclosure (12 ulps wide) contains
  // 50.399; the second stage's does not.
  const Point a{41.57, 55.617}, b{50.399, 59.933}, c{45.455, 58.833999999999996}, d{50.399, 59.93299999999999};
  RootPoint p;
  REQUIRE(intersect_lines(a, b, c, d, &p));
  REQUIRE_FALSE(p.is_double());
  const RootPoint end(b);
  reset_filter_stats();
  CHECK(compare_x(p, end) == Comparison::Smaller);
  CHECK(compare_y(p, end) == Comparison::Smaller);
  const Rational x = p.exact().ax, y = p.exact().ay;
  CHECK(x < Rational(b.x));
  CHECK(y < Rational(b.y));
  if (std::numeric_limits<long double>::digits >= 64) CHECK(filter_stats(Predicate::CompareX).exact == 0);
}

TEST_CASE("orientation of two doubles and a crossing nearly on their line: the long double stage agrees with rationals",
          "[kernel][predicates][degenerate]") {
  // b is a rounded point of the line from a through (about) the crossing q, so (a, b, q) is a
  // sliver: the sign lies far below the double enclosure's width. Each answer is checked against
  // the forced-exact one; where long double is wider than double, most need no exact stage.
  Rng rng(20261219);
  std::uniform_real_distribution<double> unit(-1, 1), far(1.5, 40);
  int checked = 0, undecided_before = 0, exact_after = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point p0{unit(rng) * 100, unit(rng) * 100}, p1{unit(rng) * 100, unit(rng) * 100};
    const Point p2{unit(rng) * 100, unit(rng) * 100}, p3{unit(rng) * 100, unit(rng) * 100};
    RootPoint q;
    if (!intersect_lines(p0, p1, p2, p3, &q) || q.is_double()) continue;
    const Point qa = q.approx();
    const Point a{unit(rng) * 100, unit(rng) * 100};
    const double k = far(rng);
    const Point b{a.x + k * (qa.x - a.x), a.y + k * (qa.y - a.y)};
    set_force_exact(true);
    const std::optional<Orientation> expected = orientation(RootPoint(a), RootPoint(b), q);
    set_force_exact(false);
    REQUIRE(expected);
    q.forget_exact();  // (a point with a known exact value skips the second stage)
    for (int rot = 0; rot < 3; ++rot) {  // the lazy point in each position
      reset_filter_stats();
      const std::optional<Orientation> got = rot == 0 ? orientation(RootPoint(a), RootPoint(b), q)
                                             : rot == 1 ? orientation(q, RootPoint(a), RootPoint(b))
                                                        : orientation(RootPoint(b), q, RootPoint(a));
      REQUIRE(got);
      CHECK(*got == *expected);
      exact_after += filter_stats(Predicate::Orientation).exact > 0;
      ++checked;
    }
    // Exactly on the line of two of its inputs: collinear, whatever the bounds say about the box.
    CHECK(orientation(RootPoint(p0), RootPoint(p1), q) == Collinear);
    CHECK(orientation(q, RootPoint(p2), RootPoint(p3)) == Collinear);
    const Interval d = (Interval(a.x) - q.x_approx()) * (Interval(b.y) - q.y_approx()) -
                       (Interval(a.y) - q.y_approx()) * (Interval(b.x) - q.x_approx());
    undecided_before += !d.sign() || *d.sign() == Sign::Zero;
  }
  CHECK(checked > 50000);
  CHECK(undecided_before > 5000);  // the first stage alone cannot decide these
  if (std::numeric_limits<long double>::digits >= 64) CHECK(exact_after * 4 < checked);
}

TEST_CASE("orientation over a long double box claims only certain signs at the rounding noise", "[kernel][predicates][degenerate]") {
  // Corners a + s (b - a), moved off the line by about the rounding noise of long double: an
  // evaluation without its error bound gets many signs wrong. Every sign claimed must be
  // the exact one (the corner converted exactly through two doubles).
  if (std::numeric_limits<long double>::digits < 64) return;  // no long double stage here
  Rng rng(20261220);
  std::uniform_real_distribution<double> unit(-1, 1);
  int claimed = 0, zero = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point a{unit(rng) * 100, unit(rng) * 100}, b{unit(rng) * 100, unit(rng) * 100};
    const long double s = 0.1L + static_cast<long double>(std::fabs(unit(rng)));
    // ... moved off the line by 2^-72 .. 2^-56 of the segment's length squared: around the noise.
    const long double dx = static_cast<long double>(b.x) - a.x, dy = static_cast<long double>(b.y) - a.y;
    const long double off = std::ldexp(static_cast<long double>(unit(rng)), -56 - static_cast<int>(std::fabs(unit(rng)) * 16));
    const long double qx = a.x + s * dx - off * dy, qy = a.y + s * dy + off * dx;
    const RootPoint::TightBox box{qx, qx, qy, qy};
    const Rational d = (Rational(b.x) - Rational(a.x)) * (exact_value(qy) - Rational(a.y)) -
                       (Rational(b.y) - Rational(a.y)) * (exact_value(qx) - Rational(a.x));
    zero += sgn(d) == 0;
    const std::optional<Sign> got = detail::orientation_box(a, b, box);
    if (!got) continue;
    ++claimed;
    CHECK(static_cast<int>(*got) == sgn(d));
  }
  CHECK(claimed < 20000);  // most are noise: no claim
  CHECK(zero < 20000);
}

TEST_CASE("circle-circle crossings on integers agree with the rational formula", "[kernel][constructions]") {
  // Circles through three points: the exact crossings (forced, and lazy points' recipes) run on
  // the circles' integer forms; the reference is the textbook formula on their rational centres
  // and squared radii. Small grids give tangencies (one point, multiplicity 2).
  Rng rng(20261215);
  std::uniform_int_distribution<int> small(-2, 2), kind(0, 5), e(-40, 40);
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto reference = [](const Circle& c1, const Circle& c2) {
    std::vector<RootIntersection> out;
    const Rational dx = c2.cx() - c1.cx(), dy = c2.cy() - c1.cy();
    const Rational D = dx * dx + dy * dy;
    const Rational t0 = (D + c1.r2() - c2.r2()) / (2 * D);
    const Rational h2 = c1.r2() - t0 * t0 * D;
    const Rational bx = c1.cx() + t0 * dx, by = c1.cy() + t0 * dy;
    if (sgn(h2) == 0) out.push_back({RootPoint(bx, by), 2});
    if (sgn(h2) > 0) {
      const Rational k = h2 / D;
      out.push_back({RootPoint(bx, -dy, by, dx, k), 1});
      out.push_back({RootPoint(bx, dy, by, -dx, k), 1});
    }
    return out;
  };
  int tangent = 0, two = 0, checked = 0;
  for (int i = 0; i < 6000; ++i) {
    const int k = kind(rng);
    const int scale = e(rng);
    const auto make = [&]() -> Point {
      switch (k) {
        case 0:
        case 4: return {double(small(rng)), double(small(rng))};                                     // a grid
        case 1:
        case 5: return {std::ldexp(small(rng), scale), std::ldexp(small(rng), scale)};               // scaled
        case 2: return {std::ldexp(unit(rng), scale), std::ldexp(unit(rng), scale)};                 // generic
        default: return {std::ldexp(unit(rng), e(rng) / 4), std::ldexp(unit(rng), e(rng) / 4)};      // mixed exponents
      }
    };
    const Point a = make(), b = make(), c = make(), p = make(), q = make(), r = make();
    if (orientation(a, b, c) == Collinear || orientation(p, q, r) == Collinear) continue;
    const Circle c1 = Circle::through(a, b, c), c2 = Circle::through(p, q, r);
    if (c1.cx() == c2.cx() && c1.cy() == c2.cy()) continue;  // same centre: the rational path
    const std::vector<RootIntersection> want = reference(c1, c2);
    for (const bool force : {true, false}) {
      set_force_exact(force);
      // Fresh circles: their exact values not yet computed, so the integer path runs.
      const CircleIntersection got = intersect(Circle::through(a, b, c), Circle::through(p, q, r));
      set_force_exact(false);
      REQUIRE(got.points.size() == want.size());
      for (const RootIntersection& g : got.points) {
        const RootPoint::Exact x = g.point.exact();  // a lazy point computes it by its recipe
        bool found = false;
        for (const RootIntersection& w : want) {
          const RootPoint::Exact y = w.point.exact();
          found = found || (x.ax == y.ax && x.bx == y.bx && x.ay == y.ay && x.by == y.by && x.c == y.c &&
                            g.multiplicity == w.multiplicity);
        }
        CHECK(found);
      }
    }
    tangent += want.size() == 1;
    two += want.size() == 2;
    ++checked;
  }
  CHECK(checked > 4000);
  CHECK(tangent > 10);
  CHECK(two > 400);
}

TEST_CASE("a crossing met again through other pieces of the same supports is the piece end it equals",
          "[kernel][constructions]") {
  // A strand starting at a crossing of two circles (or of a line and a circle) is intersected
  // again with a piece of the same supports: the crossing is computed anew, and is recognised as
  // that end (the same representation) instead of being compared with it exactly.
  Rng rng(20261216);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const auto k1 = std::make_shared<const Circle>(Circle::through({coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}));
    const bool line = i % 2 == 1;
    const auto k2 = std::make_shared<const Circle>(Circle::through({coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}));
    std::vector<XCurve> first;  // the two halves of k1
    for (const bool upper : {false, true}) first.push_back(XCurve::arc(k1, upper, k1->leftmost(), k1->rightmost(), true));
    std::vector<XCurve> second;
    if (line) {
      const Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
      if (a.x == b.x) continue;
      second.push_back(make_x_monotone(Segment{a, b}).front());
    } else {
      for (const bool upper : {false, true}) second.push_back(XCurve::arc(k2, upper, k2->leftmost(), k2->rightmost(), true));
    }
    for (const XCurve& c1 : first)
      for (const XCurve& c2 : second) {
        for (const RootIntersection& r : intersect(c1, c2).points) {
          if (r.point.is_double() || compare_xy(r.point, c1.right()) != Comparison::Smaller) continue;
          const XCurve rest = c1.with_ends(r.point, c1.right());  // a strand of c1 starting there
          reset_filter_stats();
          const XIntersection again = intersect(rest, c2);
          const std::uint64_t exact = filter_stats_total().exact;
          bool found = false;
          for (const RootIntersection& q : again.points) found = found || q.point.shares_exact(r.point);
          CHECK(found);
          CHECK(exact == 0);
          ++checked;
        }
      }
  }
  CHECK(checked > 100);
}
