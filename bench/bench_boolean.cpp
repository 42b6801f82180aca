// The union of a real map's polygons (data/us-counties.curves: 3,085 counties, borders shared
// exactly, as the data has them), by arcsweep's unite() and by the peers in the same run: GEOS
// (the C API: UnaryUnion on the raw polygons, MakeValid on each then UnaryUnion, CoverageUnion),
// Clipper 6 (integer coordinates, nonzero union) and CGAL's Polygon_set_2 (Epeck): on the raw
// rings, where it crashes, and on the rings repaired first, outside its timed join, by GEOS
// MakeValid on each.
// Each row: the best of --repeat runs, its ratio to arcsweep's time, the peak memory and bytes per
// input vertex, the area, its difference from arcsweep's exact area, and the holes of the result; a
// peer that fails says so. Then the union of n simple shapes with arcs against CGAL's
// General_polygon_set_2 (circle-segment traits), and every operation of two operands with arcs
// (grids of disjoint shapes, valid polygon sets) against the same.
//
// Every method runs in forked children (in_child.hpp; see measure()), each after a small run of the
// same method on a few rings (its code paged in) and after its input is in its own form (GEOS
// geometries, Clipper paths, CGAL's repaired polygons): its peak is what one run adds to that.
//
//   bench_boolean [--repeat N] [--file MAP.curves]
#include <geos_c.h>
#include <malloc.h>
#include <polyclipping/clipper.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "boolean_shapes.hpp"
#include "cgal_oracle.hpp"
#include "in_child.hpp"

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

// What a method's child sends back (bytes through a pipe, so no std::string).
struct Measured {
  double ms = 0;          ///< the best of the timed runs
  double repair_ms = -1;  ///< CGAL on the map: the untimed repair before its join
  bool ok = false;        ///< the method returned a result
  double area = 0;
  long holes = 0;
  char note[400] = {};    ///< why it failed
};

void set_note(Measured& m, const std::string& note) { std::snprintf(m.note, sizeof m.note, "%s", note.c_str()); }

// A method: `runs` runs of it, and the best time.
using Method = std::function<Measured(int runs)>;

struct Row {
  std::string peer;
  bench::ChildRun<Measured> timed;  ///< the best of --repeat runs
  bench::ChildRun<Measured> once;   ///< one run: its peak memory
};

// A method in two children, each after warm: one runs it once, for its peak memory (runs after the
// first would add what the heap keeps between them), the other --repeat times, for its time. The
// timed child keeps the memory its runs free (no trimming of the heap; blocks up to glibc's largest
// threshold from the heap, not from mmap): a fresh process's allocator hands freed memory back to
// the system between runs and every run faults it in again, which on this virtual machine made the
// best of the runs of some inputs a measure of page faults, not of the method. (One process for
// all, as before, left that to whichever rows happened to run first.)
Row measure(std::string peer, int repeat, const Method& f, const std::function<void()>& warm) {
  Row row{std::move(peer), {}, {}};
  row.once = bench::in_child<Measured>([&] { return f(1); }, warm);
  row.timed = bench::in_child<Measured>([&] { return f(repeat); },
                                        [&] {
                                          mallopt(M_TRIM_THRESHOLD, 1 << 30);
                                          mallopt(M_MMAP_THRESHOLD, 32 << 20);
                                          warm();
                                        });
  return row;
}

// How a row's children ended where one of them sent nothing back; empty where both did.
std::string crash(const Row& r) {
  if (!r.timed.ok) return r.timed.failure;
  if (!r.once.ok) return r.once.failure + " (in the run for its memory)";
  return {};
}

// The rings a child's warm-up runs its method on: a few, so that the method's code is paged in.
constexpr std::size_t warm_rings = 20;

template <class T>
std::vector<T> first(const std::vector<T>& v, std::size_t n) {
  return std::vector<T>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size())));
}

// ---- GEOS -----------------------------------------------------------------------------------
std::string geos_error;  // the last message of GEOS's error handler

