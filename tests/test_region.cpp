// Geometry out: a region's boundary as oriented cycles (region.hpp), checked by arranging the
// written cycles again.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <arcsweep/arcsweep.hpp>
#include <arcsweep/arrangement/region.hpp>

#include "written_boundary.hpp"

using namespace arcsweep;

namespace {

// Every bounded face of the cycles' own arrangement has winding 0 or 1 (so nonzero and even-odd
// fill the same faces), and the filled area is the region's.
void check_clean(const std::vector<RegionCycle>& cycles, double area) {
  const written_boundary::Rearranged again = written_boundary::rearranged(cycles);
  REQUIRE(again.closed);
  CHECK(again.other_faces == 0);
  CHECK(again.area == Approx(area).epsilon(1e-9));
  double sum = 0;
  for (const RegionCycle& c : cycles) sum += c.area;
  CHECK(sum == Approx(area).epsilon(1e-9));
}

std::vector<CurveRecord> square(double x0, double y0, double s, bool ccw = true) {
  const Point p[4] = {{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}};
  std::vector<CurveRecord> r;
  for (int k = 0; k < 4; ++k) {
    const int a = ccw ? k : 3 - k, b = ccw ? (k + 1) % 4 : (6 - k) % 4;
    r.push_back(Segment{p[a], p[b]});
  }
  return r;
}

}  // namespace

TEST_CASE("region: a square and an overlapping circle give one counterclockwise cycle", "[region]") {
  std::vector<CurveRecord> curves = square(0, 0, 2);
  curves.push_back(CircleRecord{{2, 2}, 1});
  const Arrangement a = build_arrangement(curves).value();
  const auto cycles = region_boundary(a, FillRule::NonZero);
  REQUIRE(cycles.ok());
  REQUIRE(cycles->size() == 1);
  const double area = 4 + M_PI - M_PI / 4;
  CHECK((*cycles)[0].area == Approx(area));
  CHECK_FALSE((*cycles)[0].hole());
  // Each curve ends where the next begins (exactly: the same vertex).
  const auto& cs = (*cycles)[0].curves;
  for (std::size_t i = 0; i < cs.size(); ++i) CHECK(cs[i].target == cs[(i + 1) % cs.size()].source);
  check_clean(*cycles, area);
  // Even-odd leaves out the quarter disk they share; the two parts left touch at two vertices.
  const auto even = region_boundary(a, FillRule::EvenOdd);
  REQUIRE(even.ok());
  check_clean(*even, 4 + M_PI - 2 * (M_PI / 4));
}

TEST_CASE("region: holes run clockwise, and nested islands counterclockwise again", "[region]") {
  // Three nested squares, all counterclockwise: windings 1, 2, 3 from outside in.
  std::vector<CurveRecord> curves = square(0, 0, 10);
  for (const auto& r : square(2, 2, 6)) curves.push_back(r);
  for (const auto& r : square(4, 4, 2)) curves.push_back(r);
  const Arrangement a = build_arrangement(curves).value();
  const auto even = region_boundary(a, FillRule::EvenOdd).value();  // winding 1 and 3 filled
  REQUIRE(even.size() == 3);
  int holes = 0;
  for (const RegionCycle& c : even) holes += c.hole();
  CHECK(holes == 1);
  check_clean(even, 100 - 36 + 4);
  const auto nonzero = region_boundary(a, FillRule::NonZero).value();
  REQUIRE(nonzero.size() == 1);  // inner boundaries lie between filled faces
  check_clean(nonzero, 100);
  const auto positive_2 = region_boundary(a, [&](FaceId f) { return a.face(f).winding >= 2; });
  REQUIRE(positive_2.size() == 1);
  CHECK(positive_2[0].area == Approx(36));
}

TEST_CASE("region: two squares touching at a corner give two cycles meeting at that vertex", "[region]") {
  std::vector<CurveRecord> curves = square(0, 0, 1);
  for (const auto& r : square(1, 1, 1)) curves.push_back(r);
  const Arrangement a = build_arrangement(curves).value();
  const auto cycles = region_boundary(a, FillRule::NonZero).value();
  REQUIRE(cycles.size() == 2);
  for (const RegionCycle& c : cycles) CHECK(c.area == Approx(1));
  check_clean(cycles, 2);
}

