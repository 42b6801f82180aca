// Fuzz target: bytes -> a few segments, arcs and circles -> build_arrangement, then check
//  * validate(): twin/next/prev/face consistency and Euler's formula;
//  * the number of vertices equals a brute-force count: the distinct points among all x-monotone
//    piece ends and all pairwise intersection points of the pieces (exact kernel intersections);
//  * when the curves are closed: even-odd filled area == sum of |area| of odd faces; and the filled
//    areas, which are the exact values rounded to nearest, are the same after translating the input
//    by a power of two (where that is exact) and 4^k times as large after scaling it by 2^k.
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

#include "../tests/arrangement_families.hpp"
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

// The input with every point mapped by f (circles' radii times radius_scale); false when some
// coordinate or radius does not map exactly (f says so for coordinates).
template <class F>
bool map_exactly(const std::vector<CurveRecord>& in, F f, double radius_scale, std::vector<CurveRecord>& out) {
  bool exact = true;
  out = families::map_points(in, [&](Point p) {
    double x = 0, y = 0;
    exact = exact && f(p.x, &x) && f(p.y, &y);
    return Point{x, y};
  });
  for (CurveRecord& c : out)
    if (auto* k = std::get_if<CircleRecord>(&c)) {
      k->radius *= radius_scale;
      exact = exact && std::isfinite(k->radius) && std::fabs(k->radius) >= 0x1p-1000;
    }
  return exact;
}

// The filled areas of a and of the mapped input agree: equal, or 4^k apart, where both are normal
// doubles (below, a scaled area's rounding differs).
void check_areas_map(const Arrangement& a, const std::vector<CurveRecord>& mapped, int k) {
  const Arrangement b = build_arrangement(mapped).value();
  check(b.closed());
  for (const FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
    const double x = *a.filled_area(rule), y = *b.filled_area(rule);
    const double want = std::ldexp(x, 2 * k);
    if (x == 0 || std::fabs(x) < 0x1p-900 || std::fabs(want) < 0x1p-900 || !std::isfinite(want)) continue;
    check(y == want);
  }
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

  // Brute force: distinct subcurve ends and pairwise intersection points.
  const Subcurves input = make_subcurves(curves);
  const BigVector<Subcurve>& subcurves = input.subcurves;
  std::vector<RootPoint> pts;
  for (const Subcurve& p : subcurves) {
    pts.push_back(p.curve.left());
    pts.push_back(p.curve.right());
  }
  for (std::size_t i = 0; i < subcurves.size(); ++i)
    for (std::size_t j = i + 1; j < subcurves.size(); ++j) {
      const XIntersection x = intersect(subcurves[i].curve, subcurves[j].curve);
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

    std::vector<CurveRecord> mapped;
    const int k = static_cast<int>(r.more() ? r.byte() % 81 : 0) - 40;  // scale by 2^k, k in -40 .. 40
    const auto scale = [k](double v, double* out) {
      *out = std::ldexp(v, k);
      return v == 0 || (std::isfinite(*out) && std::fabs(*out) >= 0x1p-1000);
    };
    if (map_exactly(curves, scale, std::ldexp(1.0, k), mapped)) check_areas_map(a, mapped, k);
    const double t = std::ldexp(1.0, r.more() ? r.byte() % 40 : 20);  // translate by 2^0 .. 2^39
    const auto translate = [t](double v, double* out) {
      // Exact when TwoSum's error term (Knuth: the rounding error of v + t, itself exact) is 0.
      const double sum = v + t, back = sum - v;
      *out = sum;
      return (v - (sum - back)) + (t - back) == 0;
    };
    if (map_exactly(curves, translate, 1.0, mapped)) check_areas_map(a, mapped, 0);
  }
  return 0;
}
