// The union of a real map's polygons (data/us-counties.curves: 3,085 counties, borders shared
// exactly, as the data has them), by arcsweep's unite() and by the peers in the same run: GEOS
// (the C API: UnaryUnion on the raw polygons, MakeValid on each then UnaryUnion, CoverageUnion)
// and Clipper 6 (integer coordinates, nonzero union). Each row: the best of --repeat runs, its
// ratio to arcsweep's time, the area, its difference from arcsweep's exact area, and the holes of
// the result; a peer that fails says so. Then the union of n simple shapes with arcs against
// CGAL's General_polygon_set_2 (which needs simple rings, and crashes on the map's raw ones).
//
//   bench_boolean [--repeat N] [--file MAP.curves]
#include <geos_c.h>
#include <polyclipping/clipper.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "boolean_shapes.hpp"
#include "cgal_oracle.hpp"

using namespace arcsweep;

namespace {

using Ring = std::vector<Point>;

double best_ms(int repeat, const std::function<void()>& f) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

struct Row {
  std::string peer;
  double ms = 0;
  bool ok = false;
  double area = 0;
  long holes = 0;
  std::string note;
};

// ---- GEOS -----------------------------------------------------------------------------------
std::string geos_error;  // the last message of GEOS's error handler

GEOSGeometry* geos_polygons(GEOSContextHandle_t h, const std::vector<Ring>& rings) {
  std::vector<GEOSGeometry*> polys;
  for (const Ring& r : rings) {
    if (r.size() < 3) continue;  // (no area)
    GEOSCoordSequence* s = GEOSCoordSeq_create_r(h, static_cast<unsigned>(r.size() + 1), 2);
    for (std::size_t i = 0; i <= r.size(); ++i) GEOSCoordSeq_setXY_r(h, s, static_cast<unsigned>(i), r[i % r.size()].x, r[i % r.size()].y);
    GEOSGeometry* ring = GEOSGeom_createLinearRing_r(h, s);
    if (!ring) continue;  // (fewer than 4 points)
    polys.push_back(GEOSGeom_createPolygon_r(h, ring, nullptr, 0));
  }
  return GEOSGeom_createCollection_r(h, GEOS_MULTIPOLYGON, polys.data(), static_cast<unsigned>(polys.size()));
}

long geos_holes(GEOSContextHandle_t h, const GEOSGeometry* g) {
  long holes = 0;
  for (int i = 0; i < GEOSGetNumGeometries_r(h, g); ++i) {
    const GEOSGeometry* p = GEOSGetGeometryN_r(h, g, i);
    if (GEOSGeomTypeId_r(h, p) == GEOS_POLYGON) holes += GEOSGetNumInteriorRings_r(h, p);
  }
  return holes;
}

Row geos_row(const std::string& name, int repeat, const std::vector<Ring>& rings,
             const std::function<GEOSGeometry*(GEOSContextHandle_t, const GEOSGeometry*)>& op) {
  GEOSContextHandle_t h = GEOS_init_r();
  GEOSContext_setErrorMessageHandler_r(h, [](const char* m, void*) { geos_error = m; }, nullptr);
  GEOSGeometry* input = geos_polygons(h, rings);
  Row row;
  row.peer = name;
  GEOSGeometry* last = nullptr;
  row.ms = best_ms(repeat, [&] {
    if (last) GEOSGeom_destroy_r(h, last);
    geos_error.clear();
    last = op(h, input);
  });
  if (last) {
    row.ok = GEOSArea_r(h, last, &row.area) == 1;
    row.holes = geos_holes(h, last);
    GEOSGeom_destroy_r(h, last);
  } else {
    row.note = "failed: " + geos_error;
  }
  GEOSGeom_destroy_r(h, input);
  GEOS_finish_r(h);
  return row;
}

// ---- Clipper 6 ------------------------------------------------------------------------------
Row clipper_row(int repeat, const std::vector<Ring>& rings) {
  // Degrees to integers: 1e-7 degree steps (about 1 cm), as GIS tools do with Clipper.
  constexpr double scale = 1e7;
  ClipperLib::Paths paths;
  for (const Ring& r : rings) {
    ClipperLib::Path p;
    for (const Point& q : r) p.push_back({static_cast<ClipperLib::cInt>(std::llround(q.x * scale)), static_cast<ClipperLib::cInt>(std::llround(q.y * scale))});
    paths.push_back(std::move(p));
  }
  Row row;
  row.peer = "Clipper 6 union (nonzero, coordinates rounded to 1e-7)";
  ClipperLib::Paths out;
  row.ms = best_ms(repeat, [&] {
    ClipperLib::Clipper c;
    c.AddPaths(paths, ClipperLib::ptSubject, true);
    out.clear();
    c.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  });
  row.ok = true;
  for (const ClipperLib::Path& p : out) {
    const double a = ClipperLib::Area(p) / (scale * scale);
    row.area += a;
    row.holes += a < 0;  // holes run the other way
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::string file = std::string(ARCSWEEP_SOURCE_DIR) + "/data/us-counties.curves";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--file") && i + 1 < argc) file = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_boolean [--repeat N] [--file MAP.curves]\n");
      return 2;
    }
  }
  const Result<CurveFile> input = read_curves_file(file);
  if (!input) {
    std::fprintf(stderr, "bench_boolean: %s: %s\n", file.c_str(), input.error().message.c_str());
    return 1;
  }
  // Each ring its own region for us; its points (zero-length sides dropped) for the peers.
  const std::vector<std::vector<Segment>> segment_rings = shapes::segment_rings(input->records);
  if (segment_rings.empty() && !input->records.empty()) {
    std::fprintf(stderr, "bench_boolean: %s: segments only\n", file.c_str());
    return 1;
  }
  std::vector<Region> regions;
  std::vector<Ring> rings;
  std::size_t points = 0;
  for (const std::vector<Segment>& sides : segment_rings) {
    regions.push_back(Region{std::vector<CurveRecord>(sides.begin(), sides.end())});
    Ring ring;
    for (const Segment& s : sides)
      if (!(s.source == s.target)) ring.push_back(s.source);
    points += ring.size();
    rings.push_back(std::move(ring));
  }
  std::printf("%s: %zu rings, %zu points; best of %d runs\n\n", file.c_str(), rings.size(), points, repeat);

  std::vector<Row> rows;
  {
    Row row;
    row.peer = "arcsweep unite (exact, one sweep, raw rings)";
    double area = 0;
    long holes = 0;
    row.ms = best_ms(repeat, [&] {
      const BooleanResult u = unite(regions).value();
      area = u.area;
      holes = 0;
      for (const RegionCycle& c : u.boundary) holes += c.hole();
    });
    row.ok = true;
    row.area = area;
    row.holes = holes;
    rows.push_back(row);
  }
  rows.push_back(geos_row("GEOS 3.11 UnaryUnion (raw polygons)", repeat, rings,
                          [](GEOSContextHandle_t h, const GEOSGeometry* g) { return GEOSUnaryUnion_r(h, g); }));
  rows.push_back(geos_row("GEOS 3.11 MakeValid each, then UnaryUnion", repeat, rings, [](GEOSContextHandle_t h, const GEOSGeometry* g) {
    std::vector<GEOSGeometry*> valid;
    for (int i = 0; i < GEOSGetNumGeometries_r(h, g); ++i) valid.push_back(GEOSMakeValid_r(h, GEOSGetGeometryN_r(h, g, i)));
    GEOSGeometry* all = GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, valid.data(), static_cast<unsigned>(valid.size()));
    GEOSGeometry* u = GEOSUnaryUnion_r(h, all);
    GEOSGeom_destroy_r(h, all);
    return u;
  }));
  rows.push_back(geos_row("GEOS 3.11 CoverageUnion (valid coverages only)", repeat, rings,
                          [](GEOSContextHandle_t h, const GEOSGeometry* g) { return GEOSCoverageUnion_r(h, g); }));
  rows.push_back(clipper_row(repeat, rings));

  const double ours = rows[0].ms, exact = rows[0].area;
  std::printf("| method | ms | time / arcsweep | area | minus arcsweep's | holes |\n|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    if (!r.ok) {
      std::printf("| %s | %.1f | %.2f | %s | | |\n", r.peer.c_str(), r.ms, r.ms / ours, r.note.c_str());
      continue;
    }
    std::printf("| %s | %.1f | %.2f | %.12g | %.3g | %ld |\n", r.peer.c_str(), r.ms, r.ms / ours, r.area, r.area - exact, r.holes);
  }

  // Arcs: the union of overlapping convex polygons, arc polygons and circles (simple rings, which
  // CGAL needs), against General_polygon_set_2's aggregated join (circle-segment traits, Epeck).
  std::printf("\nThe union of n simple shapes (a third each convex polygons, convex polygons with arc sides, circles;\n"
              "radius 15 to 45 in a box of side 20 sqrt(n)), against CGAL General_polygon_set_2::join(begin, end)\n\n");
  std::printf("| n | arcsweep ms | CGAL ms | CGAL / arcsweep | area | CGAL's minus ours |\n|---|---|---|---|---|---|\n");
  for (const int n : {100, 300, 1000}) {
    std::mt19937_64 rng(static_cast<unsigned>(n));
    const std::vector<shapes::Ring> shapes = shapes::random_operand(rng, n, 20 * std::sqrt(static_cast<double>(n)));
    std::vector<Region> regions;
    for (const shapes::Ring& s : shapes) regions.push_back(Region{s, FillRule::NonZero});
    double ours_area = 0;
    const double ms = best_ms(repeat, [&] { ours_area = unite(regions).value().area; });
    double cgal_s = 1e300, cgal_area = 0;
    for (int i = 0; i < std::min(repeat, 3); ++i) {
      double s = 0;
      cgal_area = cgal_oracle::union_area(shapes, &s);
      cgal_s = std::min(cgal_s, s);
    }
    std::printf("| %d | %.1f | %.1f | %.1f | %.12g | %.3g |\n", n, ms, cgal_s * 1e3, cgal_s * 1e3 / ms, ours_area, cgal_area - ours_area);
  }
  return 0;
}
