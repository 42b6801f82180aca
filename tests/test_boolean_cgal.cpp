// Boolean operations against CGAL (circle-segment traits, exact kernel), the area of every
// operation within 1e-9 (relative), by two oracles:
//  * General_polygon_set_2, which wants each operand as simple closed curves: unions of convex
//    polygons, convex polygons whose sides bulge outwards as arcs, and circles;
//  * the faces of CGAL's arrangement of both operands' curves with their two winding numbers
//    (cgal_oracle::winding_faces), which takes any closed curves under any fill rules, as a Region
//    does: random self-crossing polygons and arc polygons, grids of tangent, overlapping and
//    coincident circles, stars, and paths of the bundled SVGs. There every result's written
//    boundary, arranged again, is also checked to have winding 0 or 1 and the same area.
// Every input is also placed elsewhere: rotated, scaled, translated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/arrangement/boolean.hpp>

#include "arrangement_families.hpp"
#include "boolean_shapes.hpp"
#include "cgal_oracle.hpp"
#include "written_boundary.hpp"

using namespace arcsweep;

namespace {

using shapes::Ring;
using shapes::random_operand;

// The union of counterclockwise rings is their nonzero region; with every ring turned clockwise
// (`reverse`), their negative region.
Region as_region(const std::vector<Ring>& rings, bool reverse) {
  Region r;
  for (const Ring& k : rings) {
    for (auto c = k.rbegin(); reverse && c != k.rend(); ++c) {
      if (const auto* s = std::get_if<Segment>(&*c)) r.curves.push_back(Segment{s->target, s->source});
      else if (const auto* a = std::get_if<ArcRecord>(&*c)) r.curves.push_back(ArcRecord{a->target, a->mid, a->source});
      else {  // a circle runs counterclockwise: two clockwise arcs through its four extremes instead
        const CircleRecord& k = std::get<CircleRecord>(*c);
        const double x = k.centre.x, y = k.centre.y, q = k.radius;
        r.curves.push_back(ArcRecord{{x + q, y}, {x, y - q}, {x - q, y}});
        r.curves.push_back(ArcRecord{{x - q, y}, {x, y + q}, {x + q, y}});
      }
    }
    if (!reverse) r.curves.insert(r.curves.end(), k.begin(), k.end());
  }
  r.rule = reverse ? FillRule::Negative : FillRule::NonZero;
  return r;
}

// Where an input is put: rotated by `angle` about `about` (when angle is not 0), then scaled about
// the origin, then moved by `shift`; every point of the records (an arc's three, a circle's
// centre; a circle's radius scaled) computed in doubles, which both arcsweep and CGAL get.
struct Placement {
  const char* name;
  double angle = 0;
  Point about{};
  double scale = 1;
  Point shift{};
  bool cgal_moved_back = false;  // CGAL gets the placed records moved back by -shift
};

std::vector<CurveRecord> placed(const std::vector<CurveRecord>& records, const Placement& p) {
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  std::vector<CurveRecord> out = families::map_points(records, [&](Point q) {
    if (p.angle != 0) q = {p.about.x + c * (q.x - p.about.x) - s * (q.y - p.about.y), p.about.y + s * (q.x - p.about.x) + c * (q.y - p.about.y)};
    return Point{q.x * p.scale + p.shift.x, q.y * p.scale + p.shift.y};
  });
  for (CurveRecord& r : out)
    if (auto* k = std::get_if<CircleRecord>(&r)) k->radius *= std::fabs(p.scale);
  return out;
}

std::vector<Ring> mapped(const std::vector<Ring>& rings, double scale, double dx, double dy) {
  std::vector<Ring> out;
  for (const Ring& k : rings) out.push_back(placed(k, Placement{"", 0, {}, scale, {dx, dy}}));
  return out;
}

bool agree(double ours, double cgal) { return std::fabs(ours - cgal) <= 1e-9 * std::max(1.0, std::fabs(cgal)); }

}  // namespace

