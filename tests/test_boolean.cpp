// Boolean operations and overlay (boolean.hpp): closed forms, identities on random operands, the
// output boundary arranged again, shared borders, bad operands.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include <gmpxx.h>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "arrangement_families.hpp"
#include "boolean_shapes.hpp"
#include "written_boundary.hpp"

using namespace arcsweep;
using namespace families;

namespace {

using shapes::rectangle;

double area_of(const Region& a, const Region& b, BooleanOp op) { return boolean(a, b, op).value().area; }

// Whether x and y agree to a relative 1e-12 (results written to doubles and arranged again, or
// sums of separately rounded areas: not bit for bit).
bool close(double x, double y) { return std::fabs(x - y) <= 1e-12 * std::max({1.0, std::fabs(x), std::fabs(y)}); }

// The region a result's boundary stands for, as records (ends rounded to doubles).
Region as_region(const BooleanResult& r) { return Region{region_records(r.boundary), FillRule::NonZero}; }

}  // namespace

TEST_CASE("boolean: two overlapping squares, every operation", "[boolean]") {
  const Region a{rectangle(0, 0, 2, 2)}, b{rectangle(1, 1, 3, 3)};
  CHECK(area_of(a, b, BooleanOp::Union) == 7);
  CHECK(area_of(a, b, BooleanOp::Intersection) == 1);
  CHECK(area_of(a, b, BooleanOp::Difference) == 3);
  CHECK(area_of(a, b, BooleanOp::Xor) == 6);
  const BooleanResult u = boolean(a, b, BooleanOp::Union).value();
  REQUIRE(u.boundary.size() == 1);  // one outer boundary, no hole
  CHECK(u.boundary[0].area == 7);
  CHECK(u.boundary[0].curves.size() == 8);
  const BooleanResult x = boolean(a, b, BooleanOp::Xor).value();
  CHECK(x.boundary.size() == 2);  // two L shapes touching at two corners
}

TEST_CASE("boolean: two unit circles a radius apart (closed forms)", "[boolean]") {
  const Region a{{CircleRecord{{0, 0}, 1}}}, b{{CircleRecord{{1, 0}, 1}}};
  // The lens: 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2) = 2 pi / 3 - sqrt(3) / 2.
  const long double pi = std::acos(-1.0L);
  const double lens = static_cast<double>(2 * pi / 3 - std::sqrt(3.0L) / 2);
  const double disk = static_cast<double>(pi);
  CHECK(close(area_of(a, b, BooleanOp::Intersection), lens));
  CHECK(close(area_of(a, b, BooleanOp::Union), 2 * disk - lens));
  CHECK(close(area_of(a, b, BooleanOp::Difference), disk - lens));
  CHECK(close(area_of(a, b, BooleanOp::Xor), 2 * (disk - lens)));
}

TEST_CASE("boolean: identities on random segment and arc operands, both rules", "[boolean]") {
  for (const unsigned seed : {1u, 2u, 3u}) {
    for (const FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      const std::vector<std::vector<CurveRecord>> pool = {closed_polygons(6, 5, seed, 100, 40), closed_arc_paths(5, 6, seed + 10, 100, 40),
                                                          closed_polygons(4, 7, seed + 20, 100, 50)};
      const Region A{pool[0], rule}, B{pool[1], rule}, C{pool[2], rule};
      INFO("seed " << seed << " rule " << to_string(rule));
      const double a = unite({A}).value().area, b = unite({B}).value().area;
      const double u = area_of(A, B, BooleanOp::Union), i = area_of(A, B, BooleanOp::Intersection);
      CHECK(u == area_of(B, A, BooleanOp::Union));  // both the same exact value, rounded
      CHECK(i == area_of(B, A, BooleanOp::Intersection));
      CHECK(close(u + i, a + b));
      const BooleanResult self = boolean(A, A, BooleanOp::Difference).value();
      CHECK(self.area == 0);
      CHECK(self.boundary.empty());
      // A xor B = (A - B) u (B - A), the latter from the written boundaries, arranged again.
      const BooleanResult amb = boolean(A, B, BooleanOp::Difference).value(), bma = boolean(B, A, BooleanOp::Difference).value();
      CHECK(close(area_of(A, B, BooleanOp::Xor), area_of(as_region(amb), as_region(bma), BooleanOp::Union)));
      // A n (B u C) = (A n B) u (A n C), by area.
      const BooleanResult bc = boolean(B, C, BooleanOp::Union).value();
      const double left = area_of(A, as_region(bc), BooleanOp::Intersection);
      const BooleanResult ab = boolean(A, B, BooleanOp::Intersection).value(), ac = boolean(A, C, BooleanOp::Intersection).value();
      CHECK(close(left, area_of(as_region(ab), as_region(ac), BooleanOp::Union)));
      // The output boundary, arranged again, has winding 0 or 1 on every face and the same area.
      const BooleanResult un = boolean(A, B, BooleanOp::Union).value();
      const written_boundary::Rearranged again = written_boundary::rearranged(un.boundary);
      REQUIRE(again.closed);
      CHECK(again.other_faces == 0);
      CHECK(close(again.area, un.area));
    }
  }
}

