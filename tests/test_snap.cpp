// Snap rounding (snap.hpp): output on the grid, no two output edges crossing (arranged again, the
// only vertices are the output's own grid points), winding 0 or 1 on every face, the area within
// the bound the snapping distance gives; exact inputs on the grid unchanged; bad grid steps.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/arrangement/snap.hpp>

#include "arrangement_families.hpp"
#include "boolean_shapes.hpp"
#include "snap_check.hpp"

using namespace arcsweep;
using namespace families;

namespace {

using shapes::rectangle;

// Checks what snap rounding promises of s, the snapped boundary of `exact` (snap_check.hpp).
void check_snapped(const SnappedRegion& s, const BooleanResult& exact) {
  INFO("exact area " << exact.area << ", snapped " << s.area);
  CHECK(snap_check::problem(s, exact) == "");
}

}  // namespace

TEST_CASE("snap rounding: a boundary on the grid stays as it is", "[snap]") {
  const Region a{rectangle(0, 0, 2, 2)}, b{rectangle(1, 1, 3, 3)};
  const BooleanResult u = boolean(a, b, BooleanOp::Union).value();
  for (const double g : {1.0, 0.5, 0.25}) {
    const SnappedRegion s = snap_round(u, g).value();
    REQUIRE(s.cycles.size() == 1);
    CHECK(s.area == 7);
    CHECK(s.cycles[0].points.size() == 8);  // the outline's corners (2, 1) and (1, 2) included
    CHECK_FALSE(s.flattened);
    check_snapped(s, u);
  }
}

TEST_CASE("snap rounding: a gap thinner than a pixel closes, a sliver collapses", "[snap]") {
  // Two rectangles 0.1 apart, united, on a grid of 1: the gap's two sides snap onto one line and
  // cancel; the union becomes one cycle.
  const Region a{rectangle(0, 0, 4, 2)}, b{rectangle(0, 2.1, 4, 4)};
  const BooleanResult u = boolean(a, b, BooleanOp::Union).value();
  REQUIRE(u.boundary.size() == 2);
  const SnappedRegion s = snap_round(u, 1).value();
  check_snapped(s, u);
  CHECK(s.area == 16);
  // A sliver narrower than a pixel: the difference of two rectangles whose sides are 0.2 apart.
  const BooleanResult d = boolean(Region{rectangle(0, 0, 5, 5.2)}, Region{rectangle(-1, -1, 6, 5)}, BooleanOp::Difference).value();
  const SnappedRegion t = snap_round(d, 1).value();
  check_snapped(t, d);
  CHECK(t.cycles.empty());
  CHECK(t.area == 0);
}

TEST_CASE("snap rounding: random segment operands, every operation, both rules, several grids", "[snap]") {
  int checked = 0;
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    for (const FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      const Region A{closed_polygons(8, 6, seed, 100, 40), rule}, B{closed_polygons(6, 7, seed + 30, 100, 40), rule};
      for (const BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference, BooleanOp::Xor}) {
        const BooleanResult r = boolean(A, B, op).value();
        for (const double g : {4.0, 0.5, 1.0 / 3, 0.01}) {
          INFO("seed " << seed << " rule " << to_string(rule) << " op " << to_string(op) << " grid " << g);
          const SnappedRegion s = snap_round(r, g).value();
          CHECK_FALSE(s.flattened);
          check_snapped(s, r);
          ++checked;
        }
      }
    }
  }
  CHECK(checked == 128);
}

TEST_CASE("snap rounding: arcs are flattened, then snapped", "[snap]") {
  int checked = 0;
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    const Region A{closed_arc_paths(5, 6, seed + 10, 100, 40)};
    const Region B{shapes::joined(shapes::random_operand(rng, 6))};
    for (const BooleanOp op : {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Xor}) {
      const BooleanResult r = boolean(A, B, op).value();
      for (const double g : {2.0, 0.125, 0.001}) {
        INFO("seed " << seed << " op " << to_string(op) << " grid " << g);
        const SnappedRegion s = snap_round(r, g).value();
        CHECK(s.flattened == !r.boundary.empty());
        check_snapped(s, r);
        ++checked;
      }
    }
  }
  CHECK(checked == 27);
}

TEST_CASE("snap rounding: circles tangent at a point that is not a double", "[snap]") {
  // Radii 2 and 3, centres 5 apart: tangent at (1.2, 1.6). Written to doubles, the union's two
  // arcs can cross near that point; snapped, they only meet at grid points.
  for (const double s : {1.0, 3.0, 1.0 / 7}) {
    const Region a{{CircleRecord{{0, 0}, 2 * s}}}, b{{CircleRecord{{3 * s, 4 * s}, 3 * s}}};
    const BooleanResult u = boolean(a, b, BooleanOp::Union).value();
    for (const double g : {0.5 * s, 0.01 * s, 1e-6}) {
      INFO("scale " << s << " grid " << g);
      check_snapped(snap_round(u, g).value(), u);
    }
  }
}

TEST_CASE("snap rounding: a nearly straight arc is flattened from its chord, not its far centre", "[snap]") {
  // A circular segment 2000 wide and 5e-5 high (radius 1e10): points placed from the centre would
  // be off by about radius x 1e-16 = 1e-6, ten grid steps here.
  const double r = 1e10, sagitta = 1000.0 * 1000.0 / (r + std::sqrt(r * r - 1000.0 * 1000.0));
  const Region a{{ArcRecord{{0, 0}, {1000, -sagitta}, {2000, 0}}, Segment{{2000, 0}, {0, 0}}}};
  const BooleanResult u = unite({a}).value();
  REQUIRE(u.area > 0);
  const SnappedRegion s = snap_round(u, 1e-7).value();
  CHECK(s.flattened);
  check_snapped(s, u);
}

TEST_CASE("snap rounding: bad grid steps are errors", "[snap]") {
  const BooleanResult u = unite({Region{rectangle(0, 0, 1e6, 1)}}).value();
  for (const double g : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    const Result<SnappedRegion> s = snap_round(u, g);
    REQUIRE_FALSE(s);
    CHECK_THAT(s.error().message, Catch::Contains("the grid step must be positive and finite"));
  }
  const Result<SnappedRegion> fine = snap_round(u, 1e-12);
  REQUIRE_FALSE(fine);
  CHECK_THAT(fine.error().message, Catch::Contains("too fine for the point (1000000, "));
  const Result<SnappedRegion> arcs = snap_round(unite({Region{{CircleRecord{{0, 0}, 1e3}}}}).value(), 1e-9);
  REQUIRE_FALSE(arcs);
  CHECK_THAT(arcs.error().message, Catch::Contains("too fine for an arc of radius 1000"));
}