TEST_CASE("boolean vs CGAL General_polygon_set_2: convex polygons, arc polygons, circles", "[cgal][boolean]") {
  std::mt19937_64 rng(2027);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::vector<Ring> a0 = random_operand(rng, 2 + trial % 3), b0 = random_operand(rng, 2 + (trial + 1) % 3);
    for (const auto& [scale, dx, dy] : {std::tuple{1.0, 0.0, 0.0}, std::tuple{0.125, 0.0, 0.0}, std::tuple{0.125, 1e6, -3e5}}) {
      const std::vector<Ring> a = mapped(a0, scale, dx, dy), b = mapped(b0, scale, dx, dy);
      INFO("trial " << trial << " scale " << scale);
      // CGAL gets the same shapes moved back by (-dx, -dy), which is exact here (Sterbenz: each
      // coordinate is within a factor 2 of the shift). The oracle's areas are doubles computed from
      // CGAL's exact curves through to_double; on the shapes near 10^6 themselves they were off by
      // up to 2e-5 (relative), while ours matched the unmoved shapes' to 1e-11.
      const cgal_oracle::BooleanAreas c = cgal_oracle::boolean_areas(mapped(a, 1, -dx, -dy), mapped(b, 1, -dx, -dy));
      // Odd trials: every polygon turned clockwise under the negative rule (CGAL turns them back).
      const bool reverse = trial % 2 == 1;
      const Region A = as_region(a, reverse), B = as_region(b, reverse);
      CHECK(agree(unite({A}).value().area, c.a));
      CHECK(agree(unite({B}).value().area, c.b));
      CHECK(agree(boolean(A, B, BooleanOp::Union).value().area, c.union_));
      CHECK(agree(boolean(A, B, BooleanOp::Intersection).value().area, c.intersection));
      CHECK(agree(boolean(A, B, BooleanOp::Difference).value().area, c.difference));
      CHECK(agree(boolean(A, B, BooleanOp::Xor).value().area, c.symmetric_difference));
      compared += 6;
    }
  }
  CHECK(compared == 216);
}

namespace {

using Rules = std::pair<FillRule, FillRule>;  // A's, B's

// The places every input of the winding oracle is also tried in. The far one keeps exact
// tangencies and shared points exact (a power of two and a shift of few bits); CGAL gets it moved
// back (checked exact below), since the oracle's areas are doubles from CGAL's exact curves
// through to_double and lose digits at 10^6 (see the test above).
const Placement kPlacements[] = {
    {"as given"},
    {"rotated by 0.3 rad about (7, -3)", 0.3, {7, -3}},
    {"scaled by 1/4, moved to (1e6, -3e5)", 0, {}, 0.25, {1e6, -3e5}, true},
    {"rotated by -1.1 rad about (20, 10), scaled by 3.7, moved by (-250.5, 125.25)", -1.1, {20, 10}, 3.7, {-250.5, 125.25}},
};

// The records moved by -d, each coordinate's difference exact (an error-free sum: x - d rounded,
// and what that rounding lost, which must be 0).
std::vector<CurveRecord> moved_back(const std::vector<CurveRecord>& records, Point d) {
  bool exact = true;
  const auto minus = [&](double x, double y) {
    const double r = x - y, z = r - x;
    exact = exact && (x - (r - z)) + (-y - z) == 0;
    return r;
  };
  std::vector<CurveRecord> out = families::map_points(records, [&](Point q) { return Point{minus(q.x, d.x), minus(q.y, d.y)}; });
  REQUIRE(exact);
  return out;
}

struct Tally {
  int areas = 0;       // results (and operands alone) whose area was compared with CGAL's
  int boundaries = 0;  // results whose written boundary was arranged again
};

// Each operand alone (unite), and A op B for every op, under each pair of rules, wherever kPlacements
// puts them: every area against the sum of CGAL's faces where the rules say so, and every result's
// written boundary arranged again: closed, winding 0 or 1 on every face but rounding slivers (as
// the fuzz target allows: docs/boolean.md, "Written output is rounded"; below 1e-9 of the area
// together), and the same area.
void compare_with_cgal(const std::vector<CurveRecord>& a0, const std::vector<CurveRecord>& b0, const std::vector<Rules>& rules,
                       Tally& tally) {
  for (const Placement& p : kPlacements) {
    INFO(p.name);
    const std::vector<CurveRecord> a = placed(a0, p), b = placed(b0, p);
    const auto faces = p.cgal_moved_back ? cgal_oracle::winding_faces(moved_back(a, p.shift), moved_back(b, p.shift))
                                         : cgal_oracle::winding_faces(a, b);
    REQUIRE(faces);
    for (const auto& [rule_a, rule_b] : rules) {
      INFO("A " << to_string(rule_a) << ", B " << to_string(rule_b));
      const cgal_oracle::BooleanAreas c = cgal_oracle::boolean_areas_by_winding(*faces, rule_a, rule_b);
      const Region A{a, rule_a}, B{b, rule_b};
      const auto check = [&](const char* what, const Result<BooleanResult>& r, double cgal) {
        REQUIRE(r);
        INFO(what << ": ours " << r->area << ", CGAL's " << cgal);
        CHECK(agree(r->area, cgal));
        ++tally.areas;
        const written_boundary::Rearranged again = written_boundary::rearranged(r->boundary);
        REQUIRE(again.closed);
        INFO(again.other_faces << " faces of winding other than 0 and 1, area " << again.other_area);
        CHECK(again.other_area <= 1e-9 * std::max(1.0, std::fabs(r->area)));
        CHECK(agree(again.area, r->area));
        ++tally.boundaries;
      };
      check("A", unite({A}), c.a);
      check("B", unite({B}), c.b);
      check("A u B", boolean(A, B, BooleanOp::Union), c.union_);
      check("A n B", boolean(A, B, BooleanOp::Intersection), c.intersection);
      check("A - B", boolean(A, B, BooleanOp::Difference), c.difference);
      check("A xor B", boolean(A, B, BooleanOp::Xor), c.symmetric_difference);
    }
  }
}

constexpr int kPlaces = static_cast<int>(std::size(kPlacements));
const std::vector<Rules> kBothRules = {{FillRule::EvenOdd, FillRule::EvenOdd},
                                       {FillRule::NonZero, FillRule::NonZero},
                                       {FillRule::EvenOdd, FillRule::NonZero},
                                       {FillRule::NonZero, FillRule::EvenOdd}};
// Random paths run both ways round their lobes: the positive and negative rules differ there.
const std::vector<Rules> kAllRules = {{FillRule::EvenOdd, FillRule::EvenOdd}, {FillRule::NonZero, FillRule::NonZero},
                                      {FillRule::EvenOdd, FillRule::NonZero}, {FillRule::NonZero, FillRule::EvenOdd},
                                      {FillRule::Positive, FillRule::Negative}};

// On the integer grid (coordinates divided by 8 and rounded): shared corners and sides, corners
// on sides, arcs through grid points.
std::vector<CurveRecord> on_grid(const std::vector<CurveRecord>& records) {
  return families::map_points(records, [](Point q) { return Point{std::round(q.x / 8), std::round(q.y / 8)}; });
}

}  // namespace