TEST_CASE("boolean: a grid of squares sharing borders unites to its outline", "[boolean]") {
  std::vector<Region> cells;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) cells.push_back(Region{rectangle(i, j, i + 1, j + 1)});
  const BooleanResult r = unite(cells).value();
  CHECK(r.area == 30);
  REQUIRE(r.boundary.size() == 1);  // no slivers, no holes along the shared borders
  CHECK(r.boundary[0].area == 30);
  // The overlay's labels: every bounded face is one cell, covered by exactly that cell.
  for (std::uint32_t f = 1; f < r.overlay.arrangement.number_of_faces(); ++f)
    CHECK(r.overlay.covering(FaceId(f)).size() == 1);
}

TEST_CASE("boolean: overlay labels say which operands cover a face", "[boolean]") {
  const Overlay o = overlay({Region{rectangle(0, 0, 2, 2)}, Region{rectangle(1, 0, 3, 2)}, Region{rectangle(1.5, 0, 4, 2)}}).value();
  int triple = 0;
  for (std::uint32_t f = 1; f < o.arrangement.number_of_faces(); ++f)
    if (o.covering(FaceId(f)) == std::vector<std::uint32_t>{0, 1, 2}) ++triple;
  CHECK(triple == 1);  // [1.5, 2] x [0, 2]
}

TEST_CASE("boolean: overlay pieces merge the faces of one covering set, with their boundary and area", "[boolean]") {
  // Three bands: [0,1] by A only, [1,1.5] by A and B, [1.5,2] by all, [2,3] by B and C, [3,4] by C.
  // The middle square [1.5, 2] x [0, 1] is cut off by a fourth operand D to split the triple band
  // into two faces of different sets.
  const Overlay o = overlay({Region{rectangle(0, 0, 2, 2)}, Region{rectangle(1, 0, 3, 2)}, Region{rectangle(1.5, 0, 4, 2)},
                             Region{rectangle(1.5, 0, 2, 1)}})
                        .value();
  const std::vector<OverlayPiece> pieces = overlay_pieces(o);
  std::map<std::vector<std::uint32_t>, double> area;
  for (const OverlayPiece& p : pieces) {
    CHECK(area.count(p.covering) == 0);  // one piece per set
    area[p.covering] = p.area;
    // Its boundary, arranged again, has its area.
    CHECK(close(boolean(Region{region_records(p.boundary)}, Region{}, BooleanOp::Union).value().area, p.area));
  }
  CHECK(area.size() == 6);
  CHECK(area[{0}] == 2);
  CHECK(area[{0, 1}] == 1);
  CHECK(area[{0, 1, 2}] == 0.5);
  CHECK(area[{0, 1, 2, 3}] == 0.5);
  CHECK(area[{1, 2}] == 2);
  CHECK(area[{2}] == 2);

  // Random operands: the pieces covering operand i add up to its area, and all pieces to the union.
  std::mt19937_64 rng(11);
  for (int round = 0; round < 6; ++round) {
    std::vector<Region> regions;
    for (int i = 0; i < 4; ++i) {
      Region r;
      for (const shapes::Ring& ring : shapes::random_operand(rng, 3)) r.curves.insert(r.curves.end(), ring.begin(), ring.end());
      regions.push_back(r);
    }
    const Overlay ov = overlay(regions).value();
    const std::vector<OverlayPiece> ps = overlay_pieces(ov);
    double all = 0;
    for (const OverlayPiece& p : ps) all += p.area;
    CHECK(close(all, unite(regions).value().area));
    for (std::uint32_t i = 0; i < regions.size(); ++i) {
      double sum = 0;
      for (const OverlayPiece& p : ps)
        if (std::binary_search(p.covering.begin(), p.covering.end(), i)) sum += p.area;
      CHECK(close(sum, unite({regions[i]}).value().area));
    }
  }
}

