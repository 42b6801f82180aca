// Decomposition of the filled region into pseudo-trapezoids and triangles: an exact slab-by-slab
// check (every piece lies in a filled face, no two overlap, together they cover the filled region),
// area identities, and small cases whose counts follow from the definition.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "arrangement_families.hpp"
#include "decompose_check.hpp"

using namespace arcsweep;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr FillRule kRules[] = {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive, FillRule::Negative};

std::vector<CurveRecord> polygon(const std::vector<Point>& p) {
  std::vector<CurveRecord> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back(Segment{p[i], p[(i + 1) % p.size()]});
  return out;
}

Arrangement build(const std::vector<CurveRecord>& c) {
  ArrangementOptions o;
  o.validate = true;
  return build_arrangement(c, o).value();
}

Decomposition decomposed(const Arrangement& a, FillRule r, bool merge = true) {
  DecomposeOptions o;
  o.merge = merge;
  auto d = decompose(a, r, o);
  REQUIRE(d.ok());
  return std::move(d.value());
}

bool close_rel(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::max(std::fabs(a), std::fabs(b))); }

// triangulate(records, ...), the decomposition done during the sweep, against the DCEL's pipeline
// on the same input: the same corners (bit for bit) and the same triangles, in the same order; an
// error exactly where the DCEL's triangulation has none.
void check_swept(const Arrangement& a, const std::vector<CurveRecord>& c, FillRule r, bool merge) {
  DecomposeOptions o;
  o.merge = merge;
  const Decomposition d = decomposed(a, r, merge);
  for (const TriangleMethod method : {TriangleMethod::Trapezoids, TriangleMethod::Monotone}) {
    INFO("swept, method " << (method == TriangleMethod::Monotone ? "monotone" : "trapezoids") << ", merge " << merge);
    const auto dcel = triangulate(a, d, method);
    const auto swept = triangulate(c, r, method, o);
    REQUIRE(swept.ok() == dcel.ok());
    if (!dcel) {
      CHECK(swept.error().message.find("arc") != std::string::npos);
      continue;
    }
    CHECK(swept->fallback_pieces == dcel->fallback_pieces);
    REQUIRE(swept->vertices.size() == dcel->vertices.size());
    REQUIRE(swept->triangles.size() == dcel->triangles.size());
    bool same_vertices = true;
    for (std::size_t i = 0; i < dcel->vertices.size(); ++i)
      same_vertices = same_vertices && swept->vertices[i].x == dcel->vertices[i].x && swept->vertices[i].y == dcel->vertices[i].y;
    CHECK(same_vertices);
    CHECK(swept->triangles == dcel->triangles);
  }
}

// Everything that must hold for any closed input, under every rule, merged or not.
void check_all(const std::string& name, const std::vector<CurveRecord>& c, bool exact_slabs) {
  INFO(name << " (" << c.size() << " curves)");
  const Arrangement a = build(c);
  REQUIRE(a.closed());
  for (const FillRule r : kRules) {
    INFO("rule " << to_string(r));
    const Decomposition m = decomposed(a, r, true), u = decomposed(a, r, false);
    check_swept(a, c, r, true);
    check_swept(a, c, r, false);
    CHECK(m.trapezoids.size() <= u.trapezoids.size());
    CHECK(m.monotone_pieces <= m.trapezoids.size());
    CHECK(m.monotone_pieces == u.monotone_pieces);
    const double faces = a.filled_area(r).value();
    CHECK(close_rel(total_area(a, m), faces));
    CHECK(close_rel(total_area(a, u), faces));
    for (const Trapezoid& t : m.trapezoids) {
      CHECK(compare_x(a.vertex(t.left).point, a.vertex(t.right).point) == Comparison::Smaller);
      CHECK(area(a, t) > 0);
    }
    if (exact_slabs) {
      // Every corner that has an exact form lies exactly on its curve, at its wall's x.
      for (const Trapezoid& t : m.trapezoids) {
        for (int k = 0; k < 4; ++k) {
          const auto p = corner_point(a, t, k);
          const EdgeId e = corner_edge(t, k);
          const VertexId w = corner_wall(t, k);
          if (!p) {
            CHECK(a.curve(e).is_arc());  // only arcs at a one-root x lack an exact form
            CHECK_FALSE(a.vertex(w).point.is_rational());
            continue;
          }
          CHECK(on_curve(*p, a.curve(e)));
          CHECK(compare_x(*p, a.vertex(w).point) == Comparison::Equal);
        }
      }
      for (const Decomposition* d : {&m, &u}) {
        const decompose_check::SlabReport rep = decompose_check::check_slabs(a, *d);
        CHECK(rep.problems.empty());
        if (!rep.problems.empty()) FAIL_CHECK(rep.problems.front());
        CHECK(rep.skipped == 0);
      }
    }
    bool straight = true;
    for (const Trapezoid& t : m.trapezoids) straight = straight && is_straight(a, t);
    for (const TriangleMethod method : {TriangleMethod::Trapezoids, TriangleMethod::Monotone}) {
      const auto tri = triangulate(a, m, method);
      CHECK(tri.ok() == straight);
      if (!tri) continue;
      INFO("method " << (method == TriangleMethod::Monotone ? "monotone" : "trapezoids"));
      CHECK(close_rel(total_area(*tri), total_area(a, m)));
      CHECK(tri->triangles.size() <= 2 * m.trapezoids.size());
      CHECK(tri->fallback_pieces == 0);  // straight inputs: every corner is rational
      for (const auto& x : tri->triangles) {
        const Point p = tri->vertices[x[0]], q = tri->vertices[x[1]], s = tri->vertices[x[2]];
        CHECK((q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x) > 0);  // counterclockwise, not flat
      }
    }
  }
}

}  // namespace

