#pragma once
// XCurve: an x-monotone piece of an input curve, the unit the sweep works on.
//
//  * a segment piece lies on the line through two double points (the input segment's endpoints,
//    stored left-to-right in xy order); vertical segments are x-monotone by the xy order
//    (their lower end is their left end);
//  * an arc piece lies on the upper or the lower half of a circle (closed halves: the leftmost and
//    rightmost points of the circle belong to both).
// Every piece has a left and a right end (xy order, left < right) and remembers whether the input
// curve runs from left to right along it (needed for winding numbers).
#include <cstdint>
#include <memory>
#include <utility>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>

namespace arcsweep {

/// The line of an input segment, shared by its pieces and by the lazy crossing points computed
/// from it, so that a crossing's recipe holds two pointers instead of four points. Reference-
/// counted without synchronisation, like RootPoint's exact part: keep it and its copies on one
/// thread.
class SharedLine {
 public:
  SharedLine() = default;
  /// pre: a < b in xy order.
  static SharedLine make(Point a, Point b) {
    SharedLine l;
    l.p_ = new Data{a, b, 1};
    return l;
  }
  SharedLine(const SharedLine& o) : p_(o.p_) {
    if (p_) ++p_->refs;
  }
  SharedLine(SharedLine&& o) noexcept : p_(o.p_) { o.p_ = nullptr; }
  SharedLine& operator=(SharedLine o) noexcept {
    std::swap(p_, o.p_);
    return *this;
  }
  ~SharedLine() {
    if (p_ && --p_->refs == 0) delete p_;
  }
  explicit operator bool() const { return p_ != nullptr; }
  Point a() const { return p_->a; }
  Point b() const { return p_->b; }

 private:
  struct Data {
    Point a, b;
    std::uint32_t refs;
    // One per piece that crosses something: from the small-block lists, like the points' recipes.
    static void* operator new(std::size_t bytes) { return detail::small_block_allocate(bytes); }
    static void operator delete(void* p, std::size_t bytes) noexcept { detail::small_block_free(p, bytes); }
  };
  Data* p_ = nullptr;
};

class XCurve {
 public:
  /// A placeholder (a degenerate segment at the origin); assign a real piece before use.
  XCurve() = default;

  /// A segment piece on the line through a and b (a < b in xy order), from left to right.
  /// pre: left and right lie on that line, left < right.
  static XCurve segment(Point a, Point b, RootPoint left, RootPoint right, bool directed_right);
  /// The whole segment a -> b as one piece (the same as segment(a, b, a, b, directed_right), made
  /// without the copies: one per input segment). pre: a < b in xy order.
  static XCurve whole_segment(Point a, Point b, bool directed_right) { return XCurve(a, b, directed_right); }
  /// An arc piece on the upper (y >= cy) or lower half of circle. pre: the ends lie on that half.
  static XCurve arc(std::shared_ptr<const Circle> circle, bool upper, RootPoint left, RootPoint right,
                    bool directed_right);

  bool is_segment() const { return !circle_; }
  bool is_arc() const { return static_cast<bool>(circle_); }
  /// A segment with left.x == right.x (only segments can be vertical).
  bool is_vertical() const { return vertical_; }

  const RootPoint& left() const { return left_; }
  const RootPoint& right() const { return right_; }
  const RootPoint& source() const { return directed_right_ ? left_ : right_; }
  const RootPoint& target() const { return directed_right_ ? right_ : left_; }
  bool directed_right() const { return directed_right_; }

  /// Supporting line (segments): two double points, line_a < line_b in xy order.
  Point line_a() const { return line_ ? line_.a() : left_.to_point(); }
  Point line_b() const { return line_ ? line_.b() : right_.to_point(); }
  struct LinePoints {
    Point a, b;
  };
  /// Both at once (one look at where they are kept; see line_).
  LinePoints line_points() const {
    if (line_) return {line_.a(), line_.b()};
    return {left_.to_point(), right_.to_point()};
  }
  /// The line as a shared object, for segments (empty for arcs): made on first use, then shared by
  /// the copies of this piece made afterwards (so only pieces that cross something allocate one).
  /// Like the points, not synchronised: keep a piece and its copies on one thread.
  const SharedLine& shared_line() const {
    if (!line_ && !circle_) line_ = SharedLine::make(left_.to_point(), right_.to_point());
    return line_;
  }
  /// Supporting circle (arcs).
  const Circle& circle() const { return *circle_; }
  const std::shared_ptr<const Circle>& circle_ptr() const { return circle_; }
  /// Arcs: lies on the upper half (y >= cy) of its circle; false for the lower half.
  bool is_upper() const { return upper_; }

  /// The same piece with its ends replaced (for splitting). pre: the new ends lie on the piece.
  XCurve with_ends(RootPoint left, RootPoint right) const;
  /// Moves the left end to `left`, a point of the curve before its right end (a split in place).
  void set_left(RootPoint left) {
    shared_line();  // a segment's ends stop being its line's points
    left_ = std::move(left);
  }
  /// The same piece, direction flipped.
  XCurve reversed() const;

 private:
  XCurve(Point a, Point b, bool directed_right)
      : left_(a), right_(b), vertical_(a.x == b.x), directed_right_(directed_right) {}
  RootPoint left_, right_;
  // A segment's line: its two points are the ends themselves (double points) as long as the piece
  // is whole, as the input's pieces are; a piece with other ends (split, or made with them) holds
  // them in line_. So a whole piece stores no point twice (pieces are most of an arrangement's
  // memory while it is swept), and only pieces that were split or crossed allocate a line.
  mutable SharedLine line_;  // see shared_line()
  std::shared_ptr<const Circle> circle_;
  bool upper_ = false;
  bool vertical_ = false;
  bool directed_right_ = true;
};

}  // namespace arcsweep
