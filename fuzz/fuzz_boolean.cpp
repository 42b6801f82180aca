// Fuzz target: bytes -> two operands of closed rings (segments and arcs between points of a small
// grid, mostly turned by an angle, and circles) under fill rules from the bytes -> boolean operations, then check
//  * A u B and B u A, A n B and B n A have the same area (each is one exact value, rounded);
//  * A - A is empty, and A xor B's area is A - B's plus B - A's (to rounding: separately rounded);
//  * |A u B| + |A n B| = |A| + |B| (to rounding);
//  * every boundary, written to doubles and arranged again, has the same area and winding 0 or 1
//    on every face but slivers that the rounding of its ends made (docs/boolean.md: two arcs
//    tangent at a point can cross once their ends and middles are doubles), whose area together
//    is below 1e-9 of the result's;
//  * the result snap rounded to a grid keeps what snap rounding promises (tests/snap_check.hpp):
//    grid points only, no two edges crossing between them, winding 0 or 1, the area within bounds;
//  * unite() of ten moved copies of A and B (divided and conquered) has combine()'s area exactly.
// Any failure aborts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>

#include "byte_reader.hpp"
#include "../tests/arrangement_families.hpp"
#include "../tests/snap_check.hpp"
#include "../tests/written_boundary.hpp"

using namespace arcsweep;

namespace {

struct Reader : ByteReader {
  // The last byte turns every point by an angle (a quarter of inputs keep the half grid, whose
  // exact coincidences the rest loses; turned, coordinates are no longer short binary fractions).
  Reader(const std::uint8_t* d, std::size_t n) : ByteReader(d, n) {
    const int turn = n > 0 ? d[n - 1] : 0;
    if (turn % 4 != 0) angle = turn * 0.0123;
  }
  double angle = 0;
  Point point() {
    const double x = static_cast<double>(static_cast<int>(byte() % 13) - 6) / 2;  // -3 .. 3, step 1/2
    const double y = static_cast<double>(static_cast<int>(byte() % 13) - 6) / 2;
    if (angle == 0) return {x, y};
    return {x * std::cos(angle) - y * std::sin(angle), x * std::sin(angle) + y * std::cos(angle)};
  }
  // A closed ring of 2 to 5 corners, each side a segment or an arc through a point off it; or a circle.
  void ring(std::vector<CurveRecord>& out) {
    const int n = 2 + byte() % 4;
    if (n == 5 && byte() % 2) {
      out.push_back(CircleRecord{point(), 0.5 + byte() % 6 * 0.5});
      return;
    }
    std::vector<Point> p;
    for (int i = 0; i < n; ++i) p.push_back(point());
    for (int i = 0; i < n; ++i) {
      if (byte() % 3 == 0) out.push_back(ArcRecord{p[i], point(), p[(i + 1) % n]});
      else out.push_back(Segment{p[i], p[(i + 1) % n]});
    }
  }
  Region operand() {
    Region r;
    r.rule = static_cast<FillRule>(byte() % 4);
    const int rings = 1 + byte() % 3;
    for (int i = 0; i < rings; ++i) ring(r.curves);
    return r;
  }
};

void check(bool ok) {
  if (!ok) std::abort();
}

bool close(double x, double y) { return std::fabs(x - y) <= 1e-9 * std::max({1.0, std::fabs(x), std::fabs(y)}); }

double area(const Region& a, const Region& b, BooleanOp op) {
  const Result<BooleanResult> r = boolean(a, b, op);
  check(static_cast<bool>(r));  // closed operands never fail
  const written_boundary::Rearranged again = written_boundary::rearranged(r->boundary);
  check(again.closed);
  check(again.other_area <= 1e-9 * std::max(1.0, std::fabs(r->area)));
  check(close(again.area, r->area));
  return r->area;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r(data, size);
  const Region A = r.operand(), B = r.operand();
  const Region none{};
  const double a = area(A, none, BooleanOp::Union), b = area(B, none, BooleanOp::Union);
  const double u = area(A, B, BooleanOp::Union), i = area(A, B, BooleanOp::Intersection);
  check(u == area(B, A, BooleanOp::Union));
  check(i == area(B, A, BooleanOp::Intersection));
  check(close(u + i, a + b));
  check(area(A, A, BooleanOp::Difference) == 0);
  check(close(area(A, B, BooleanOp::Xor), area(A, B, BooleanOp::Difference) + area(B, A, BooleanOp::Difference)));

  // The overlay's pieces: the ones covering each operand add up to its area, all of them to the union.
  const Overlay o = overlay({A, B}).value();
  double in_a = 0, in_b = 0, all = 0;
  for (const OverlayPiece& p : overlay_pieces(o)) {
    all += p.area;
    for (const std::uint32_t k : p.covering) (k == 0 ? in_a : in_b) += p.area;
  }
  check(close(in_a, a) && close(in_b, b) && close(all, u));

  // Containment on the grid the corners lie on (and between): a point off both operands'
  // boundaries lies in a op b exactly when op holds of where it lies against each.
  const BooleanOp op = static_cast<BooleanOp>(r.byte() % 4);
  const BooleanResult result = boolean(A, B, op).value();
  for (int k = 0; k < 8; ++k) {
    const Point p{r.point().x + (r.byte() % 2) * 0.25, r.point().y + (r.byte() % 2) * 0.25};
    const Containment ca = containment(o, 0, p).value(), cb = containment(o, 1, p).value();
    if (ca == Containment::Boundary || cb == Containment::Boundary) continue;
    const bool want = holds(op, ca == Containment::Inside, cb == Containment::Inside);
    check(containment(result, p).value() == (want ? Containment::Inside : Containment::Outside));
  }

  // Snapped to a grid finer or coarser than the corners' (or off it: a third).
  const double grids[] = {1, 0.5, 0.25, 1.0 / 3, 0.1, 0.01};
  // (An arc through three nearly collinear points whose middle is not between its ends goes round
  // a huge circle: a grid too fine for such a region is the documented error.)
  const Result<SnappedRegion> snapped = snap_round(result, grids[r.byte() % 6]);
  if (snapped) check(snap_check::problem(*snapped, result).empty());
  else check(snapped.error().message.find("is too fine for") != std::string::npos);

  // Dissolve: A and B, each also moved by a few small steps, as ten regions (more than unite()
  // takes in one sweep, their boxes deeply overlapping: divided and conquered) against combine()'s
  // one sweep of them all: the same exact region, so the same area bit for bit.
  std::vector<Region> many;
  for (int k = 0; k < 5; ++k)
    for (const Region* x : {&A, &B})
      many.push_back(Region{families::map_points(x->curves, [k](Point p) { return Point{p.x + k * 0.25, p.y + k * 0.125}; }), x->rule});
  const auto any = [](const std::vector<bool>& in) { return std::find(in.begin(), in.end(), true) != in.end(); };
  check(unite(many).value().area == combine(many, any).value().area);
  return 0;
}
