// Arrangement: properties that must hold on every input, and small cases whose counts and areas
// follow from elementary geometry.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "sweep.hpp"  // (internal: arrangement/src)

#include "arrangement_families.hpp"

using namespace arcsweep;

namespace {

constexpr double kPi = 3.14159265358979323846;

Arrangement build(const std::vector<CurveRecord>& c) {
  ArrangementOptions o;
  o.validate = true;
  Arrangement a = build_arrangement(c, o).value();
  REQUIRE(a.validate().empty());
  return a;
}

std::vector<CurveRecord> polygon(const std::vector<Point>& p) {
  std::vector<CurveRecord> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back(Segment{p[i], p[(i + 1) % p.size()]});
  return out;
}

double odd_face_area(const Arrangement& a) {
  double s = 0;
  for (std::size_t f = 1; f < a.number_of_faces(); ++f)
    if (a.faces()[f].winding % 2 != 0) s += std::fabs(a.face_area(FaceId(static_cast<std::uint32_t>(f))));
  return s;
}

}  // namespace

TEST_CASE("a square: 4 vertices, 4 edges, 2 faces", "[arrangement]") {
  const Arrangement a = build(polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  CHECK(a.number_of_vertices() == 4);
  CHECK(a.number_of_edges() == 4);
  CHECK(a.number_of_faces() == 2);
  CHECK(a.closed());
  CHECK(a.filled_area(FillRule::EvenOdd).value() == Approx(16).epsilon(1e-15));
  CHECK(a.faces()[1].winding == 1);
}

TEST_CASE("a square traversed twice: even-odd area 0, nonzero area 16", "[arrangement]") {
  std::vector<CurveRecord> c = polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const std::vector<CurveRecord> again = c;
  c.insert(c.end(), again.begin(), again.end());
  const Arrangement a = build(c);
  CHECK(a.number_of_edges() == 4);  // coinciding edges are one edge remembering both curves
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) CHECK(a.curves(EdgeId(e)).size() == 2);
  CHECK(a.faces()[1].winding == 2);
  CHECK(a.filled_area(FillRule::EvenOdd).value() == 0);
  CHECK(a.filled_area(FillRule::NonZero).value() == Approx(16));
  CHECK(a.filled_area(FillRule::Negative).value() == 0);
}

TEST_CASE("a square and its reverse cancel; clockwise is negative", "[arrangement]") {
  std::vector<CurveRecord> cw = polygon({{0, 0}, {0, 4}, {4, 4}, {4, 0}});
  const Arrangement a = build(cw);
  CHECK(a.faces()[1].winding == -1);
  CHECK(a.filled_area(FillRule::Negative).value() == Approx(16));
  CHECK(a.filled_area(FillRule::Positive).value() == 0);
  std::vector<CurveRecord> both = polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  both.insert(both.end(), cw.begin(), cw.end());
  const Arrangement b = build(both);
  CHECK(b.faces()[1].winding == 0);
  CHECK(b.filled_area(FillRule::NonZero).value() == 0);
}

TEST_CASE("a circle: 2 vertices, 2 edges, 2 faces, area pi r^2", "[arrangement]") {
  const Arrangement a = build({CircleRecord{{1, 2}, 3}});
  CHECK(a.number_of_vertices() == 2);
  CHECK(a.number_of_edges() == 2);
  CHECK(a.number_of_faces() == 2);
  CHECK(a.faces()[1].winding == 1);
  CHECK(a.filled_area(FillRule::NonZero).value() == Approx(kPi * 9).epsilon(1e-14));
}

