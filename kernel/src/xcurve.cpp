#include <arcsweep/kernel/xcurve.hpp>

#include <cassert>

#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep {

XCurve XCurve::segment(Point a, Point b, RootPoint left, RootPoint right, bool directed_right) {
  XCurve c;
  // Whole (the ends are the line's points): no line stored; see line_.
  const bool whole = left.is_double() && right.is_double() && left.to_point() == a && right.to_point() == b;
  if (!whole) c.line_ = SharedLine::make(a, b);
  c.vertical_ = a.x == b.x;
  c.left_ = std::move(left);
  c.right_ = std::move(right);
  c.directed_right_ = directed_right;
  return c;
}

XCurve XCurve::arc(std::shared_ptr<const Circle> circle, bool upper, RootPoint left, RootPoint right,
                   bool directed_right) {
  XCurve c;
  c.circle_ = std::move(circle);
  c.upper_ = upper;
  c.left_ = std::move(left);
  c.right_ = std::move(right);
  c.directed_right_ = directed_right;
  return c;
}

XCurve XCurve::with_ends(RootPoint left, RootPoint right) const {
  shared_line();  // the new ends need not be the line's points
  XCurve c = *this;
  c.left_ = std::move(left);
  c.right_ = std::move(right);
  return c;
}

XCurve XCurve::reversed() const {
  XCurve c = *this;
  c.directed_right_ = !directed_right_;
  return c;
}

}  // namespace arcsweep