TEST_CASE("decompose: a square is one piece, two triangles", "[decompose]") {
  const Arrangement a = build(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  const Decomposition d = decomposed(a, FillRule::NonZero);
  REQUIRE(d.trapezoids.size() == 1);
  CHECK(d.monotone_pieces == 1);
  CHECK(area(a, d.trapezoids[0]) == 1.0);
  const auto t = triangulate(a, d);
  REQUIRE(t);
  CHECK(t->triangles.size() == 2);
  CHECK(t->vertices.size() == 4);
  CHECK(total_area(*t) == 1.0);
  // Clockwise: winding -1, so only the negative and the symmetric rules fill it.
  const Arrangement cw = build(polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
  CHECK(decomposed(cw, FillRule::Positive).trapezoids.empty());
  CHECK(decomposed(cw, FillRule::Negative).trapezoids.size() == 1);
}

TEST_CASE("decompose: a square traversed twice", "[decompose]") {
  auto c = polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto again = c;
  c.insert(c.end(), again.begin(), again.end());
  const Arrangement a = build(c);
  CHECK(decomposed(a, FillRule::EvenOdd).trapezoids.empty());
  const Decomposition nz = decomposed(a, FillRule::NonZero);
  REQUIRE(nz.trapezoids.size() == 1);
  CHECK(area(a, nz.trapezoids[0]) == 4.0);
}

TEST_CASE("decompose: a triangle is split at its middle vertex only", "[decompose]") {
  // Vertices at x = 0, 1, 3: the wall at x = 1 makes two pieces; the ends are pointy (zero walls).
  const Arrangement a = build(polygon({{0, 0}, {3, 0}, {1, 2}}));
  const Decomposition d = decomposed(a, FillRule::NonZero);
  CHECK(d.trapezoids.size() == 2);
  CHECK(d.monotone_pieces == 1);
  const auto t = triangulate(a, d, TriangleMethod::Trapezoids);
  REQUIRE(t);
  CHECK(t->triangles.size() == 2);  // each piece has one wall of length zero
  CHECK(total_area(*t) == 3.0);
  const auto m = triangulate(a, d);  // one monotone piece of three corners
  REQUIRE(m);
  CHECK(m->triangles.size() == 1);
  CHECK(total_area(*m) == 3.0);
}

TEST_CASE("decompose: merging runs a piece on along a straight side", "[decompose]") {
  // The bottom side is two collinear curves meeting at (1, 0): a wall there is not needed.
  const Arrangement a = build(polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}));
  CHECK(decomposed(a, FillRule::NonZero, false).trapezoids.size() == 2);
  const Decomposition m = decomposed(a, FillRule::NonZero, true);
  REQUIRE(m.trapezoids.size() == 1);
  CHECK(area(a, m.trapezoids[0]) == 2.0);
  const auto t = triangulate(a, m);
  REQUIRE(t);
  CHECK(t->triangles.size() == 2);
  check_all("merge", polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}), true);
  // A triangle below touching the bottom side at (1, 0) from outside: the rectangle still runs on
  // through (1, 0) (the curves beside the upward wall are its two collinear sides), the triangle
  // is cut by the downward wall from its apex.
  auto c = polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}});
  const auto below = polygon({{1, 0}, {0.5, -1}, {1.5, -1}});
  c.insert(c.end(), below.begin(), below.end());
  const Arrangement b = build(c);
  CHECK(decomposed(b, FillRule::NonZero, true).trapezoids.size() == 3);
  CHECK(decomposed(b, FillRule::NonZero, false).trapezoids.size() == 4);
  CHECK(decomposed(b, FillRule::NonZero, true).monotone_pieces == 2);
  check_all("touching", c, true);
}

