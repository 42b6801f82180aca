// Independent checker (see measure.hpp). Deliberately written without the certifier's geometry:
// long double, angles instead of half-planes, sampling instead of polynomial bounds.
#include <arcsweep/approx/measure.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace arcsweep::approx {

namespace {

using LD = long double;
constexpr LD kTwoPi = 6.283185307179586476925286766559L;

LD dist(LD ax, LD ay, LD bx, LD by) { return std::hypot(ax - bx, ay - by); }

LD segment_distance(Point a, Point b, Point q) {
  const LD dx = LD(b.x) - a.x, dy = LD(b.y) - a.y, l2 = dx * dx + dy * dy;
  if (l2 == 0) return dist(a.x, a.y, q.x, q.y);
  LD t = ((LD(q.x) - a.x) * dx + (LD(q.y) - a.y) * dy) / l2;
  t = std::clamp<LD>(t, 0, 1);
  return dist(a.x + t * dx, a.y + t * dy, q.x, q.y);
}

/// Angle of v measured from `from`, counterclockwise, in [0, 2 pi).
LD ccw_angle(LD fx, LD fy, LD vx, LD vy) {
  LD a = std::atan2(fx * vy - fy * vx, fx * vx + fy * vy);
  if (a < 0) a += kTwoPi;
  return a;
}

LD arc_distance(const ArcRecord& r, Point q) {
  const LD ax = r.source.x, ay = r.source.y, mx = r.mid.x, my = r.mid.y, bx = r.target.x, by = r.target.y;
  const LD d = 2 * ((mx - ax) * (by - ay) - (my - ay) * (bx - ax));
  if (d == 0) {  // collinear: the segment source -> target (or a point)
    return segment_distance(r.source, r.target, q);
  }
  const LD B2 = (mx - ax) * (mx - ax) + (my - ay) * (my - ay), C2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
  const LD ux = ((by - ay) * B2 - (my - ay) * C2) / d, uy = ((mx - ax) * C2 - (bx - ax) * B2) / d;
  const LD cx = ax + ux, cy = ay + uy, rad = std::hypot(ux, uy);
  // Sweep from source through mid to target, counterclockwise if d > 0; measure angles in the
  // direction of travel.
  const LD s = d > 0 ? 1 : -1;
  auto ang = [&](LD px, LD py) { return ccw_angle(ax - cx, s * (ay - cy), px - cx, s * (py - cy)); };
  const LD sweep = ang(bx, by);
  const LD aq = ang(q.x, q.y);
  const LD dq = dist(cx, cy, q.x, q.y);
  if (aq <= sweep && dq > 0) return std::abs(dq - rad);
  return std::min(dist(ax, ay, q.x, q.y), dist(bx, by, q.x, q.y));
}

}  // namespace

double record_distance(const CurveRecord& r, Point q) {
  if (const auto* s = std::get_if<Segment>(&r)) return double(segment_distance(s->source, s->target, q));
  if (const auto* a = std::get_if<ArcRecord>(&r)) return double(arc_distance(*a, q));
  const auto& c = std::get<CircleRecord>(r);
  return double(std::abs(dist(c.centre.x, c.centre.y, q.x, q.y) - LD(c.radius)));
}

Point curve_point(const PathCurve& p, double s) {
  if (s <= 0) return p.from;
  if (s >= 1 && p.kind != CurveKind::Circle) return p.to;
  switch (p.kind) {
    case CurveKind::Line:
      return Point{double(p.from.x + LD(s) * (LD(p.to.x) - p.from.x)), double(p.from.y + LD(s) * (LD(p.to.y) - p.from.y))};
    case CurveKind::Quadratic:
    case CurveKind::Cubic: {
      const LD t = s, u = 1 - t;
      const auto& c = p.cubic.p;
      const LD w0 = u * u * u, w1 = 3 * u * u * t, w2 = 3 * u * t * t, w3 = t * t * t;
      return Point{double(w0 * c[0].x + w1 * c[1].x + w2 * c[2].x + w3 * c[3].x),
                   double(w0 * c[0].y + w1 * c[1].y + w2 * c[2].y + w3 * c[3].y)};
    }
    case CurveKind::CircularArc:
    case CurveKind::EllipticalArc: {
      const LD th = LD(p.theta0) + LD(s) * p.dtheta, c = std::cos(th), sn = std::sin(th);
      const auto& m = p.ellipse;
      return Point{double(p.centre.x + m.a * c + m.c * sn), double(p.centre.y + m.b * c + m.d * sn)};
    }
    case CurveKind::Circle: {
      const LD th = kTwoPi * s;
      return Point{double(p.centre.x + p.radius * std::cos(th)), double(p.centre.y + p.radius * std::sin(th))};
    }
  }
  return p.from;
}