GEOSContextHandle_t geos_context() {
  GEOSContextHandle_t h = GEOS_init_r();
  GEOSContext_setErrorMessageHandler_r(h, [](const char* m, void*) { geos_error = m; }, nullptr);
  return h;
}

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

// MakeValid on each polygon of a collection: the repair of the MakeValid row and of CGAL's input.
GEOSGeometry* geos_make_valid_each(GEOSContextHandle_t h, const GEOSGeometry* g) {
  std::vector<GEOSGeometry*> valid;
  for (int i = 0; i < GEOSGetNumGeometries_r(h, g); ++i)
    if (GEOSGeometry* v = GEOSMakeValid_r(h, GEOSGetGeometryN_r(h, g, i))) valid.push_back(v);
  return GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, valid.data(), static_cast<unsigned>(valid.size()));
}

using GeosOp = std::function<GEOSGeometry*(GEOSContextHandle_t, const GEOSGeometry*)>;

Row geos_row(const std::string& name, int repeat, const std::vector<Ring>& rings, const GeosOp& op) {
  GEOSContextHandle_t h = nullptr;  // the child's
  GEOSGeometry* input = nullptr;
  const auto warm = [&] {
    h = geos_context();
    GEOSGeometry* few = geos_polygons(h, first(rings, warm_rings));
    if (GEOSGeometry* u = op(h, few)) GEOSGeom_destroy_r(h, u);
    GEOSGeom_destroy_r(h, few);
    input = geos_polygons(h, rings);
  };
  const auto run = [&](int runs) {
    Measured m;
    GEOSGeometry* last = nullptr;
    m.ms = best_ms(runs, [&] {
      if (last) GEOSGeom_destroy_r(h, last);
      geos_error.clear();
      last = op(h, input);
    });
    if (last) {
      m.ok = GEOSArea_r(h, last, &m.area) == 1;
      m.holes = geos_holes(h, last);
      GEOSGeom_destroy_r(h, last);
    } else {
      set_note(m, "failed: " + geos_error);
    }
    GEOSGeom_destroy_r(h, input);
    GEOS_finish_r(h);
    return m;
  };
  return measure(name, repeat, run, warm);
}

// ---- Clipper 6 ------------------------------------------------------------------------------
Row clipper_row(int repeat, const std::vector<Ring>& rings) {
  // Degrees to integers: 1e-7 degree steps (about 1 cm), as GIS tools do with Clipper.
  constexpr double scale = 1e7;
  const auto paths_of = [](const std::vector<Ring>& rs) {
    ClipperLib::Paths paths;
    for (const Ring& r : rs) {
      ClipperLib::Path p;
      for (const Point& q : r) p.push_back({static_cast<ClipperLib::cInt>(std::llround(q.x * scale)), static_cast<ClipperLib::cInt>(std::llround(q.y * scale))});
      paths.push_back(std::move(p));
    }
    return paths;
  };
  const auto unite_paths = [](const ClipperLib::Paths& paths, ClipperLib::Paths& out) {
    ClipperLib::Clipper c;
    c.AddPaths(paths, ClipperLib::ptSubject, true);
    out.clear();
    c.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  };
  ClipperLib::Paths paths, out;
  const auto warm = [&] {
    unite_paths(paths_of(first(rings, warm_rings)), out);
    paths = paths_of(rings);
  };
  const auto run = [&](int runs) {
    Measured m;
    m.ms = best_ms(runs, [&] { unite_paths(paths, out); });
    m.ok = true;
    for (const ClipperLib::Path& p : out) {
      const double a = ClipperLib::Area(p) / (scale * scale);
      m.area += a;
      m.holes += a < 0;  // holes run the other way
    }
    return m;
  };
  return measure("Clipper 6 union (nonzero, coordinates rounded to 1e-7)", repeat, run, warm);
}

