#pragma once
// Input families for the arrangement's differential tests and benchmarks (deterministic per seed).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <arcsweep/kernel/point.hpp>

namespace families {

using arcsweep::ArcRecord;
using arcsweep::CircleRecord;
using arcsweep::CurveRecord;
using arcsweep::Point;
using arcsweep::Segment;
using Rng = std::mt19937_64;

inline double uniform(Rng& r, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(r); }
inline int integer(Rng& r, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(r); }

/// n long random segments in a box of the given size.
inline std::vector<CurveRecord> random_segments(int n, unsigned seed, double box = 1000) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) c.push_back(Segment{{uniform(r, 0, box), uniform(r, 0, box)}, {uniform(r, 0, box), uniform(r, 0, box)}});
  return c;
}

/// n short random segments (length about len) in a box: k is about n.
inline std::vector<CurveRecord> short_segments(int n, unsigned seed, double box, double len) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) {
    const Point a{uniform(r, 0, box), uniform(r, 0, box)};
    c.push_back(Segment{a, {a.x + uniform(r, -len, len), a.y + uniform(r, -len, len)}});
  }
  return c;
}

/// n segments between points of a g x g integer grid: overlaps, collinear chains, many curves
/// through one point, vertical and horizontal segments.
inline std::vector<CurveRecord> grid_segments(int n, unsigned seed, int g) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) {
    const Point a{double(integer(r, 0, g - 1)), double(integer(r, 0, g - 1))};
    Point b{double(integer(r, 0, g - 1)), double(integer(r, 0, g - 1))};
    if (i % 5 == 0) b.x = a.x;  // vertical
    if (i % 5 == 1) b.y = a.y;  // horizontal
    c.push_back(Segment{a, b});
  }
  return c;
}

/// A self-intersecting star polygon {n/k}.
inline std::vector<CurveRecord> star(int n, int k, double radius = 100) {
  std::vector<Point> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / n;
    p.push_back({radius * std::cos(t), radius * std::sin(t)});
  }
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) c.push_back(Segment{p[(i * k) % n], p[((i + 1) * k) % n]});
  return c;
}

/// n random three-point arcs in a box.
inline std::vector<CurveRecord> random_arcs(int n, unsigned seed, double box = 1000) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i)
    c.push_back(ArcRecord{{uniform(r, 0, box), uniform(r, 0, box)}, {uniform(r, 0, box), uniform(r, 0, box)},
                          {uniform(r, 0, box), uniform(r, 0, box)}});
  return c;
}

/// n circles with integer centres on a g x g grid and integer radii 1..rmax: tangencies and
/// coincident circles.
inline std::vector<CurveRecord> grid_circles(int n, unsigned seed, int g, int rmax) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i)
    c.push_back(CircleRecord{{double(integer(r, 0, g - 1)), double(integer(r, 0, g - 1))}, double(integer(r, 1, rmax))});
  return c;
}

/// m random points inside a size x size box placed at random in the big box (a polygon's corners).
inline std::vector<Point> random_ring(Rng& r, int m, double box, double size) {
  const Point o{uniform(r, 0, box), uniform(r, 0, box)};
  std::vector<Point> p;
  for (int k = 0; k < m; ++k) p.push_back({o.x + uniform(r, 0, size), o.y + uniform(r, 0, size)});
  return p;
}

/// n closed random polygons of m vertices each, each inside a small random box.
inline std::vector<CurveRecord> closed_polygons(int n, int m, unsigned seed, double box = 1000, double size = 30) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) {
    const std::vector<Point> p = random_ring(r, m, box, size);
    for (int k = 0; k < m; ++k) c.push_back(Segment{p[k], p[(k + 1) % m]});
  }
  return c;
}

/// n closed paths of segments and arcs (the arcs' mid points pushed off the chord): every
/// `arc_every`-th side an arc, from the first (2: alternating; 1: arcs only).
inline std::vector<CurveRecord> closed_arc_paths(int n, int m, unsigned seed, double box = 1000, double size = 40, int arc_every = 2) {
  Rng r(seed);
  std::vector<CurveRecord> c;
  for (int i = 0; i < n; ++i) {
    const std::vector<Point> p = random_ring(r, m, box, size);
    for (int k = 0; k < m; ++k) {
      const Point a = p[k], b = p[(k + 1) % m];
      if (k % arc_every == 0) {
        const double bulge = uniform(r, -0.6, 0.6);
        const Point mid{(a.x + b.x) / 2 - bulge * (b.y - a.y), (a.y + b.y) / 2 + bulge * (b.x - a.x)};
        c.push_back(ArcRecord{a, mid, b});
      } else {
        c.push_back(Segment{a, b});
      }
    }
  }
  return c;
}

/// Mixed long arcs and segments.
inline std::vector<CurveRecord> mixed(int n, unsigned seed, double box = 1000) {
  std::vector<CurveRecord> a = random_arcs(n / 2, seed, box), s = random_segments(n - n / 2, seed + 1000, box);
  a.insert(a.end(), s.begin(), s.end());
  return a;
}

// ---- exact transformations -------------------------------------------------------------------

template <class F>
std::vector<CurveRecord> map_points(const std::vector<CurveRecord>& in, F f) {
  std::vector<CurveRecord> out;
  for (const CurveRecord& r : in) {
    if (const auto* s = std::get_if<Segment>(&r)) out.push_back(Segment{f(s->source), f(s->target)});
    else if (const auto* a = std::get_if<ArcRecord>(&r)) out.push_back(ArcRecord{f(a->source), f(a->mid), f(a->target)});
    else {
      const auto& c = std::get<CircleRecord>(r);
      out.push_back(CircleRecord{f(c.centre), c.radius});
    }
  }
  return out;
}
/// 90-degree rotation (x, y) -> (-y, x): exact.
inline std::vector<CurveRecord> rotated(const std::vector<CurveRecord>& in) {
  return map_points(in, [](Point p) { return Point{-p.y, p.x}; });
}
/// Scaling by a power of two: exact (no overflow or underflow at these sizes).
inline std::vector<CurveRecord> scaled(const std::vector<CurveRecord>& in, int e) {
  std::vector<CurveRecord> out = map_points(in, [e](Point p) { return Point{std::ldexp(p.x, e), std::ldexp(p.y, e)}; });
  for (CurveRecord& r : out)
    if (auto* c = std::get_if<CircleRecord>(&r)) c->radius = std::ldexp(c->radius, e);
  return out;
}
/// Translation by (2^e, -2^e); exact for the integer-grid families (few significant bits).
inline std::vector<CurveRecord> translated(const std::vector<CurveRecord>& in, int e) {
  const double t = std::ldexp(1.0, e);
  return map_points(in, [t](Point p) { return Point{p.x + t, p.y - t}; });
}
/// Every curve reversed (and the order of the curves reversed). Circles stay counterclockwise.
inline std::vector<CurveRecord> reversed(const std::vector<CurveRecord>& in) {
  std::vector<CurveRecord> out;
  for (auto it = in.rbegin(); it != in.rend(); ++it) {
    if (const auto* s = std::get_if<Segment>(&*it)) out.push_back(Segment{s->target, s->source});
    else if (const auto* a = std::get_if<ArcRecord>(&*it)) out.push_back(ArcRecord{a->target, a->mid, a->source});
    else out.push_back(*it);
  }
  return out;
}
inline std::vector<CurveRecord> shuffled(std::vector<CurveRecord> in, unsigned seed) {
  Rng r(seed);
  std::shuffle(in.begin(), in.end(), r);
  return in;
}

}  // namespace families
