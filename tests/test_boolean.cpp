// Boolean operations and overlay (boolean.hpp): closed forms, identities on random operands, the
// output boundary arranged again, shared borders, bad operands.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "arrangement_families.hpp"
#include "boolean_shapes.hpp"

using namespace arcsweep;
using namespace families;

namespace {

std::vector<CurveRecord> rectangle(double x0, double y0, double x1, double y1) {
  const Point p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  std::vector<CurveRecord> c;
  for (int i = 0; i < 4; ++i) c.push_back(Segment{p[i], p[(i + 1) % 4]});
  return c;
}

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
      const Arrangement again = build_arrangement(region_records(un.boundary)).value();
      REQUIRE(again.closed());
      for (std::uint32_t f = 0; f < again.number_of_faces(); ++f) {
        const int w = again.face(FaceId(f)).winding;
        CHECK((w == 0 || w == 1));
      }
      CHECK(close(again.filled_area(FillRule::NonZero).value(), un.area));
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