// ---- CGAL on the map ------------------------------------------------------------------------
// Polygon_set_2 wants valid polygons with holes (simple rings, outer counterclockwise, holes
// clockwise and inside), which the raw rings are not. The repair is GEOS MakeValid on each polygon,
// the same as the GEOS row's, then every polygon of its result (outer ring and holes) becomes a
// Polygon_with_holes_2 over the exact kernel. Points MakeValid makes where a ring crossed itself
// are rounded to doubles; from there on CGAL is exact.
using CgalKernel = CGAL::Epeck;
using CgalPolygon = CGAL::Polygon_2<CgalKernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<CgalKernel>;
using CgalPolygonSet = CGAL::Polygon_set_2<CgalKernel>;

// A ring's points without repeated ones (nor a last one repeating the first), turned
// counterclockwise or clockwise (by the sign of its area); empty where it has no area.
CgalPolygon cgal_ring(const std::vector<Point>& points, bool ccw) {
  CgalPolygon p;
  for (const Point& q : points) {
    const CgalKernel::Point_2 k(q.x, q.y);  // doubles are exact in Epeck
    if (p.is_empty() || p.container().back() != k) p.push_back(k);
  }
  while (p.size() > 1 && p.container().back() == p.container().front()) p.container().pop_back();
  const CGAL::Sign sign = p.size() < 3 ? CGAL::ZERO : CGAL::sign(p.area());
  if (sign == CGAL::ZERO) return {};
  if ((sign == CGAL::POSITIVE) != ccw) p.reverse_orientation();
  return p;
}

CgalPolygon cgal_ring(GEOSContextHandle_t h, const GEOSGeometry* ring, bool ccw) {
  const GEOSCoordSequence* s = GEOSGeom_getCoordSeq_r(h, ring);
  unsigned n = 0;
  GEOSCoordSeq_getSize_r(h, s, &n);
  std::vector<Point> points(n);
  for (unsigned i = 0; i < n; ++i) GEOSCoordSeq_getXY_r(h, s, i, &points[i].x, &points[i].y);
  return cgal_ring(points, ccw);
}

void cgal_polygons(GEOSContextHandle_t h, const GEOSGeometry* g, std::vector<CgalPolygonWithHoles>& out) {
  switch (GEOSGeomTypeId_r(h, g)) {
    case GEOS_POLYGON: {
      CgalPolygon outer = cgal_ring(h, GEOSGetExteriorRing_r(h, g), true);
      if (outer.is_empty()) return;
      std::vector<CgalPolygon> holes;
      for (int i = 0; i < GEOSGetNumInteriorRings_r(h, g); ++i) {
        CgalPolygon hole = cgal_ring(h, GEOSGetInteriorRingN_r(h, g, i), false);
        if (!hole.is_empty()) holes.push_back(std::move(hole));
      }
      out.emplace_back(outer, holes.begin(), holes.end());
      return;
    }
    case GEOS_MULTIPOLYGON:
    case GEOS_GEOMETRYCOLLECTION:
      for (int i = 0; i < GEOSGetNumGeometries_r(h, g); ++i) cgal_polygons(h, GEOSGetGeometryN_r(h, g, i), out);
      return;
    default: return;  // lines and points: no area
  }
}

// The repaired rings as CGAL polygons; false (with GEOS's message) where the repair failed.
bool cgal_repair(const std::vector<Ring>& rings, std::vector<CgalPolygonWithHoles>& out, std::string& error) {
  GEOSContextHandle_t h = geos_context();
  GEOSGeometry* raw = geos_polygons(h, rings);
  geos_error.clear();
  GEOSGeometry* valid = geos_make_valid_each(h, raw);
  if (valid) {
    cgal_polygons(h, valid, out);
    GEOSGeom_destroy_r(h, valid);
  } else {
    error = "repair failed: " + geos_error;
  }
  GEOSGeom_destroy_r(h, raw);
  GEOS_finish_r(h);
  return valid != nullptr;
}

// The raw rings as they are, each turned counterclockwise: what CGAL's join crashes on.
bool cgal_raw(const std::vector<Ring>& rings, std::vector<CgalPolygonWithHoles>& out, std::string&) {
  for (const Ring& r : rings)
    if (CgalPolygon p = cgal_ring(r, true); !p.is_empty()) out.emplace_back(p);
  return true;
}

using CgalInput = bool (*)(const std::vector<Ring>&, std::vector<CgalPolygonWithHoles>&, std::string&);