TEST_CASE("boolean: empty and open operands", "[boolean]") {
  const Region square{rectangle(0, 0, 1, 1)}, empty{};
  CHECK(area_of(square, empty, BooleanOp::Union) == 1);
  CHECK(area_of(square, empty, BooleanOp::Intersection) == 0);
  CHECK(area_of(empty, empty, BooleanOp::Union) == 0);
  CHECK(boolean(empty, empty, BooleanOp::Xor).value().boundary.empty());
  Region open{rectangle(5, 5, 6, 6)};
  open.curves.pop_back();  // three sides of a square
  const Result<BooleanResult> r = boolean(square, open, BooleanOp::Union);
  REQUIRE(!r);
  CHECK(r.error().message.find("operand 1") != std::string::npos);
  CHECK(r.error().message.find("2 vertices") != std::string::npos);
  // Two open operands whose ends meet each other are still open, each on its own.
  Region half1{{Segment{{0, 0}, {1, 0}}, Segment{{1, 0}, {1, 1}}}}, half2{{Segment{{1, 1}, {0, 1}}, Segment{{0, 1}, {0, 0}}}};
  CHECK(!boolean(half1, half2, BooleanOp::Union));
}

TEST_CASE("boolean: unite of many deeply overlapping regions (divided and conquered) is one sweep's region", "[boolean]") {
  // Many regions whose boxes overlap deeply: unite() divides them into halves and unites the
  // halves' boundaries; combine() with "any operand" arranges every curve in one sweep. Both are
  // the same exact region, so the same area bit for bit and the same boundary.
  const auto any = [](const std::vector<bool>& in) { return std::find(in.begin(), in.end(), true) != in.end(); };
  int compared = 0;
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    for (const int n : {9, 40, 150}) {
      std::vector<Region> regions;
      for (const shapes::Ring& k : shapes::random_operand(rng, n, 8 * std::sqrt(static_cast<double>(n)))) regions.push_back(Region{k});
      // Self-crossing polygons and arc paths under other rules among them.
      regions.push_back(Region{closed_polygons(1, 7, seed, 30, 30), FillRule::EvenOdd});
      regions.push_back(Region{closed_arc_paths(1, 6, seed + 5, 30, 30), FillRule::Positive});
      INFO("seed " << seed << " regions " << regions.size());
      const BooleanResult divided = unite(regions).value(), one = combine(regions, any).value();
      CHECK(divided.area == one.area);
      CHECK(divided.boundary.size() == one.boundary.size());
      std::size_t curves_divided = 0, curves_one = 0;
      for (const RegionCycle& c : divided.boundary) curves_divided += c.curves.size();
      for (const RegionCycle& c : one.boundary) curves_one += c.curves.size();
      CHECK(curves_divided == curves_one);
      // The divided result's last sweep is of the halves' boundaries only: fewer faces.
      CHECK(divided.overlay.operands() == 2);
      CHECK(divided.overlay.arrangement.number_of_faces() < one.overlay.arrangement.number_of_faces());
      ++compared;
    }
  }
  CHECK(compared == 9);
  // An open region among many names its own index.
  std::mt19937_64 rng(7);
  std::vector<Region> regions;
  for (const shapes::Ring& k : shapes::random_operand(rng, 30, 40)) regions.push_back(Region{k});
  regions[17].curves = rectangle(1, 1, 2, 2);
  regions[17].curves.pop_back();
  const Result<BooleanResult> r = unite(regions);
  REQUIRE(!r);
  CHECK_THAT(r.error().message, Catch::Contains("operand 17: its curves are not closed"));
}

TEST_CASE("boolean: the US county map unites to its outline, without holes along shared borders", "[boolean][map]") {
  // data/us-counties.curves (scripts/us_counties.R): 3,085 polygons from the R package maps,
  // borders shared exactly, mostly clockwise, a few neighbours overlapping, some rings touching or
  // crossing themselves. Each closed run of segments is its own region.
  const Result<CurveFile> file = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/us-counties.curves");
  REQUIRE(file);
  std::vector<Region> rings;
  for (const std::vector<Segment>& ring : shapes::segment_rings(file->records))
    rings.push_back(Region{std::vector<CurveRecord>(ring.begin(), ring.end())});
  CHECK(rings.size() >= 3085);  // (a polygon that comes back to its first point counts twice)
  const BooleanResult u = unite(rings).value();
  std::size_t holes = 0;
  for (const RegionCycle& c : u.boundary) holes += c.hole();
  CHECK(holes == 0);  // no gap along any shared border
  // The area as a sum over the covered faces instead (each face's area rounded, then summed).
  double by_faces = 0;
  std::size_t overlaps = 0;
  for (std::uint32_t f = 1; f < u.overlay.arrangement.number_of_faces(); ++f) {
    const std::size_t k = u.overlay.covering(FaceId(f)).size();
    if (k > 0) by_faces += std::fabs(u.overlay.arrangement.face_area(FaceId(f)));
    overlaps += k > 1;
  }
  CHECK(close(u.area, by_faces));
  CHECK(overlaps < 20);  // every bounded face but a few overlaps is one county's
}