TEST_CASE("boolean vs CGAL's two-winding faces: random self-crossing segment polygons", "[cgal][boolean]") {
  Tally tally;
  for (unsigned trial = 0; trial < 12; ++trial) {
    INFO("trial " << trial);
    // A: two polygons of 6 to 21 random corners, B: one of 9 to 24, in boxes of side 80 that
    // overlap (at most 40 apart); every other trial on the grid.
    const int m = 6 + 3 * static_cast<int>(trial % 6);
    std::vector<CurveRecord> a = families::closed_polygons(2, m, 100 + trial, 40, 80), b = families::closed_polygons(1, m + 3, 200 + trial, 40, 80);
    if (trial % 2 == 1) a = on_grid(a), b = on_grid(b);
    compare_with_cgal(a, b, kAllRules, tally);
  }
  CHECK(tally.areas == 12 * kPlaces * 5 * 6);
  CHECK(tally.boundaries == tally.areas);
}

TEST_CASE("boolean vs CGAL's two-winding faces: random self-crossing arc polygons", "[cgal][boolean]") {
  Tally tally;
  for (unsigned trial = 0; trial < 8; ++trial) {
    INFO("trial " << trial);
    // Every side a three-point arc whose middle is pushed off the chord by up to 0.6 of it; on the
    // grid, some arcs' three points are collinear (segments), and rotated, nearly so.
    const int m = 4 + 2 * static_cast<int>(trial % 4);
    std::vector<CurveRecord> a = families::closed_arc_paths(2, m, 300 + trial, 40, 80, 1),
                             b = families::closed_arc_paths(1, m + 3, 400 + trial, 40, 80, 1);
    if (trial % 2 == 1) a = on_grid(a), b = on_grid(b);
    compare_with_cgal(a, b, kAllRules, tally);
  }
  CHECK(tally.areas == 8 * kPlaces * 5 * 6);
  CHECK(tally.boundaries == tally.areas);
}

namespace {

// n x n circles of the given radius, centres `spacing` apart from `origin`.
std::vector<CurveRecord> circle_grid(int n, double spacing, double radius, Point origin) {
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.push_back(CircleRecord{{origin.x + i * spacing, origin.y + j * spacing}, radius});
  return c;
}

}  // namespace

TEST_CASE("boolean vs CGAL's two-winding faces: grids of tangent, overlapping and coincident circles", "[cgal][boolean]") {
  // Radius half the spacing: every circle tangent to its four neighbours.
  const std::vector<CurveRecord> tangent = circle_grid(5, 8, 4, {0, 0});
  const std::pair<std::vector<CurveRecord>, std::vector<CurveRecord>> cases[] = {
      {tangent, circle_grid(5, 8, 5.5, {4, 4})},  // B's circles overlap each other and A's
      {tangent, circle_grid(5, 8, 4, {8, 0})},    // four of B's five columns are A's circles again
      // B's circles touch A's from inside where A's touch each other: three circles through a point.
      {tangent, circle_grid(5, 8, 2, {2, 0})},
      {circle_grid(5, 8, 6, {0, 0}), circle_grid(4, 8, 4, {4, 4})},  // A's overlap, B's touch, across A's
  };
  Tally tally;
  for (const auto& [a, b] : cases) compare_with_cgal(a, b, {kBothRules.begin(), kBothRules.begin() + 3}, tally);
  CHECK(tally.areas == 4 * kPlaces * 3 * 6);
  CHECK(tally.boundaries == tally.areas);
}