// One aggregated join over the polygons that `input` makes of the rings (not timed; shown as the
// repair's time where `repair`). The warm-up joins a few repaired rings, whatever `input` is.
Row cgal_row(const std::string& name, int repeat, const std::vector<Ring>& rings, CgalInput input, bool repair) {
  std::vector<CgalPolygonWithHoles> polygons;  // the child's
  double input_ms = 0;
  std::string input_error;
  const auto warm = [&] {
    std::string ignored;
    std::vector<CgalPolygonWithHoles> few;
    try {
      if (cgal_repair(first(rings, warm_rings), few, ignored)) CgalPolygonSet().join(few.begin(), few.end());
    } catch (const std::exception&) {  // (the timed run says so)
    }
    const auto t0 = std::chrono::steady_clock::now();
    input(rings, polygons, input_error);
    input_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto run = [&](int runs) {
    Measured m;
    if (repair) m.repair_ms = input_ms;
    if (!input_error.empty()) {
      set_note(m, input_error);
      return m;
    }
    try {
      std::optional<CgalPolygonSet> last;
      m.ms = best_ms(runs, [&] {
        last.reset();
        last.emplace();
        last->join(polygons.begin(), polygons.end());
      });
      std::vector<CgalPolygonWithHoles> result;
      last->polygons_with_holes(std::back_inserter(result));
      CgalKernel::FT area = 0;  // exact, then rounded once
      for (const CgalPolygonWithHoles& p : result) {
        if (!p.is_unbounded()) area += p.outer_boundary().area();
        for (auto hole = p.holes_begin(); hole != p.holes_end(); ++hole) area += hole->area();  // (clockwise: negative)
        m.holes += static_cast<long>(p.number_of_holes());
      }
      m.area = CGAL::to_double(area);
      m.ok = true;
    } catch (const std::exception& e) {
      set_note(m, std::string("failed: ") + e.what());
    }
    return m;
  };
  return measure(name, repeat, run, warm);
}

// ---- The table ------------------------------------------------------------------------------
std::string mb(long kb) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", kb / 1024.0);
  return s;
}

std::string per(long kb, std::size_t n) {
  char s[32];
  std::snprintf(s, sizeof s, "%.0f", kb * 1024.0 / static_cast<double>(n));
  return s;
}

void print_map_table(const std::vector<Row>& rows, std::size_t points) {
  const Measured& ours = rows[0].timed.value;
  // A failed row's ms is the time until it failed: no ratio.
  std::printf("| method | ms | time / arcsweep | peak MB | bytes / input vertex | area | minus arcsweep's | holes |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::string peer = r.peer;
    const Measured& m = r.timed.value;
    if (crash(r).empty() && m.repair_ms >= 0) {
      char s[64];
      std::snprintf(s, sizeof s, " (repair before it, untimed: %.1f ms)", m.repair_ms);
      peer += s;
    }
    const long kb = r.once.peak_kb;
    if (!crash(r).empty()) {
      std::printf("| %s | | | | | crashed: %s | | |\n", peer.c_str(), crash(r).c_str());
    } else if (!m.ok) {
      std::printf("| %s | %.1f | | %s | %s | %s | | |\n", peer.c_str(), m.ms, mb(kb).c_str(), per(kb, points).c_str(), m.note);
    } else {
      std::printf("| %s | %.1f | %.2f | %s | %s | %.12g | %.3g | %ld |\n", peer.c_str(), m.ms, m.ms / ours.ms, mb(kb).c_str(),
                  per(kb, points).c_str(), m.area, m.area - ours.area, m.holes);
    }
    std::fflush(stdout);
  }
}

// A peer that times itself (CGAL: the operation without the conversion around it): `runs` runs
// of f, which returns the area and sets the seconds it timed, and the best of them.
Measured best_timed(int runs, const std::function<double(double*)>& f) {
  Measured m;
  m.ms = 1e300;
  for (int i = 0; i < runs; ++i) {
    double seconds = 0;
    m.area = f(&seconds);
    m.ms = std::min(m.ms, seconds * 1e3);
  }
  m.ok = true;
  return m;
}

