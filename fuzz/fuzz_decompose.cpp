// Fuzz target: bytes -> a few closed paths (rings of segments and arcs on a small grid, circles)
// -> build_arrangement -> decompose under a rule the bytes choose, merged and not, then check
//  * the exact slab check of tests/decompose_check.hpp: every piece lies in a filled face, no two
//    overlap, together they cover the filled region;
//  * the pieces' area equals the arrangement's filled area; for straight pieces the triangles'
//    area equals it too; merging never adds pieces;
//  * triangulate(curves, rule), the decomposition during the sweep (no DCEL), gives the DCEL
//    pipeline's triangles and corners bit for bit, and fails exactly where it has none (open
//    curves included).
// Any failure aborts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/circle.hpp>

#include "../tests/decompose_check.hpp"
#include "byte_reader.hpp"

using namespace arcsweep;

namespace {

struct Reader : ByteReader {
  using ByteReader::ByteReader;
  double coord() { return static_cast<double>(static_cast<int>(byte() % 17) - 8) / 2; }  // -4 .. 4
  Point point() {
    const double x = coord();
    return {x, coord()};
  }
};

void check(bool ok) {
  if (!ok) std::abort();
}

bool close(double a, double b, double scale) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, scale); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r(data, size);
  const std::uint8_t rule_byte = r.byte();
  const FillRule rule = static_cast<FillRule>(rule_byte % 4);
  std::vector<CurveRecord> curves;
  for (int path = 0; path < 3 && r.more(); ++path) {
    const std::uint8_t head = r.byte();
    if (head % 4 == 0) {  // a circle
      const Point c = r.point();
      curves.push_back(CircleRecord{c, 0.5 + (r.byte() % 8) * 0.5});
      continue;
    }
    const int m = 2 + head % 4;  // ring of 2..5 points
    std::vector<Point> p;
    for (int i = 0; i < m; ++i) p.push_back(r.point());
    for (int i = 0; i < m; ++i) {
      const Point a = p[i], b = p[(i + 1) % m];
      if (r.byte() % 2) {
        const Point mid = r.point();
        const ArcRecord arc{a, mid, b};
        if (classify(arc) != ArcKind::Degenerate) {
          curves.push_back(arc);
          continue;
        }
      }
      curves.push_back(Segment{a, b});  // a zero-length one is skipped by the arrangement
    }
  }
  const Arrangement a = build_arrangement(curves).value();
  check(a.validate().empty());
  const auto swept = triangulate(curves, rule);
  if (!a.closed()) {  // an arc replaced by nothing can open a ring
    check(!swept.ok());
    return 0;
  }
  double scale = 0;
  for (std::uint32_t f = 0; f < a.number_of_faces(); ++f) scale += std::fabs(a.face_area(FaceId(f)));
  const double filled = *a.filled_area(rule);
  DecomposeOptions merge, no_merge;
  no_merge.merge = false;
  const auto m = decompose(a, rule, merge), u = decompose(a, rule, no_merge);
  check(m.ok() && u.ok());
  check(m->trapezoids.size() <= u->trapezoids.size());
  for (const Decomposition* d : {&m.value(), &u.value()}) {
    const decompose_check::SlabReport rep = decompose_check::check_slabs(a, *d);
    check(rep.problems.empty());
    check(close(total_area(a, *d), filled, scale));
    if (const auto t = triangulate(a, *d)) check(close(total_area(*t), filled, scale));
  }
  const auto t = triangulate(a, m.value());
  check(swept.ok() == t.ok());
  if (t) {
    check(swept->triangles == t->triangles && swept->vertices.size() == t->vertices.size());
    for (std::size_t i = 0; i < t->vertices.size(); ++i)
      check(swept->vertices[i].x == t->vertices[i].x && swept->vertices[i].y == t->vertices[i].y);
  }
  return 0;
}