double measure_hausdorff(const PathCurve& curve, const std::vector<CurveRecord>& records, int samples) {
  if (records.empty()) return curve.from == curve.to && curve.kind != CurveKind::Circle ? 0 : std::numeric_limits<double>::infinity();
  // A line curve approximated by one segment (every segment of a polyline under --lines or biarcs):
  // the distance from a point moving along one segment to the other segment is convex, so each
  // direction's supremum is at an end: the Hausdorff distance is the largest of the four
  // end-to-segment distances, in closed form, without sampling.
  if (curve.kind == CurveKind::Line && records.size() == 1) {
    if (const auto* seg = std::get_if<Segment>(&records[0])) {
      const LD d = std::max(std::max(segment_distance(seg->source, seg->target, curve.from),
                                     segment_distance(seg->source, seg->target, curve.to)),
                            std::max(segment_distance(curve.from, curve.to, seg->source),
                                     segment_distance(curve.from, curve.to, seg->target)));
      return double(d);
    }
  }
  samples = std::max(samples, 16);
  double worst = 0;
  // curve -> records
  for (int i = 0; i <= samples; ++i) {
    const Point q = curve_point(curve, double(i) / samples);
    double d = std::numeric_limits<double>::infinity();
    for (const auto& r : records) d = std::min(d, record_distance(r, q));
    worst = std::max(worst, d);
  }
  // records -> curve: nearest-point search on the curve
  const int grid = std::max(64, samples / 2);
  std::vector<Point> g(static_cast<std::size_t>(grid) + 1);
  for (int i = 0; i <= grid; ++i) g[static_cast<std::size_t>(i)] = curve_point(curve, double(i) / grid);
  auto nearest = [&](Point q) {
    // Every local minimum of the grid distance is refined (a curve may pass the same place twice,
    // e.g. a loop whose ends coincide, so the first minimum need not be the right one).
    std::vector<LD> gd(g.size());
    LD bd = std::numeric_limits<LD>::infinity();
    for (std::size_t i = 0; i < g.size(); ++i) bd = std::min(bd, gd[i] = dist(g[i].x, g[i].y, q.x, q.y));
    // golden section on [best-1, best+1] / grid (the distance is unimodal there for a fine grid)
    const LD phi = 0.6180339887498948482L;
    auto f = [&](LD s) {
      const Point p = curve_point(curve, double(s));
      return dist(p.x, p.y, q.x, q.y);
    };
    auto golden = [&](int at) {
      LD lo = std::max(0, at - 1) / LD(grid), hi = std::min(grid, at + 1) / LD(grid);
      LD x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo), f1 = f(x1), f2 = f(x2);
      for (int it = 0; it < 60; ++it) {
        if (f1 < f2) {
          hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = f(x1);
        } else {
          lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = f(x2);
        }
      }
      return std::min(f1, f2);
    };
    LD d = bd;
    for (int i = 0; i <= grid; ++i) {
      const std::size_t k = std::size_t(i);
      const bool left = i == 0 || gd[k] <= gd[k - 1], right = i == grid || gd[k] <= gd[k + 1];
      if (left && right) d = std::min(d, golden(i));
    }
    return double(d);
  };
  const int per = std::max(16, samples / 8);
  for (const auto& r : records) {
    for (int i = 0; i <= per; ++i) {
      const double s = double(i) / per;
      Point q;
      if (const auto* seg = std::get_if<Segment>(&r)) {
        q = Point{double(seg->source.x + LD(s) * (LD(seg->target.x) - seg->source.x)),
                  double(seg->source.y + LD(s) * (LD(seg->target.y) - seg->source.y))};
      } else if (const auto* a = std::get_if<ArcRecord>(&r)) {
        const LD ax = a->source.x, ay = a->source.y, mx = a->mid.x, my = a->mid.y, bx = a->target.x, by = a->target.y;
        const LD d = 2 * ((mx - ax) * (by - ay) - (my - ay) * (bx - ax));
        if (d == 0) {
          q = Point{double(ax + LD(s) * (bx - ax)), double(ay + LD(s) * (by - ay))};
        } else {
          const LD B2 = (mx - ax) * (mx - ax) + (my - ay) * (my - ay), C2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
          const LD ux = ((by - ay) * B2 - (my - ay) * C2) / d, uy = ((mx - ax) * C2 - (bx - ax) * B2) / d;
          const LD cx = ax + ux, cy = ay + uy, rad = std::hypot(ux, uy), sg = d > 0 ? 1 : -1;
          const LD sweep = ccw_angle(ax - cx, sg * (ay - cy), bx - cx, sg * (by - cy));
          const LD a0 = std::atan2(ay - cy, ax - cx), th = a0 + sg * LD(s) * sweep;
          q = Point{double(cx + rad * std::cos(th)), double(cy + rad * std::sin(th))};
        }
      } else {
        const auto& c = std::get<CircleRecord>(r);
        const LD th = kTwoPi * s;
        q = Point{double(c.centre.x + c.radius * std::cos(th)), double(c.centre.y + c.radius * std::sin(th))};
      }
      worst = std::max(worst, nearest(q));
    }
  }
  return worst;
}

}  // namespace arcsweep::approx
