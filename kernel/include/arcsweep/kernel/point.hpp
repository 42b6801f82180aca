#pragma once
// Input points and input curves. Coordinates are doubles whose exact binary values are the geometry:
// 0.1 means 0.1000000000000000055511151231257827..., never "about 0.1".
#include <variant>

namespace arcsweep {

struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Point& a, const Point& b) { return !(a == b); }
};

/// A line segment, oriented from source to target (`S x0 y0 x1 y1`).
struct Segment {
  Point source, target;
  bool is_degenerate() const { return source == target; }
};

/// A circular arc through three points, oriented source -> mid -> target (`A x0 y0 xm ym x1 y1`).
/// Counterclockwise exactly when the three points make a left turn. Three collinear points with
/// distinct ends stand for the segment source -> target.
struct ArcRecord {
  Point source, mid, target;
};

/// A full circle, counterclockwise, squared radius exactly radius*radius (`C cx cy r`).
struct CircleRecord {
  Point centre;
  double radius = 0;
};

/// One record of a `.curves` file, as written: not yet classified (see `classify()` in curve.hpp).
using CurveRecord = std::variant<Segment, ArcRecord, CircleRecord>;

/// Where a record starts and where it ends, for chaining records (a circle is closed: both are
/// its centre, which no chain meets).
inline Point record_start(const CurveRecord& r) {
  if (const auto* s = std::get_if<Segment>(&r)) return s->source;
  if (const auto* a = std::get_if<ArcRecord>(&r)) return a->source;
  return std::get<CircleRecord>(r).centre;
}
inline Point record_end(const CurveRecord& r) {
  if (const auto* s = std::get_if<Segment>(&r)) return s->target;
  if (const auto* a = std::get_if<ArcRecord>(&r)) return a->target;
  return std::get<CircleRecord>(r).centre;
}

}  // namespace arcsweep
