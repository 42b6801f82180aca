// Differential tests: arcsweep's arrangement against CGAL's (Arrangement_with_history_2 +
// Arr_circle_segment_traits_2, Epeck) on the same inputs: identical vertex, edge and face counts,
// and filled areas within 1e-9 relative.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "arrangement_families.hpp"
#include "cgal_oracle.hpp"

using namespace arcsweep;
using namespace families;

namespace {

bool close_areas(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::max(std::fabs(a), std::fabs(b))); }

// With ARCSWEEP_DUMP_DIR set, every input is written there as <name>.curves first, so that a failing
// (or crashing) case can be replayed with `arcsweep arrange`.
void dump(const std::string& name, const std::vector<CurveRecord>& c) {
  const char* dir = std::getenv("ARCSWEEP_DUMP_DIR");
  if (!dir) return;
  std::string file = std::string(dir) + "/" + name + ".curves";
  std::replace(file.begin() + static_cast<std::ptrdiff_t>(std::string(dir).size()) + 1, file.end(), ' ', '_');
  std::ofstream out(file);
  write_curves(out, c);
}

void compare_with_cgal(const std::string& name, const std::vector<CurveRecord>& c) {
  INFO(name << " (" << c.size() << " curves)");
  dump(name + " n" + std::to_string(c.size()), c);
  ArrangementOptions o;
  o.validate = true;
  const Arrangement a = build_arrangement(c, o).value();
  const cgal_oracle::Result r = cgal_oracle::arrange(c);
  CHECK(a.number_of_vertices() == r.vertices);
  CHECK(a.number_of_edges() == r.edges);
  CHECK(a.number_of_faces() == r.faces);
  CHECK(a.closed() == r.closed);
  if (a.closed() && r.closed) {
    const double eo = a.filled_area(FillRule::EvenOdd).value(), nz = a.filled_area(FillRule::NonZero).value();
    INFO("evenodd " << eo << " vs " << *r.area_evenodd << ", nonzero " << nz << " vs " << *r.area_nonzero);
    CHECK(close_areas(eo, *r.area_evenodd));
    CHECK(close_areas(nz, *r.area_nonzero));
    // The pseudo-trapezoids of the filled region add up to CGAL's filled area.
    const double deo = total_area(a, decompose(a, FillRule::EvenOdd).value());
    const double dnz = total_area(a, decompose(a, FillRule::NonZero).value());
    INFO("pieces: evenodd " << deo << ", nonzero " << dnz);
    CHECK(close_areas(deo, *r.area_evenodd));
    CHECK(close_areas(dnz, *r.area_nonzero));
  }
}

// The family, and the same input permuted, reversed, scaled or translated exactly, and rotated.
void compare_family(const std::string& name, const std::vector<CurveRecord>& c, bool translate = false) {
  compare_with_cgal(name, c);
  compare_with_cgal(name + " shuffled", shuffled(c, 99));
  compare_with_cgal(name + " reversed", reversed(c));
  compare_with_cgal(name + " rotated", rotated(c));
  compare_with_cgal(name + " scaled 2^-7", scaled(c, -7));
  if (translate) compare_with_cgal(name + " translated 2^12", translated(c, 12));
}

// Every bundled SVG approximated at tolerance 0.1 by biarcs and by segments: f(label, scene, result).
template <class F>
void for_each_bundled_svg(F f) {
  for (const char* name : {"spiral-high-winding.svg", "spiral-low-winding.svg", "self_intersecting_path.svg", "tiger.svg"}) {
    const auto scene = approx::read_svg_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/" + name);
    REQUIRE(scene.ok());
    for (const approx::Method m : {approx::Method::Biarc, approx::Method::Lines}) {
      approx::ApproxOptions o;
      o.method = m;
      o.tolerance = 0.1;
      const auto result = approx::approximate_scene(scene.value(), o, /*measure=*/false);
      REQUIRE(result.ok());
      f(std::string(name) + (m == approx::Method::Biarc ? " biarcs" : " lines"), m, scene.value(), result.value());
    }
  }
}

}  // namespace

TEST_CASE("CGAL: random segments", "[arrangement][cgal]") {
  for (unsigned seed : {1u, 2u})
    for (int n : {5, 20, 60}) compare_family("random segments", random_segments(n, seed));
}

// The sweep walks a small status line and keeps a tree only once it holds more than 32 strands
// (sweep.cpp, kLinkedOnly): long random segments, of which about n/2 are active at once, cross
// that size in the middle of the sweep, with events before and after it.
TEST_CASE("CGAL: status lines that outgrow the sweep's walk", "[arrangement][cgal]") {
  for (unsigned seed : {3u, 4u})
    for (int n : {64, 66, 90, 150}) {
      const std::vector<CurveRecord> c = random_segments(n, seed);
      const std::uint64_t widest = build_arrangement(c).value().sweep_stats().max_status;
      INFO("n " << n << ", widest status line " << widest);
      CHECK(widest > 32);
      compare_family("random segments, wide status", c);
    }
  // A path whose status line grows one strand at a time past the size, and shrinks again: nested
  // wedges opening at x = i (each adds two strands) and closing at x = 200 - i.
  std::vector<CurveRecord> wedges;
  for (int i = 0; i < 40; ++i) {
    const double x0 = i, x1 = 200 - i, h = 40 - i;
    wedges.push_back(Segment{{x0, 0}, {100, h}});
    wedges.push_back(Segment{{100, h}, {x1, 0}});
    wedges.push_back(Segment{{x1, 0}, {100, -h}});
    wedges.push_back(Segment{{100, -h}, {x0, 0}});
  }
  CHECK(build_arrangement(wedges).value().sweep_stats().max_status > 32);
  compare_family("nested wedges", wedges);
}