TEST_CASE("boolean vs CGAL's two-winding faces: stars {n/k}", "[cgal][boolean]") {
  // Single self-crossing polygons (winding k at the centre), each pair with different centres or
  // turned against each other.
  const auto star = [](int n, int k, double radius, double angle, Point centre) {
    return placed(families::star(n, k, radius), Placement{"", angle, {0, 0}, 1, centre});
  };
  const std::pair<std::vector<CurveRecord>, std::vector<CurveRecord>> cases[] = {
      {star(5, 2, 100, 0, {0, 0}), star(7, 3, 90, 0.2, {30, 20})},
      {star(9, 4, 100, 0, {0, 0}), star(5, 2, 60, 1.0, {50, -10})},
      {star(7, 3, 100, 0, {0, 0}), star(9, 4, 100, 0.5, {0, 0})},  // the same centre
      {star(7, 2, 80, 0, {10, 0}), star(11, 5, 100, 0.1, {-20, 15})},
      {star(17, 6, 100, 0, {0, 0}), star(5, 2, 100, M_PI / 5, {0, 0})},  // the same radius and centre
  };
  Tally tally;
  for (const auto& [a, b] : cases) compare_with_cgal(a, b, kBothRules, tally);
  CHECK(tally.areas == 5 * kPlaces * 4 * 6);
  CHECK(tally.boundaries == tally.areas);
}

TEST_CASE("boolean vs CGAL's two-winding faces: paths of the bundled SVGs", "[cgal][boolean]") {
  // Each path approximated by biarcs (tolerance 0.1) is one operand under its own fill rule, then
  // both under the other rule, then A under its own and B under the other.
  const auto paths = [](const char* name) {
    const auto scene = approx::read_svg_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/" + name);
    REQUIRE(scene);
    approx::ApproxOptions o;
    o.tolerance = 0.1;
    const auto result = approx::approximate_scene(*scene, o, /*measure=*/false);
    REQUIRE(result);
    std::vector<Region> out;
    for (std::size_t i = 0; i < result->paths.size(); ++i) out.push_back(Region{result->paths[i].records, scene->paths[i].rule});
    return out;
  };
  const auto other = [](FillRule r) { return r == FillRule::EvenOdd ? FillRule::NonZero : FillRule::EvenOdd; };
  const std::vector<Region> tiger = paths("tiger.svg"), lion = paths("lion.svg");
  const Region spiral_high = paths("spiral-high-winding.svg").at(0), spiral_low = paths("spiral-low-winding.svg").at(0);
  const Region crossing = paths("self_intersecting_path.svg").at(0);
  std::vector<std::pair<Region, Region>> pairs;
  // Tiger paths that overlap: the two halves of the body, nearly equal stripes (7, 8) and patches
  // (46, 47), and pairs of the larger paths (up to 508 curves).
  for (const auto& [i, j] : {std::pair{5, 6}, {7, 8}, {46, 47}, {22, 23}, {76, 80}, {79, 91}, {67, 76}, {5, 129}})
    pairs.push_back({tiger.at(static_cast<std::size_t>(i)), tiger.at(static_cast<std::size_t>(j))});
  // Lion polygons, on integer coordinates, that overlap (some sharing corners).
  for (const auto& [i, j] : {std::pair{3, 6}, {5, 104}, {6, 97}, {20, 126}, {0, 1}})
    pairs.push_back({lion.at(static_cast<std::size_t>(i)), lion.at(static_cast<std::size_t>(j))});
  pairs.push_back({spiral_high, spiral_low});
  pairs.push_back({crossing, spiral_high});
  Tally tally;
  for (const auto& [a, b] : pairs) {
    INFO(a.curves.size() << " and " << b.curves.size() << " curves");
    // They do overlap (else their intersection says little).
    CHECK(boolean(a, b, BooleanOp::Intersection).value().area > 0);
    compare_with_cgal(a.curves, b.curves, {{a.rule, b.rule}, {other(a.rule), other(b.rule)}, {a.rule, other(b.rule)}}, tally);
  }
  CHECK(pairs.size() == 15);
  CHECK(tally.areas == 15 * kPlaces * 3 * 6);
  CHECK(tally.boundaries == tally.areas);
}