namespace {

// An independent oracle for polygon regions: the winding number by Sunday's crossing rule with a
// horizontal ray, in exact rationals (the library's containment uses a vertical ray over the
// arrangement's edges), and whether p lies on a side.
struct Exact {
  int winding = 0;
  bool on_side = false;
};
Exact exact_winding(const std::vector<CurveRecord>& segments, const mpq_class& px, const mpq_class& py) {
  Exact r;
  for (const CurveRecord& c : segments) {
    const Segment& s = std::get<Segment>(c);
    const mpq_class ax(s.source.x), ay(s.source.y), bx(s.target.x), by(s.target.y);
    const mpq_class left = (bx - ax) * (py - ay) - (px - ax) * (by - ay);  // > 0: p left of a -> b
    if (left == 0 && std::min(ax, bx) <= px && px <= std::max(ax, bx) && std::min(ay, by) <= py && py <= std::max(ay, by))
      r.on_side = true;
    if (ay <= py) {
      if (by > py && left > 0) ++r.winding;
    } else if (by <= py && left < 0) {
      --r.winding;
    }
  }
  return r;
}

// Where p lies against the region of integer-vertex polygons (coordinates 0..10, p on the
// half-integer grid), topologically: a point on a side is on the region's boundary only when the
// region is filled on one side of it and not on another. Beside every side through p, on both
// sides of it, a point q at distance 1/1024 from p and 1/2^20 off the side lies in the sector of
// the disk around p that the side bounds (no other side or crossing comes that close to p at these
// coordinates, and two distinct side directions differ by more than 1/1024 rad); p is inside or
// outside when all those points agree.
Containment expected(const std::vector<CurveRecord>& segments, FillRule rule, Point p) {
  const mpq_class px(p.x), py(p.y);
  const Exact at_p = exact_winding(segments, px, py);
  if (!at_p.on_side) return is_filled(rule, at_p.winding) ? Containment::Inside : Containment::Outside;
  int filled = 0, empty = 0;
  for (const CurveRecord& c : segments) {
    const Segment& s = std::get<Segment>(c);
    const mpq_class ax(s.source.x), ay(s.source.y), bx(s.target.x), by(s.target.y);
    if ((bx - ax) * (py - ay) - (px - ax) * (by - ay) != 0) continue;  // not on this side's line
    const mpq_class dx = bx - ax, dy = by - ay;
    for (const int along : {1, -1})
      for (const int off : {1, -1}) {
        const mpq_class k(1, 1024), h(1, 1 << 20);
        const mpq_class qx = px + along * k * dx + off * h * -dy, qy = py + along * k * dy + off * h * dx;
        const Exact e = exact_winding(segments, qx, qy);
        REQUIRE_FALSE(e.on_side);
        (is_filled(rule, e.winding) ? filled : empty) += 1;
      }
  }
  if (filled > 0 && empty > 0) return Containment::Boundary;
  return filled > 0 ? Containment::Inside : Containment::Outside;
}

}  // namespace