TEST_CASE("CGAL: segments on a small integer grid", "[arrangement][cgal][degenerate]") {
  for (unsigned seed : {1u, 2u, 3u})
    for (int n : {10, 40, 120}) compare_family("grid segments", grid_segments(n, seed, 5), true);
}

TEST_CASE("CGAL: self-intersecting stars", "[arrangement][cgal]") {
  compare_family("star 5/2", star(5, 2));
  compare_family("star 17/6", star(17, 6));
  compare_family("star 31/15", star(31, 15));
}

TEST_CASE("CGAL: random three-point arcs", "[arrangement][cgal]") {
  for (unsigned seed : {1u, 2u})
    for (int n : {5, 20, 40}) compare_family("random arcs", random_arcs(n, seed));
}

TEST_CASE("CGAL: circles on an integer grid", "[arrangement][cgal][degenerate]") {
  for (unsigned seed : {1u, 2u, 3u})
    for (int n : {5, 15, 40}) compare_family("grid circles", grid_circles(n, seed, 6, 3), true);
}

TEST_CASE("CGAL: closed polygons and closed arc-and-segment paths", "[arrangement][cgal]") {
  for (unsigned seed : {1u, 2u}) {
    compare_family("closed polygons s" + std::to_string(seed), closed_polygons(30, 6, seed, 200));
    compare_family("closed arc paths s" + std::to_string(seed), closed_arc_paths(20, 6, seed, 200));
  }
}

TEST_CASE("CGAL: mixed arcs and segments", "[arrangement][cgal]") {
  for (unsigned seed : {1u, 2u}) compare_family("mixed", mixed(40, seed));
}

TEST_CASE("CGAL: the bundled samples", "[arrangement][cgal]") {
  // data/sample.curves: 22 vertices, 27 edges, 10 faces; data/venn.curves: 25, 39, 16 (the CLI
  // tests in tests/CMakeLists.txt rely on these figures, confirmed here against CGAL).
  for (const char* name : {"sample.curves", "venn.curves"}) {
    const auto file = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/" + name);
    REQUIRE(file.ok());
    compare_family(name, file->records);
  }
  const auto sample = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/sample.curves");
  const cgal_oracle::Result r = cgal_oracle::arrange(sample->records);
  CHECK(r.vertices == 22);
  CHECK(r.edges == 27);
  CHECK(r.faces == 10);
  const auto venn = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/venn.curves");
  const cgal_oracle::Result v = cgal_oracle::arrange(venn->records);
  CHECK(v.vertices == 25);
  CHECK(v.edges == 39);
  CHECK(v.faces == 16);
}

TEST_CASE("CGAL: the bundled SVGs decomposed path by path with their own fill rules", "[decompose][cgal]") {
  // The SVG model: each path is its own arrangement under its own rule; the pieces of each add up
  // to CGAL's filled area of that path under that rule.
  for_each_bundled_svg([](const std::string& label, approx::Method m, const approx::Scene& scene,
                          const approx::SceneApprox& result) {
    for (std::size_t i = 0; i < result.paths.size(); ++i) {
      INFO(label << ", path " << i);
      const auto& records = result.paths[i].records;
      const bool evenodd = scene.paths[i].rule == approx::FillRule::EvenOdd;
      const Arrangement a = build_arrangement(records).value();
      REQUIRE(a.closed());
      const Decomposition d = decompose(a, evenodd ? FillRule::EvenOdd : FillRule::NonZero).value();
      const cgal_oracle::Result r = cgal_oracle::arrange(records);
      REQUIRE(r.closed);
      const double expected = evenodd ? *r.area_evenodd : *r.area_nonzero;
      INFO("pieces " << total_area(a, d) << " vs CGAL " << expected);
      CHECK(close_areas(total_area(a, d), expected));
      // The triangles made during the sweep (no DCEL) are the DCEL pipeline's, bit for bit.
      const auto swept = triangulate(records, evenodd ? FillRule::EvenOdd : FillRule::NonZero);
      const auto t = triangulate(a, d);
      REQUIRE(swept.ok() == t.ok());
      if (m == approx::Method::Lines) {
        REQUIRE(t);
        CHECK(close_areas(total_area(*t), expected));
        CHECK(swept->triangles == t->triangles);
        REQUIRE(swept->vertices.size() == t->vertices.size());
        bool same = true;
        for (std::size_t k = 0; k < t->vertices.size(); ++k)
          same = same && swept->vertices[k].x == t->vertices[k].x && swept->vertices[k].y == t->vertices[k].y;
        CHECK(same);
      }
    }
  });
}

TEST_CASE("CGAL: the bundled SVGs approximated by biarcs and by segments", "[arrangement][cgal]") {
  // Real inputs: every filled path of the file, approximated, all in one arrangement.
  for_each_bundled_svg([](const std::string& label, approx::Method, const approx::Scene&, const approx::SceneApprox& result) {
    std::vector<CurveRecord> all;
    for (const approx::ApproxPath& p : result.paths) all.insert(all.end(), p.records.begin(), p.records.end());
    compare_with_cgal(label, all);
  });
}
