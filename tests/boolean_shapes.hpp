#pragma once
// Simple closed shapes for boolean operations against peers that want simple rings (CGAL's
// General_polygon_set_2): convex polygons, convex polygons with arc sides, circles. For the tests
// (tests/test_boolean_cgal.cpp) and the benchmark (bench/bench_boolean.cpp).
#include <algorithm>
#include <cmath>
#include <random>
#include <variant>
#include <vector>

#include <arcsweep/kernel/point.hpp>

namespace shapes {

using namespace arcsweep;

using Ring = std::vector<CurveRecord>;

// A convex polygon of k corners on a circle (angular gaps of 40 to 120 degrees), counterclockwise
// or not; with `bulge`, every side an arc whose middle is pushed outwards by bulge times the side
// (at most 0.05: each arc leaves its corners within 12 degrees of the side, less than the turn
// there, so the ring stays simple).
inline Ring convex_ring(std::mt19937_64& rng, double cx, double cy, double r, double bulge, bool ccw) {
  std::uniform_real_distribution<double> gap(40, 120);
  std::vector<double> angle{0};
  while (true) {
    const double next = angle.back() + gap(rng);
    if (next > 360 - 40) break;
    angle.push_back(next);
  }
  std::vector<Point> p;
  for (double a : angle) p.push_back({cx + r * std::cos(a * M_PI / 180), cy + r * std::sin(a * M_PI / 180)});
  if (!ccw) std::reverse(p.begin(), p.end());
  Ring ring;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point a = p[i], b = p[(i + 1) % p.size()];
    if (bulge == 0) {
      ring.push_back(Segment{a, b});
      continue;
    }
    // Outwards: to the right of a -> b for a counterclockwise ring, to the left otherwise.
    const double s = ccw ? bulge : -bulge;
    ring.push_back(ArcRecord{a, {(a.x + b.x) / 2 + s * (b.y - a.y), (a.y + b.y) / 2 - s * (b.x - a.x)}, b});
  }
  return ring;
}

/// The rectangle [x0, x1] x [y0, y1], counterclockwise.
inline std::vector<CurveRecord> rectangle(double x0, double y0, double x1, double y1) {
  const Point p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  std::vector<CurveRecord> c;
  for (int i = 0; i < 4; ++i) c.push_back(Segment{p[i], p[(i + 1) % 4]});
  return c;
}

/// A counterclockwise shape about (cx, cy) of radius r, at random a convex polygon, a convex polygon
/// with arc sides or a circle.
inline Ring random_shape(std::mt19937_64& rng, double cx, double cy, double r) {
  std::uniform_real_distribution<double> bulge(0.01, 0.05);
  switch (rng() % 3) {
    case 0: return convex_ring(rng, cx, cy, r, 0, true);
    case 1: return convex_ring(rng, cx, cy, r, bulge(rng), true);
    default: return {CircleRecord{{cx, cy}, r}};
  }
}

/// `shapes` shapes of radius 15 to 45, counterclockwise, centred at random in a box of side `box`.
inline std::vector<Ring> random_operand(std::mt19937_64& rng, int shapes, double box = 100) {
  std::uniform_real_distribution<double> at(0, box), size(15, 45);
  std::vector<Ring> rings;
  for (int i = 0; i < shapes; ++i) {
    const double cx = at(rng), cy = at(rng), r = size(rng);
    rings.push_back(random_shape(rng, cx, cy, r));
  }
  return rings;
}

/// The rings' records in one list (one region of them all).
inline std::vector<CurveRecord> joined(const std::vector<Ring>& rings) {
  std::vector<CurveRecord> out;
  for (const Ring& r : rings) out.insert(out.end(), r.begin(), r.end());
  return out;
}

/// A valid polygon set: k x k shapes (a third each convex polygons, arc polygons, circles) on a
/// grid of step `step` from `origin`, each moved by up to a twentieth of a step and of radius 0.3
/// to 0.42 steps, so that no two meet.
inline std::vector<Ring> grid_operand(std::mt19937_64& rng, int k, double step, Point origin) {
  std::uniform_real_distribution<double> jitter(-0.05 * step, 0.05 * step), size(0.3 * step, 0.42 * step);
  std::vector<Ring> rings;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double cx = origin.x + i * step + jitter(rng), cy = origin.y + j * step + jitter(rng), r = size(rng);
      rings.push_back(random_shape(rng, cx, cy, r));
    }
  return rings;
}

/// A polygon map's records cut into rings: runs of segments that come back to their first point
/// (the form of data/us-counties.curves; a polygon that comes back to its first point midway makes
/// two). Empty when a record is not a segment.
inline std::vector<std::vector<Segment>> segment_rings(const std::vector<CurveRecord>& records) {
  std::vector<std::vector<Segment>> rings;
  for (std::size_t i = 0; i < records.size();) {
    std::vector<Segment> ring;
    while (i < records.size()) {
      const auto* s = std::get_if<Segment>(&records[i++]);
      if (!s) return {};
      ring.push_back(*s);
      if (s->target == ring.front().source) break;
    }
    rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace shapes