TEST_CASE("nested and disjoint components: holes come from the sweep", "[arrangement]") {
  // Two disjoint squares inside a big one, and a circle inside one of them.
  std::vector<CurveRecord> c = polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  for (const auto& s : polygon({{1, 1}, {4, 1}, {4, 4}, {1, 4}})) c.push_back(s);
  for (const auto& s : polygon({{6, 6}, {9, 6}, {9, 9}, {6, 9}})) c.push_back(s);
  c.push_back(CircleRecord{{2.5, 2.5}, 1});
  const Arrangement a = build(c);
  CHECK(a.number_of_components() == 4);
  CHECK(a.number_of_faces() == 5);
  // The big square's face has two holes; the unbounded face has one.
  std::size_t with_two = 0;
  for (std::uint32_t f = 0; f < a.number_of_faces(); ++f) with_two += a.holes(FaceId(f)).size() == 2;
  CHECK(with_two == 1);
  CHECK(a.holes(FaceId(0)).size() == 1);
  std::size_t all = 0;  // every component is a hole of exactly one face (the outermost: the unbounded one)
  for (std::uint32_t f = 0; f < a.number_of_faces(); ++f) all += a.holes(FaceId(f)).size();
  CHECK(all == a.number_of_components());
  // Faces: 100 - 9 - 9 (winding 1), 9 - pi (2), 9 (2), pi (3).
  CHECK(a.filled_area(FillRule::NonZero).value() == Approx(100).epsilon(1e-14));
  CHECK(a.filled_area(FillRule::EvenOdd).value() == Approx(100 - 18 + kPi).epsilon(1e-14));
  CHECK(odd_face_area(a) == Approx(a.filled_area(FillRule::EvenOdd).value()).epsilon(1e-14));
}

TEST_CASE("the bundled sample", "[arrangement]") {
  const auto file = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/sample.curves");
  REQUIRE(file.ok());
  const Arrangement a = build(file->records);
  CHECK(a.skipped() == 1);
  CHECK(a.closed());
  // Square 16, circle pi 1.5^2, stadium 4*4 + pi 2^2; the star's points once, its pentagon twice.
  const double nonzero = a.filled_area(FillRule::NonZero).value();
  const double evenodd = a.filled_area(FillRule::EvenOdd).value();
  CHECK(nonzero > evenodd);
  CHECK(odd_face_area(a) == Approx(evenodd).epsilon(1e-14));
}

TEST_CASE("face areas: made on first use, the same from several threads and in copies", "[arrangement]") {
  // Two overlapping squares (0..4 and 2..6, counterclockwise) and a unit square apart (clockwise,
  // winding -1): faces of area 12, 12, 4 (the overlap, winding 2) and 1 (a face's area is that of
  // its own boundary, whatever the direction of the input curves).
  std::vector<CurveRecord> c = polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  for (const CurveRecord& r : polygon({{2, 2}, {6, 2}, {6, 6}, {2, 6}})) c.push_back(r);
  for (const CurveRecord& r : polygon({{10, 0}, {10, 1}, {11, 1}, {11, 0}})) c.push_back(r);
  const Arrangement a = build(c);
  REQUIRE(a.number_of_faces() == 5);
  const Arrangement copy = a;  // before any area was asked for
  std::vector<double> seen[4];
  std::vector<std::thread> threads;
  for (auto& s : seen)
    threads.emplace_back([&a, &s] {
      for (std::uint32_t f = 0; f < a.number_of_faces(); ++f) s.push_back(a.face_area(FaceId(f)));
    });
  for (std::thread& t : threads) t.join();
  std::vector<double> sorted = seen[0];
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == std::vector<double>{0, 1, 4, 12, 12});  // the unbounded face's is 0
  for (const auto& s : seen) CHECK(s == seen[0]);
  for (std::uint32_t f = 0; f < a.number_of_faces(); ++f) CHECK(copy.face_area(FaceId(f)) == seen[0][f]);
  CHECK(a.filled_area(FillRule::NonZero).value() == 29);
  CHECK(a.filled_area(FillRule::EvenOdd).value() == 25);
}

TEST_CASE("open curves: no winding numbers, no areas", "[arrangement]") {
  const Arrangement a = build({Segment{{0, 0}, {1, 1}}, Segment{{0, 1}, {1, 0}}});
  CHECK(a.number_of_vertices() == 5);
  CHECK(a.number_of_edges() == 4);
  CHECK(a.number_of_faces() == 1);
  CHECK_FALSE(a.closed());
  CHECK_FALSE(a.filled_area(FillRule::EvenOdd).has_value());
  CHECK_FALSE(a.warnings().empty());
}

