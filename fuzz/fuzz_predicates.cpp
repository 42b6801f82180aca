// Fuzz target: the filtered predicates must give the same sign as the exact stage alone.
// Bytes -> up to 8 points (raw doubles, or values of a tiny grid to force degeneracies) ->
// orientations, circle and segment intersection points, comparisons of those points, positions of
// points against x-monotone curves, and orders of curves at common points; each evaluated once
// filtered and once with the filter switched off (set_force_exact). Any difference aborts.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "byte_reader.hpp"

using namespace arcsweep;

namespace {

struct Reader : ByteReader {
  using ByteReader::ByteReader;
  double next() {
    if (!more()) return 0;
    // Tag byte: low bits 1 or 3: a value of the grid {-4, -3.875, ..., 3.875} (degeneracies);
    // 0: the next 8 bytes as a double with its exponent folded into [-64, 64] (fast, realistic);
    // 2: the next 8 bytes as a raw double, any exponent (subnormals, overflow; slow in GMP).
    const std::uint8_t tag = byte();
    double d;
    if ((tag & 1) != 0 || !raw_double(&d)) return static_cast<double>(static_cast<int>(tag >> 2) - 32) / 8;
    if (!std::isfinite(d)) return 1.0;
    if ((tag & 2) == 0 && d != 0) {
      int e = 0;
      const double m = std::frexp(d, &e);
      d = std::ldexp(m, ((e % 129) + 129) % 129 - 64);
    }
    return d;
  }
};

std::vector<int> evaluate(const std::vector<Point>& pts) {
  std::vector<int> out;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i + 2 < n; ++i) out.push_back(to_int(orientation(pts[i], pts[i + 1], pts[i + 2])));
  // Vertices of every representation.
  std::vector<RootPoint> vs(pts.begin(), pts.end());
  std::vector<XCurve> curves;
  std::vector<Circle> circles;
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    const Point a = pts[i], b = pts[i + 1];
    if (a == b) continue;
    const double r = std::fabs(b.x - a.x) + std::fabs(b.y - a.y);
    if (r > 0 && std::isfinite(r)) circles.emplace_back(a, r);
    for (const XCurve& c : make_x_monotone(Segment{a, b})) curves.push_back(c);
    if (i + 2 < n) {
      const ArcRecord rec{a, b, pts[i + 2]};
      if (classify(rec) == ArcKind::Arc)
        for (const XCurve& c : make_x_monotone(make_arc(rec))) curves.push_back(c);
    }
  }
  for (const Circle& c : circles) {
    for (const XCurve& x : make_x_monotone_circle(c)) curves.push_back(x);
    for (const Circle& d : circles)
      for (const RootIntersection& r : intersect(c, d).points) vs.push_back(r.point);
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (pts[i] != pts[i + 1])
        for (const RootIntersection& r : intersect(Segment{pts[i], pts[i + 1]}, c)) vs.push_back(r.point);
  }
  for (std::size_t i = 0; i + 3 < n; ++i) {
    if (pts[i] == pts[i + 1] || pts[i + 2] == pts[i + 3]) continue;
    const SegmentIntersection x = intersect(Segment{pts[i], pts[i + 1]}, Segment{pts[i + 2], pts[i + 3]});
    out.push_back(static_cast<int>(x.kind));
    if (x.kind != SegmentIntersection::Kind::None) vs.push_back(x.first);
  }
  for (const RootPoint& p : vs)
    for (const RootPoint& q : vs) out.push_back(to_int(compare_xy(p, q)));
  for (const RootPoint& p : vs)
    for (const XCurve& c : curves) {
      if (compare_x(p, c.left()) == Comparison::Smaller || compare_x(p, c.right()) == Comparison::Larger) continue;
      out.push_back(to_int(compare_y_at_x(p, c)));
    }
  // Orders at common left / right ends.
  for (const XCurve& a : curves)
    for (const XCurve& b : curves) {
      if (equal(a.left(), b.left())) out.push_back(to_int(compare_y_right_of(a, b, a.left())));
      if (equal(a.right(), b.right())) out.push_back(to_int(compare_y_left_of(a, b, a.right())));
    }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r{data, size};
  std::vector<Point> pts;
  while (r.more() && pts.size() < 8) {
    const double x = r.next(), y = r.next();
    pts.push_back(Point{x, y});
  }
  set_force_exact(false);
  const std::vector<int> filtered = evaluate(pts);
  set_force_exact(true);
  const std::vector<int> exact = evaluate(pts);
  set_force_exact(false);
  if (filtered != exact) std::abort();
  return 0;
}
