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

}  // namespace arcsweep