TEST_CASE("degenerate configurations", "[arrangement][degenerate]") {
  SECTION("many segments through one point") {
    std::vector<CurveRecord> c;
    for (int k = 0; k < 8; ++k) c.push_back(Segment{{-double(k + 1), -1.0 * (k % 3)}, {double(k + 1), 1.0 * (k % 3)}});
    const Arrangement a = build(c);
    // Segments through the origin with slopes (k%3)/(k+1): distinct slopes except overlaps.
    CHECK(a.number_of_vertices() >= 9);
  }
  SECTION("a T-junction and a vertical segment through crossings") {
    const Arrangement a = build({Segment{{0, 0}, {4, 0}}, Segment{{2, 0}, {2, 3}}, Segment{{0, 1}, {4, 2}},
                                 Segment{{2, -1}, {2, 5}}});
    CHECK(a.number_of_vertices() == 9);
  }
  SECTION("tangent circles") {
    const Arrangement a = build({CircleRecord{{0, 0}, 5}, CircleRecord{{10, 0}, 5}, CircleRecord{{2, 0}, 3}});
    // (5,0) is shared by all three; (-5,0), (15,0), (-1,0) are extreme points.
    CHECK(a.number_of_vertices() == 4);
    CHECK(a.number_of_edges() == 6);
    CHECK(a.number_of_faces() == 4);
  }
  SECTION("an arc overlapping a circle") {
    const Arrangement a = build({CircleRecord{{0, 0}, 5}, ArcRecord{{3, 4}, {0, 5}, {-3, 4}}});
    CHECK(a.number_of_vertices() == 4);
    CHECK(a.number_of_edges() == 4);
  }
}

TEST_CASE("random segments: validate, Euler and the area identity", "[arrangement][random]") {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> g(0, 8);
  for (int round = 0; round < 40; ++round) {
    std::vector<Point> pts;
    for (int i = 0; i < 6 + round % 7; ++i) pts.push_back({double(g(rng)), double(g(rng))});
    std::vector<CurveRecord> c = polygon(pts);
    const Arrangement a = build(c);
    CHECK(a.closed());
    CHECK(odd_face_area(a) == Approx(a.filled_area(FillRule::EvenOdd).value()).margin(1e-12));
  }
}

TEST_CASE("regression: circles offset by a subnormal have finite areas", "[arrangement][degenerate]") {
  // Found by fuzz_arrangement: the intersection points' root was ~1e615 (outside the double range),
  // so their enclosures overflowed and the areas came out NaN. Roots are now scaled into [1, 4).
  const Arrangement a = build({CircleRecord{{-3, 0}, 0.5}, CircleRecord{{-3, 1.251060814876255e-308}, 0.5}});
  CHECK(a.number_of_vertices() == 6);
  REQUIRE(a.closed());
  const double nz = a.filled_area(FillRule::NonZero).value();
  CHECK(std::isfinite(nz));
  CHECK(nz == Approx(kPi * 0.25).epsilon(1e-12));
  for (const auto& v : a.vertices()) CHECK(std::isfinite(v.point.approx().x));
}