TEST_CASE("containment: exact on squares, a slanted side and circles, points on and a rounding away", "[boolean]") {
  const Region square{rectangle(0, 0, 2, 2)};
  const auto at = [](const Region& r, Point p) { return containment(r, p).value(); };
  CHECK(at(square, {1, 1}) == Containment::Inside);
  CHECK(at(square, {3, 1}) == Containment::Outside);
  CHECK(at(square, {-1, 0}) == Containment::Outside);  // on the bottom side's line, left of it
  for (const Point p : {Point{0, 1}, Point{2, 2}, Point{1, 0}, Point{1, 2}, Point{0, 0}, Point{2, 0.5}})
    CHECK(at(square, p) == Containment::Boundary);
  CHECK(at(square, {1, 1e-300}) == Containment::Inside);
  CHECK(at(square, {1, -1e-300}) == Containment::Outside);
  CHECK(at(square, {2 - 0x1p-52, 1}) == Containment::Inside);
  CHECK(at(square, {2 + 0x1p-51, 1}) == Containment::Outside);

  // Below the side (0,0)-(3,1) is inside; 1/3 rounded to a double lies just below or above y = x/3.
  const std::vector<CurveRecord> wedge = {Segment{{0, 0}, {3, 0}}, Segment{{3, 0}, {3, 1}}, Segment{{3, 1}, {0, 0}}};
  for (const Point p : {Point{1, 1.0 / 3}, Point{2, 2.0 / 3}, Point{0.1, 0.1 / 3}, Point{2.9, 2.9 / 3}})
    CHECK(at(Region{wedge}, p) == expected(wedge, FillRule::NonZero, p));

  // The unit circle against points whose squared distance from the centre is 1 only in real
  // numbers: the exact side, from rationals.
  const Region circle{{CircleRecord{{0, 0}, 1}}};
  for (const Point p : {Point{0.6, 0.8}, Point{0.28, 0.96}, Point{0.8, -0.6}, Point{-0.96, 0.28}, Point{1, 0},
                        Point{0, -1}, Point{0.5, 0.5}, Point{1, 1}}) {
    const mpq_class d = mpq_class(p.x) * mpq_class(p.x) + mpq_class(p.y) * mpq_class(p.y);
    const Containment want = d < 1 ? Containment::Inside : d == 1 ? Containment::Boundary : Containment::Outside;
    CHECK(at(circle, p) == want);
  }

  // Results: a point on one operand's side inside the other is inside their union, and on the
  // boundary of their difference.
  const Region b{rectangle(1, 1, 3, 3)};
  const BooleanResult u = boolean(square, b, BooleanOp::Union).value();
  const BooleanResult d = boolean(square, b, BooleanOp::Difference).value();
  const BooleanResult x = boolean(square, b, BooleanOp::Xor).value();
  CHECK(containment(u, {1, 1.5}).value() == Containment::Inside);
  CHECK(containment(u, {2, 1.5}).value() == Containment::Inside);
  CHECK(containment(u, {1, 1}).value() == Containment::Inside);  // a vertex of both, inside the union
  CHECK(containment(u, {3, 3}).value() == Containment::Boundary);
  CHECK(containment(d, {1, 1.5}).value() == Containment::Boundary);
  CHECK(containment(d, {0.5, 0.5}).value() == Containment::Inside);
  CHECK(containment(d, {2.5, 2.5}).value() == Containment::Outside);
  CHECK(containment(x, {1.5, 1.5}).value() == Containment::Outside);
  CHECK(containment(x, {2, 2}).value() == Containment::Boundary);

  // Bad queries.
  CHECK_FALSE(containment(square, {std::nan(""), 0}));
  CHECK_FALSE(containment(u, {0, INFINITY}));
  CHECK_FALSE(containment(u.overlay, 2, {0, 0}));
  CHECK_FALSE(containment(Region{{Segment{{0, 0}, {1, 0}}}}, {0.5, 0}));  // open curves bound nothing
}

TEST_CASE("containment: random self-crossing polygons on a grid against exact winding numbers, and results against "
          "their operands",
          "[boolean]") {
  std::mt19937 rng(2027);
  std::uniform_int_distribution<int> coord(0, 10), count(3, 8);
  const auto ring = [&] {
    std::vector<Point> v(static_cast<std::size_t>(count(rng)));
    for (Point& p : v) p = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    std::vector<CurveRecord> c;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!(v[i] == v[(i + 1) % v.size()])) c.push_back(Segment{v[i], v[(i + 1) % v.size()]});
    return c;
  };
  std::size_t checked = 0, boundary = 0, inside = 0;
  for (int round = 0; round < 12; ++round) {
    std::vector<CurveRecord> ca = ring(), cb = ring();
    const std::vector<CurveRecord> more = ring();
    ca.insert(ca.end(), more.begin(), more.end());  // two rings: crossings, shared sides
    const FillRule ra = round % 2 ? FillRule::EvenOdd : FillRule::NonZero, rb = FillRule::NonZero;
    const Region a{ca, ra}, b{cb, rb};
    const Overlay o = overlay({a, b}).value();
    const BooleanOp op = static_cast<BooleanOp>(round % 4);
    const BooleanResult r = boolean(a, b, op).value();
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 20; ++j) {
        const Point p{0.5 * i, 0.5 * j};
        const Containment in_a = containment(o, 0, p).value(), in_b = containment(o, 1, p).value();
        CHECK(in_a == expected(ca, ra, p));
        CHECK(in_b == expected(cb, rb, p));
        if (in_a != Containment::Boundary && in_b != Containment::Boundary) {
          const bool want = holds(op, in_a == Containment::Inside, in_b == Containment::Inside);
          CHECK(containment(r, p).value() == (want ? Containment::Inside : Containment::Outside));
        }
        ++checked;
        boundary += in_a == Containment::Boundary;
        inside += in_a == Containment::Inside;
      }
  }
  CHECK(checked == 12 * 21 * 21);
  CHECK(boundary > 100);  // (the grid puts many points on sides and vertices)
  CHECK(inside > 100);
}