TEST_CASE("region: open curves have no region; SVG path data closes every cycle", "[region]") {
  const Arrangement open = build_arrangement({Segment{{0, 0}, {1, 0}}}).value();
  CHECK_FALSE(region_boundary(open, FillRule::NonZero).ok());
  const Arrangement disk = build_arrangement({CircleRecord{{0, 0}, 2}}).value();
  const auto cycles = region_boundary(disk, FillRule::NonZero).value();
  REQUIRE(cycles.size() == 1);
  CHECK(cycles[0].area == Approx(4 * M_PI));
  const std::string d = region_svg_path(cycles);
  CHECK(d.rfind("M ", 0) == 0);
  CHECK(d.find(" A 2 2 0 0 1 ") != std::string::npos);
  CHECK(d.substr(d.size() - 1) == "Z");
  check_clean(cycles, 4 * M_PI);
}

TEST_CASE("region: a written arc far shorter than its radius keeps its middle between its ends", "[region]") {
  // Two circles of radius 4 whose centres (rotated as doubles) lie just under 8 apart: under
  // even-odd their lens, about 1e-7 across, is left out, and each cycle runs round it along the
  // other circle, an arc shorter than the square root of its radius times its ends' rounding.
  const Arrangement a =
      build_arrangement({CircleRecord{{7.618982822274287, 25.453767066343417}, 4}, CircleRecord{{15.261674735279135, 27.817928719634132}, 4}})
          .value();
  const auto cycles = region_boundary(a, FillRule::EvenOdd).value();
  REQUIRE(cycles.size() == 2);
  int short_arcs = 0;
  for (const RegionCycle& c : cycles)
    for (const RegionCurve& k : c.curves) {
      const Point s = k.source_approx, t = k.target_approx, m = k.mid_approx;
      const double dx = t.x - s.x, dy = t.y - s.y, along = ((m.x - s.x) * dx + (m.y - s.y) * dy) / (dx * dx + dy * dy);
      INFO("chord " << std::hypot(dx, dy) << ", middle at " << along << " of it");
      CHECK((along > 0.25 && along < 0.75));
      short_arcs += std::hypot(dx, dy) < 1e-6;
    }
  CHECK(short_arcs == 2);
  check_clean(cycles, a.filled_area(FillRule::EvenOdd).value());
}

TEST_CASE("region: written vertices where a nearly straight arc crosses others lie on both", "[region]") {
  // A closed path of three-point arcs on a grid rotated by 0.3 rad (as doubles): the fourth side's
  // three points were collinear, and its circle has a radius near 5.6e15; the enclosures of its
  // crossings span whole units, and their middles are far from the crossings.
  const std::vector<CurveRecord> path = {
      ArcRecord{{0.5877480526871075, 7.577477249523254}, {1.474308672671126, 4.7114677821464355}, {4.340318140047945, 5.5980284021304545}},
      ArcRecord{{4.340318140047945, 5.5980284021304545}, {2.7939412375996593, 7.213181173720327}, {3.158237313402586, 9.419374358632878}},
      ArcRecord{{3.158237313402586, 9.419374358632878}, {4.409094009189531, 8.759558076168613}, {5.364430498315137, 9.055078282829951}},
      ArcRecord{{5.364430498315137, 9.055078282829951}, {6.615287194102083, 8.395262000365685}, {8.161664096550368, 6.780109228775813}},
      ArcRecord{{8.161664096550368, 6.780109228775813}, {3.9760220642450173, 3.3918352172179027}, {0.5877480526871075, 7.577477249523254}},
      ArcRecord{{1.8386047484740535, 6.917660967058987}, {2.5671969000799066, 11.330047336884089}, {6.09302264992099, 13.467464652655053}},
      ArcRecord{{6.09302264992099, 13.467464652655053}, {4.7733900849924575, 10.965751261081163}, {6.615287194102083, 8.395262000365685}},
      ArcRecord{{6.615287194102083, 8.395262000365685}, {3.4537575200639257, 8.464037869507273}, {0.2922278460257677, 8.532813738648859}},
      ArcRecord{{0.2922278460257677, 8.532813738648859}, {0.8832682593484469, 6.622140760397647}, {2.7939412375996593, 7.213181173720327}},
      ArcRecord{{2.7939412375996593, 7.213181173720327}, {1.5430845418127141, 7.872997456184594}, {1.8386047484740535, 6.917660967058987}},
  };
  const Arrangement a = build_arrangement(path).value();
  for (const FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
    INFO(to_string(rule));
    check_clean(region_boundary(a, rule).value(), a.filled_area(rule).value());
  }
}