TEST_CASE("circular segments: short arcs (by the chord) and long ones (by the angle) against a long double reference",
          "[arrangement]") {
  // area_term(u, v, circle, ...) about o = u is the circular segment alone (its chord term is 0).
  // Reference: r^2 (theta - sin theta) / 2 in long double for the angle theta of the rounded
  // points about the centre, theta - sin theta by its Taylor series in theta below 0.5 (where the
  // difference would cancel). The points are rounded to doubles, so the reference is the area of
  // a slightly different arc: the bound allows that (below), and the switch between the two
  // formulas (theta about 0.2507) is crossed many times.
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> centre(-500, 500), radius(0.5, 300), start(-3.0, 3.0), logt(std::log(1e-3), std::log(3.0));
  int by_chord = 0, by_angle = 0;
  for (int i = 0; i < 20000; ++i) {
    const double cx = centre(rng), cy = centre(rng), r = radius(rng);
    const Circle c(Point{cx, cy}, r);
    const long double t0 = i % 4 == 0 ? 0.2 + 0.1 * (i % 7) / 7.0 : std::exp(logt(rng));  // near the switch a quarter of the time
    const long double a0 = start(rng), a1 = a0 + t0;
    const Point u{static_cast<double>(cx + r * std::cos(a1)), static_cast<double>(cy + r * std::sin(a1))};
    const Point v{static_cast<double>(cx + r * std::cos(a0)), static_cast<double>(cy + r * std::sin(a0))};
    // The counterclockwise arc from v to u, and its angle.
    const long double ax = u.x - cx, ay = u.y - cy, bx = v.x - cx, by = v.y - cy;
    const long double theta = std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
    long double tms;
    if (theta < 0.5L) {
      const long double t2 = theta * theta;
      long double term = theta * t2 / 6;
      tms = 0;
      for (int k = 0; k < 12; ++k) {
        tms += term;
        term *= -t2 / ((2 * k + 4) * (2 * k + 5));
      }
    } else {
      tms = theta - std::sin(theta);
    }
    const long double ref = 0.5L * static_cast<long double>(r) * r * tms;
    // Pieces lie on one half of their circle: skip arcs that cross the centre's horizontal.
    if (std::sin(a0) * std::sin(a1) <= 0) continue;
    const bool upper = std::sin(a0) > 0;
    // The arc runs counterclockwise from v to u, so the path u -> v along it runs clockwise and
    // its segment counts negative; left_to_right says whether u is the left end.
    const double got = area_term(u, v, &c, upper, /*left_to_right=*/u.x < v.x, u);
    // The comparison allows the points' rounding (relative to the chord, about 2^-52 (|c| + r) /
    // (r theta)) twelve times (the area goes as the chord cubed; the rest is slack) plus 1e-15;
    // a series cut too early near the switch exceeds that (checked: a switch at theta 0.505, or
    // one coefficient 10 % off, fails hundreds of these).
    const long double noise = 0x1p-52L * (std::fabs(cx) + std::fabs(cy) + r) / (r * theta);
    CHECK(std::fabs(static_cast<long double>(-got) - ref) <= (12 * noise + 1e-15L) * ref);
    (theta <= 0.2507L ? by_chord : by_angle)++;
  }
  CHECK(by_chord > 1000);
  CHECK(by_angle > 1000);
}

namespace {

// What a sweep reports, in a form that does not depend on the subcurves' indices: the vertices in
// order, and every edge as (left vertex, right vertex, its input curves and their directions).
struct Reported : SweepVisitor {
  std::vector<RootPoint> vertices;
  std::vector<std::vector<std::uint32_t>> edges;
  void event(const SweepEvent& ev) override {
    vertices.push_back(ev.point);
    for (const SweepEdge& x : ev.arriving) {
      std::vector<std::uint32_t> e{x.left.index, ev.vertex.index};
      for (const CurveRef& r : x.curves) e.push_back(2 * r.curve + r.rightward);
      std::sort(e.begin() + 2, e.end());
      edges.push_back(e);
    }
  }
};

Reported swept(const BigVector<Subcurve>& subcurves) {
  Reported r;
  sweep(subcurves, r);
  std::sort(r.edges.begin(), r.edges.end());
  return r;
}

}  // namespace

