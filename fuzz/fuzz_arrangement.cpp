// Fuzz target: bytes -> a few segments, arcs and circles -> build_arrangement, then check
//  * validate(): twin/next/prev/face consistency and Euler's formula;
//  * the number of vertices equals a brute-force count: the distinct points among all x-monotone
//    piece ends and all pairwise intersection points of the pieces (exact kernel intersections);
//  * when the curves are closed: even-odd filled area == sum of |area| of odd faces.
// Any failure aborts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "sweep.hpp"  // (internal: arrangement/src)

#include "byte_reader.hpp"

using namespace arcsweep;

namespace {

struct Reader : ByteReader {
  using ByteReader::ByteReader;
  // Mostly a small grid (many coincidences); a tag byte 0xff brings a raw double.
  double coord() {
    const std::uint8_t b = byte();
    double d;
    if (b == 0xff && raw_double(&d)) return !std::isfinite(d) || std::fabs(d) > 1e6 ? 0.5 : d;
    return static_cast<double>(static_cast<int>(b % 17) - 8) / 2;  // -4 .. 4, step 1/2
  }
  Point point() {
    const double x = coord();
    return {x, coord()};
  }
};

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r(data, size);
  std::vector<CurveRecord> curves;
  while (r.more() && curves.size() < 8) {
    switch (r.byte() % 3) {
      case 0: curves.push_back(Segment{r.point(), r.point()}); break;
      case 1: {
        const Point a = r.point(), m = r.point(), b = r.point();
        const ArcRecord rec{a, m, b};
        curves.push_back(rec);
        break;
      }
      default: {
        const Point c = r.point();
        curves.push_back(CircleRecord{c, std::fabs(r.coord()) + 0.5});
      }
    }
  }
  ArrangementOptions o;
  o.validate = false;
  const Arrangement a = build_arrangement(curves, o).value();
  check(a.validate().empty());

  // Brute force: distinct piece ends and pairwise intersection points.
  const Pieces pieces = make_pieces(curves);
  std::vector<RootPoint> pts;
  for (const Piece& p : pieces.pieces) {
    pts.push_back(p.curve.left());
    pts.push_back(p.curve.right());
  }
  for (std::size_t i = 0; i < pieces.pieces.size(); ++i)
    for (std::size_t j = i + 1; j < pieces.pieces.size(); ++j) {
      const XIntersection x = intersect(pieces.pieces[i].curve, pieces.pieces[j].curve);
      for (const RootIntersection& q : x.points) pts.push_back(q.point);
      if (x.overlap) {
        pts.push_back(x.overlap_left);
        pts.push_back(x.overlap_right);
      }
    }
  std::sort(pts.begin(), pts.end(), [](const RootPoint& p, const RootPoint& q) { return compare_xy(p, q) == Comparison::Smaller; });
  const auto last = std::unique(pts.begin(), pts.end(), [](const RootPoint& p, const RootPoint& q) { return equal(p, q); });
  check(static_cast<std::size_t>(last - pts.begin()) == a.number_of_vertices());

  if (a.closed()) {
    double odd = 0;
    for (std::size_t f = 1; f < a.number_of_faces(); ++f)
      if (a.faces()[f].winding % 2 != 0) odd += std::fabs(a.face_area(FaceId(static_cast<std::uint32_t>(f))));
    const double eo = *a.filled_area(FillRule::EvenOdd);
    check(std::fabs(odd - eo) <= 1e-9 * std::max(1.0, std::fabs(eo)));
  }
  return 0;
}