TEST_CASE("decompose: edges between two filled faces do not cut the region", "[decompose]") {
  // Two overlapping squares: under nonzero their union is one region with 8 boundary edges
  // (the inner edges separate winding 1 from winding 2).
  auto c = polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto b = polygon({{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  c.insert(c.end(), b.begin(), b.end());
  const Arrangement a = build(c);
  const Decomposition nz = decomposed(a, FillRule::NonZero);
  CHECK(nz.boundary_edges == 8);
  CHECK(nz.trapezoids.size() == 3);  // walls at x = 1 and x = 2 only
  CHECK(total_area(a, nz) == 7.0);
  const Decomposition eo = decomposed(a, FillRule::EvenOdd);
  CHECK(total_area(a, eo) == 6.0);
  check_all("two squares", c, true);
}

TEST_CASE("decompose: a disk and an annulus", "[decompose]") {
  const Arrangement disk = build({CircleRecord{{0, 0}, 2}});
  const Decomposition d = decomposed(disk, FillRule::NonZero);
  REQUIRE(d.trapezoids.size() == 1);
  CHECK(std::fabs(area(disk, d.trapezoids[0]) - 4 * kPi) < 1e-12);
  CHECK_FALSE(triangulate(disk, d).ok());
  // Annulus: outer ccw, inner ccw too (nonzero fills both, evenodd only the ring).
  const Arrangement ring = build({CircleRecord{{0, 0}, 2}, CircleRecord{{0.5, 0}, 1}});
  CHECK(std::fabs(total_area(ring, decomposed(ring, FillRule::EvenOdd)) - 3 * kPi) < 1e-12);
  CHECK(decomposed(ring, FillRule::EvenOdd).trapezoids.size() == 4);  // walls at x = -0.5, 1.5
  check_all("annulus", {CircleRecord{{0, 0}, 2}, CircleRecord{{0.5, 0}, 1}}, true);
}

TEST_CASE("decompose: open curves have no filled region", "[decompose]") {
  const Arrangement a = build({Segment{{0, 0}, {1, 1}}});
  const auto d = decompose(a, FillRule::NonZero);
  REQUIRE_FALSE(d.ok());
  CHECK(d.error().message.find("closed") != std::string::npos);
}

TEST_CASE("triangulate during the sweep: open curves are an error", "[decompose]") {
  const auto t = triangulate(std::vector<CurveRecord>{Segment{{0, 0}, {1, 1}}, Segment{{1, 1}, {2, 0}}}, FillRule::NonZero);
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().message.find("closed") != std::string::npos);
  // Open only in the last vertex: the error still comes (no triangles of a half-made region).
  const auto u = triangulate(std::vector<CurveRecord>{Segment{{0, 0}, {2, 0}}, Segment{{2, 0}, {1, 1}},
                                                      Segment{{1, 1}, {0, 0}}, Segment{{3, 0}, {4, 1}}},
                             FillRule::NonZero);
  REQUIRE_FALSE(u.ok());
  const auto none = triangulate(std::vector<CurveRecord>{}, FillRule::EvenOdd);
  REQUIRE(none.ok());
  CHECK(none->triangles.empty());
}

TEST_CASE("triangulate during the sweep: the same result before and after other inputs", "[decompose]") {
  // The pipeline keeps its work buffers per thread (src/thread_work.hpp): a call must not see what
  // an earlier one left, whether that was smaller, larger (its buffers released) or failed.
  const auto a = families::closed_polygons(8, 6, 11, 100, 40);
  const auto first = triangulate(a, FillRule::EvenOdd);
  REQUIRE(first.ok());
  REQUIRE(triangulate(families::closed_polygons(3000, 8, 12), FillRule::NonZero).ok());
  REQUIRE_FALSE(triangulate(std::vector<CurveRecord>{Segment{{0, 0}, {5, 5}}}, FillRule::NonZero).ok());
  REQUIRE_FALSE(triangulate(families::closed_arc_paths(4, 5, 3, 100, 40), FillRule::NonZero).ok());
  const auto again = triangulate(a, FillRule::EvenOdd);
  REQUIRE(again.ok());
  CHECK(again->triangles == first->triangles);
  REQUIRE(again->vertices.size() == first->vertices.size());
  for (std::size_t i = 0; i < first->vertices.size(); ++i)
    CHECK((again->vertices[i].x == first->vertices[i].x && again->vertices[i].y == first->vertices[i].y));
}

TEST_CASE("triangulate during the sweep: threads at once get their own work buffers", "[decompose]") {
  // Each thread keeps its own buffers (src/thread_work.hpp): four threads triangulating different
  // inputs at the same time, many times over, give what one thread alone gives.
  std::vector<std::vector<CurveRecord>> inputs;
  for (unsigned seed = 1; seed <= 4; ++seed) inputs.push_back(families::closed_polygons(40 * seed, 7, seed, 300, 60));
  std::vector<Triangulation> alone;
  for (const auto& c : inputs) alone.push_back(triangulate(c, FillRule::NonZero).value());
  std::vector<int> mismatches(inputs.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < inputs.size(); ++k)
    threads.emplace_back([&, k] {
      for (int round = 0; round < 20; ++round) {
        const auto t = triangulate(inputs[(k + static_cast<std::size_t>(round)) % inputs.size()], FillRule::NonZero);
        const Triangulation& want = alone[(k + static_cast<std::size_t>(round)) % inputs.size()];
        if (!t.ok() || t->triangles != want.triangles || t->vertices.size() != want.vertices.size()) ++mismatches[k];
      }
    });
  for (std::thread& t : threads) t.join();
  for (const int m : mismatches) CHECK(m == 0);
}

TEST_CASE("decompose: families, exact slab check", "[decompose]") {
  using namespace families;
  for (unsigned seed : {1u, 2u, 3u}) {
    check_all("polygons", closed_polygons(6, 7, seed, 100, 40), true);
    check_all("arc paths", closed_arc_paths(5, 5, seed, 100, 40), true);
    check_all("grid circles", grid_circles(12, seed, 4, 2), true);
  }
  for (int k : {2, 3, 5}) check_all("star", [&] {
      // A closed star polygon {7/k}.
      std::vector<Point> p;
      for (int i = 0; i < 7; ++i) {
        const double t = 2 * kPi * (i * k % 7) / 7;
        p.push_back({std::round(100 * std::cos(t)), std::round(100 * std::sin(t))});
      }
      return polygon(p);
    }(), true);
  // Degenerate: many closed paths on a small grid (shared vertices, overlapping sides, verticals).
  Rng rng(7);
  for (int round = 0; round < 20; ++round) {
    std::vector<CurveRecord> c;
    for (int k = 0; k < 4; ++k) {
      std::vector<Point> p;
      const int m = families::integer(rng, 3, 5);
      for (int i = 0; i < m; ++i) p.push_back({double(families::integer(rng, 0, 4)), double(families::integer(rng, 0, 4))});
      const auto ring = polygon(p);
      c.insert(c.end(), ring.begin(), ring.end());
    }
    check_all("grid polygons " + std::to_string(round), c, true);
  }
}

TEST_CASE("decompose: larger families, area identities", "[decompose][slow]") {
  using namespace families;
  check_all("polygons 300", closed_polygons(300, 8, 5), false);
  check_all("arc paths 200", closed_arc_paths(200, 6, 5), false);
  check_all("grid circles 300", grid_circles(300, 5, 20, 4), false);
}
