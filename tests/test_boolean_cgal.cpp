// Boolean operations against CGAL's General_polygon_set_2 (circle-segment traits, exact kernel):
// the same operands, the area of every operation within 1e-9 (relative). CGAL wants each operand
// as simple closed curves, so the operands here are unions of convex polygons, convex polygons
// whose sides bulge outwards as arcs, and circles, overlapping one another; each also scaled and
// translated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <arcsweep/arrangement/boolean.hpp>

#include "boolean_shapes.hpp"
#include "cgal_oracle.hpp"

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

std::vector<Ring> mapped(const std::vector<Ring>& rings, double scale, double dx, double dy) {
  const auto f = [&](Point p) { return Point{p.x * scale + dx, p.y * scale + dy}; };
  std::vector<Ring> out;
  for (const Ring& k : rings) {
    Ring m;
    for (const CurveRecord& c : k) {
      if (const auto* s = std::get_if<Segment>(&c)) m.push_back(Segment{f(s->source), f(s->target)});
      else if (const auto* a = std::get_if<ArcRecord>(&c)) m.push_back(ArcRecord{f(a->source), f(a->mid), f(a->target)});
      else {
        const auto& ci = std::get<CircleRecord>(c);
        m.push_back(CircleRecord{f(ci.centre), ci.radius * scale});
      }
    }
    out.push_back(m);
  }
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