TEST_CASE("sort_subcurves: the sweep's order, a permutation, and the same sweep either way", "[arrangement][sweep]") {
  const std::vector<std::vector<CurveRecord>> inputs = {
      families::grid_segments(400, 3, 6),  // overlaps and shared ends: many ties in the order
      families::mixed(150, 4),             // arcs: ends that are not doubles
      families::closed_arc_paths(20, 5, 6),
      families::short_segments(5000, 7, 1000, 20),  // as many pieces as build_arrangement reorders
  };
  for (const std::vector<CurveRecord>& c : inputs) {
    const Subcurves given = make_subcurves(c);
    BigVector<Subcurve> sorted = given.subcurves;
    sort_subcurves(sorted);
    REQUIRE(sorted.size() == given.subcurves.size());
    for (std::size_t i = 1; i < sorted.size(); ++i) CHECK_FALSE(xy_less(sorted[i].curve.left(), sorted[i - 1].curve.left()));
    // A permutation: the same subcurves (input index and ends), and ties in their given order.
    const auto id = [](const Subcurve& p) {
      const Point l = p.curve.left().approx(), r = p.curve.right().approx();
      return std::make_tuple(p.input, l.x, l.y, r.x, r.y);
    };
    std::vector<decltype(id(sorted[0]))> a, b;
    for (const Subcurve& p : given.subcurves) a.push_back(id(p));
    for (const Subcurve& p : sorted) b.push_back(id(p));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    CHECK(a == b);
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (compare_xy(sorted[i].curve.left(), sorted[i - 1].curve.left()) == Comparison::Equal)
        CHECK(sorted[i - 1].input <= sorted[i].input);  // make_subcurves emits them by input index
    // The sweep does not depend on the order it is given the subcurves in.
    const Reported x = swept(given.subcurves), y = swept(sorted);
    REQUIRE(x.vertices.size() == y.vertices.size());
    for (std::size_t v = 0; v < x.vertices.size(); ++v) CHECK(compare_xy(x.vertices[v], y.vertices[v]) == Comparison::Equal);
    CHECK(x.edges == y.edges);
  }
}

TEST_CASE("sweep: a visitor may run another sweep from its callbacks, and kept buffers do not leak between sweeps",
          "[arrangement][sweep]") {
  // Sweeps keep their work lists per thread between calls (src/thread_work.hpp); a sweep started
  // while one runs on the same thread gets fresh lists. Both must report what they report alone,
  // and a sweep after a large one what it reported before it.
  const Subcurves small = make_subcurves(families::grid_segments(60, 5, 4));
  const Subcurves large = make_subcurves(families::short_segments(20000, 3, 1000, 20));
  const Reported alone = swept(small.subcurves), large_alone = swept(large.subcurves);
  struct Nesting : Reported {
    const BigVector<Subcurve>* inner_subcurves = nullptr;
    Reported inner;
    bool ran = false;
    void event(const SweepEvent& ev) override {
      Reported::event(ev);
      if (!ran) {
        ran = true;
        sweep(*inner_subcurves, inner);
        std::sort(inner.edges.begin(), inner.edges.end());
      }
    }
  };
  Nesting outer;
  outer.inner_subcurves = &large.subcurves;
  sweep(small.subcurves, outer);
  std::sort(outer.edges.begin(), outer.edges.end());
  REQUIRE(outer.ran);
  CHECK(outer.edges == alone.edges);
  CHECK(outer.vertices.size() == alone.vertices.size());
  CHECK(outer.inner.edges == large_alone.edges);
  CHECK(swept(small.subcurves).edges == alone.edges);  // after the large one: trimmed, refilled
}