Measured unite_measured(int runs, const std::vector<Region>& regions) {
  Measured m;
  m.ms = best_ms(runs, [&] {
    const BooleanResult u = unite(regions).value();
    m.area = u.area;
    m.holes = 0;
    for (const RegionCycle& c : u.boundary) m.holes += c.hole();
  });
  m.ok = true;
  return m;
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
  std::printf("%s: %zu rings, %zu points; best of %d runs; peak memory above the input in each method's form\n\n", file.c_str(),
              rings.size(), points, repeat);

  std::vector<Row> rows;
  const std::vector<Region> few = first(regions, warm_rings);
  rows.push_back(measure("arcsweep unite (exact, one sweep, raw rings)", repeat, [&](int runs) { return unite_measured(runs, regions); },
                         [&] { (void)unite(few); }));
  rows.push_back(geos_row("GEOS 3.11 UnaryUnion (raw polygons)", repeat, rings,
                          [](GEOSContextHandle_t h, const GEOSGeometry* g) { return GEOSUnaryUnion_r(h, g); }));
  rows.push_back(geos_row("GEOS 3.11 MakeValid each, then UnaryUnion", repeat, rings, [](GEOSContextHandle_t h, const GEOSGeometry* g) {
    GEOSGeometry* all = geos_make_valid_each(h, g);
    GEOSGeometry* u = GEOSUnaryUnion_r(h, all);
    GEOSGeom_destroy_r(h, all);
    return u;
  }));
  rows.push_back(geos_row("GEOS 3.11 CoverageUnion (valid coverages only)", repeat, rings,
                          [](GEOSContextHandle_t h, const GEOSGeometry* g) { return GEOSCoverageUnion_r(h, g); }));
  rows.push_back(clipper_row(repeat, rings));
  const std::string cgal = std::string("CGAL ") + CGAL_VERSION_STR + " Polygon_set_2 join (Epeck)";
  rows.push_back(cgal_row(cgal + " of the raw rings, each turned counterclockwise", repeat, rings, cgal_raw, false));
  rows.push_back(cgal_row(cgal + " of the rings after MakeValid each", repeat, rings, cgal_repair, true));
  if (!crash(rows[0]).empty()) {
    std::fprintf(stderr, "bench_boolean: arcsweep's run: %s\n", crash(rows[0]).c_str());
    return 1;
  }
  print_map_table(rows, points);

  // Arcs: the union of overlapping convex polygons, arc polygons and circles (simple rings, which
  // CGAL needs), against General_polygon_set_2's aggregated join (circle-segment traits, Epeck).
  // Bytes per input curve: a segment, an arc or a whole circle.
  std::printf("\nThe union of n simple shapes (a third each convex polygons, convex polygons with arc sides, circles;\n"
              "radius 15 to 45 in a box of side 20 sqrt(n)), against CGAL General_polygon_set_2::join(begin, end)\n\n");
  std::printf("| n | curves | arcsweep ms | CGAL ms | CGAL / arcsweep | arcsweep MB | CGAL MB | bytes / input curve (ours, CGAL) | area | CGAL's minus ours |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const int n : {100, 300, 1000}) {
    std::mt19937_64 rng(static_cast<unsigned>(n));
    const std::vector<shapes::Ring> shapes = shapes::random_operand(rng, n, 20 * std::sqrt(static_cast<double>(n)));
    std::vector<Region> regions;
    std::size_t curves = 0;
    for (const shapes::Ring& s : shapes) {
      regions.push_back(Region{s, FillRule::NonZero});
      curves += s.size();
    }
    const std::vector<Region> few_regions = first(regions, warm_rings);
    const std::vector<shapes::Ring> few_shapes = first(shapes, warm_rings);
    const Row ours = measure("arcsweep", repeat, [&](int runs) { return unite_measured(runs, regions); }, [&] { (void)unite(few_regions); });
    // CGAL's time is the join alone (union_area converts the rings first); the best of at most 3.
    const Row cgal = measure(
        "CGAL", std::min(repeat, 3),
        [&](int runs) { return best_timed(runs, [&](double* s) { return cgal_oracle::union_area(shapes, s); }); },
        [&] {
          double s = 0;
          (void)cgal_oracle::union_area(few_shapes, &s);
        });
    for (const Row* r : {&ours, &cgal})
      if (!crash(*r).empty()) std::printf("| %d | %zu | %s crashed: %s | | | | | | | |\n", n, curves, r->peer.c_str(), crash(*r).c_str());
    if (!crash(ours).empty() || !crash(cgal).empty()) continue;
    const Measured &a = ours.timed.value, &c = cgal.timed.value;
    std::printf("| %d | %zu | %.1f | %.1f | %.1f | %s | %s | %s, %s | %.12g | %.3g |\n", n, curves, a.ms, c.ms, c.ms / a.ms,
                mb(ours.once.peak_kb).c_str(), mb(cgal.once.peak_kb).c_str(), per(ours.once.peak_kb, curves).c_str(),
                per(cgal.once.peak_kb, curves).c_str(), a.area, c.area - a.area);
    std::fflush(stdout);
  }

  // Two operands with arcs, each a valid polygon set (k x k disjoint shapes on a grid; B's grid
  // moved by half a step, so that each of its shapes overlaps four of A's), every operation:
  // boolean(A, B, op) from the records against General_polygon_set_2's operation on sets built
  // beforehand (their building not timed).
  std::printf("\nTwo operands of k x k disjoint shapes each (a third each convex polygons, arc polygons, circles), B's grid\n"
              "moved by half a step: boolean(A, B, op) from the records, against General_polygon_set_2's operation alone\n\n");
  std::printf("| k | curves | operation | arcsweep ms | CGAL ms | CGAL / arcsweep | area | CGAL's minus ours |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const int k : {10, 18, 32}) {
    std::mt19937_64 rng(static_cast<unsigned>(1000 + k));
    const std::vector<shapes::Ring> a = shapes::grid_operand(rng, k, 100, {0, 0});
    const std::vector<shapes::Ring> b = shapes::grid_operand(rng, k, 100, {50, 50});
    const Region A{shapes::joined(a)}, B{shapes::joined(b)};
    const std::size_t curves = A.curves.size() + B.curves.size();
    const std::vector<shapes::Ring> few_a = first(a, 4), few_b = first(b, 4);
    const Region fa{shapes::joined(few_a)}, fb{shapes::joined(few_b)};
    for (const auto& [op, name] : {std::pair{BooleanOp::Union, "union"}, std::pair{BooleanOp::Intersection, "intersection"},
                                   std::pair{BooleanOp::Difference, "difference"}, std::pair{BooleanOp::Xor, "xor"}}) {
      const Row ours = measure(
          "arcsweep", repeat,
          [&](int runs) {
            Measured m;
            m.ms = best_ms(runs, [&] { m.area = boolean(A, B, op).value().area; });
            m.ok = true;
            return m;
          },
          [&] { (void)boolean(fa, fb, op); });
      const int cgal_op = static_cast<int>(op);
      const Row cgal = measure(
          "CGAL", std::min(repeat, 3),
          [&](int runs) { return best_timed(runs, [&](double* s) { return cgal_oracle::operation_area(a, b, cgal_op, s); }); },
          [&] {
            double seconds = 0;
            (void)cgal_oracle::operation_area(few_a, few_b, cgal_op, &seconds);
          });
      if (!crash(ours).empty() || !crash(cgal).empty()) {
        std::printf("| %d | %zu | %s | crashed: %s %s | | | | | |\n", k, curves, name, crash(ours).c_str(), crash(cgal).c_str());
        continue;
      }
      const Measured &x = ours.timed.value, &c = cgal.timed.value;
      std::printf("| %d | %zu | %s | %.1f | %.1f | %.1f | %.12g | %.3g |\n", k, curves, name, x.ms, c.ms, c.ms / x.ms, x.area,
                  c.area - x.area);
      std::fflush(stdout);
    }
  }
  return 0;
}