TEST_CASE("sweep: each edge is opened once and closed once, with one number, and `below` names an open edge",
          "[arrangement][sweep]") {
  // The visitor's contract (sweep.hpp, SweepEvent): edges are numbered in the order they open;
  // an arriving edge carries the left vertex and rank it opened with; `below` is set only when
  // nothing arrives, and names an edge open at that moment.
  struct Contract : SweepVisitor {
    struct Opened {
      std::uint32_t left, rank, support;
      bool closed = false;
    };
    std::vector<Opened> opened;
    std::size_t events = 0, closed = 0, belows = 0, problems = 0;
    void event(const SweepEvent& ev) override {
      problems += ev.vertex.index != events++;
      problems += !ev.arriving.empty() && ev.below.valid();
      if (ev.below.valid()) {
        ++belows;
        problems += ev.below.index >= opened.size() || opened[ev.below.index].closed;
      }
      for (std::uint32_t k = 0; k < ev.arriving.size(); ++k) {
        const SweepEdge& x = ev.arriving[k];
        if (x.id.index >= opened.size() || opened[x.id.index].closed) {
          ++problems;
          continue;
        }
        Opened& o = opened[x.id.index];
        problems += o.left != x.left.index || o.rank != x.left_rank || o.support != x.support;
        o.closed = true;
        ++closed;
      }
      for (std::uint32_t k = 0; k < ev.leaving.size(); ++k) {
        const SweepEdge& x = ev.leaving[k];
        problems += x.id.index != opened.size() || x.left != ev.vertex || x.left_rank != k || x.curves.empty();
        opened.push_back({ev.vertex.index, k, x.support});
      }
    }
  };
  std::size_t belows = 0;
  for (const std::vector<CurveRecord>& c : {families::grid_segments(200, 3, 6), families::mixed(60, 2),
                                            families::closed_polygons(20, 6, 3, 200)}) {
    const Subcurves input = make_subcurves(c);
    Contract v;
    sweep(input.subcurves, v);
    const Arrangement a = build_arrangement(c).value();
    CHECK(v.problems == 0);
    CHECK(v.events == a.number_of_vertices());
    CHECK(v.opened.size() == a.number_of_edges());
    CHECK(v.closed == a.number_of_edges());
    belows += v.belows;
  }
  CHECK(belows > 0);  // (the inputs have vertices with nothing to their left above an edge)
}

TEST_CASE("arrangement: approx_precise puts a crossing of a nearly straight arc on both circles", "[arrangement]") {
  // Three collinear grid points rotated by 0.3 rad (as doubles) are no longer collinear: the
  // circle through them has a radius near 5.6e15, and the enclosure of the sweep's crossing of
  // that arc with an arc of radius 5 spans whole units (approx() gives its middle). The double
  // point's distance from each circle, from the exact residual (x - cx)^2 + (y - cy)^2 - r^2
  // over 2r, must be a rounding's.
  const ArcRecord straight{{6.615287194102083, 8.395262000365685}, {3.4537575200639257, 8.464037869507273}, {0.2922278460257677, 8.532813738648859}};
  const ArcRecord round{{1.8386047484740535, 6.917660967058987}, {2.5671969000799066, 11.330047336884089}, {6.09302264992099, 13.467464652655053}};
  const Arrangement a = build_arrangement({straight, round}).value();
  const auto distance = [](Point p, const Circle& c) {
    const Rational dx = Rational(p.x) - c.cx(), dy = Rational(p.y) - c.cy();
    return std::fabs(Rational(dx * dx + dy * dy - c.r2()).get_d()) / (2 * std::sqrt(c.r2().get_d()));
  };
  // Two constructed vertices, both on the round arc: its leftmost point and the crossing, whose
  // enclosure is the wide one.
  int constructed = 0, wide = 0;
  for (std::uint32_t v = 0; v < a.number_of_vertices(); ++v) {
    const RootPoint& p = a.vertex(VertexId(v)).point;
    if (p.is_double()) continue;  // the arcs' ends
    const double width = p.x_approx().hi() - p.x_approx().lo();
    const Point q = p.approx_precise();
    INFO("enclosure of x " << width << " wide; approx_precise (" << q.x << ", " << q.y << ")");
    CHECK(distance(q, make_arc(round).circle) < 1e-14);
    if (width > 1) {
      CHECK(distance(q, make_arc(straight).circle) < 1e-14);
      ++wide;
    }
    ++constructed;
  }
  CHECK(constructed == 2);
  CHECK(wide == 1);  // what this test is about
  CHECK(RootPoint(Point{0.1, -3}).approx_precise() == Point{0.1, -3});  // a double point is itself
}
