#pragma once
// Areas rounded from their exact values (docs/arrangement.md, "Areas").
//
// The exact area of a region is a sum over its boundary, traversed with the region on the left, of
// shoelace terms (u x v) / 2 of exact ends u, v (rational or one-root points; a trapezoid's corner
// on an arc may be a nested radical) and, for arcs, circular segments r^2 (theta - sin theta) / 2.
// certified_area() evaluates that sum in stages, each certified, until one proves which double the
// exact value rounds to:
// 1. double words with error bounds (kernel/double_word.hpp): each point from its construction's
//    formula on doubles, about 106 bits; decides almost every region, with no allocation;
// 2. mixed: where a few sides' bounds are wide (nearly tangent crossings), those sides exactly in
//    MPFR and the others' double-word sum as an interval beside them;
// 3. interval arithmetic (MPFR, outward rounding) at rising precision (Ziv's strategy), first from
//    the points' certified enclosures, then from their exact values, until both ends of the
//    interval round to the same double.
// The result is the exact value rounded to nearest. Where the precision cap cannot decide (an
// exact value on a rounding boundary that the terms reach only in the limit) the result is a
// double next to it (faithful). Beyond DBL_MAX the result is +-infinity; below the smallest
// normal double, the nearest subnormal or zero.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/double_word.hpp>

namespace arcsweep::detail {

/// One end of a boundary side: an exact point, or the point of a curve (a line through two
/// doubles, or the upper or lower half of a circle) at the x of an exact point (a trapezoid's
/// corner on its wall).
struct AreaEnd {
  const RootPoint* point = nullptr;
  const Arrangement::Support* on = nullptr;  ///< null: `point` itself; else the curve at point's x
  std::uint32_t vertex = kNoVertex;          ///< the arrangement's vertex `point` is, if known
  static constexpr std::uint32_t kNoVertex = kNoIndex;
};

/// A side from u to v with the region on its left: a segment (circle == nullptr) or an arc of
/// circle, counterclockwise or not.
struct AreaSide {
  AreaEnd u, v;
  const Circle* circle = nullptr;
  bool ccw = false;
  /// For certified_areas: the side's weight (+1, -1 or 0) in each of the sums; certified_area
  /// reads weight[0] only.
  signed char weight[4] = {1, 0, 0, 0};
};

/// The double-word coordinates of an arrangement's vertices about one origin, each computed on its
/// first use: a cache for one computation over many sides that share vertices (one thread).
class VertexWords {
 public:
  /// About the middle of the vertices' bounding box (any double point would be exact; one near
  /// the vertices keeps the terms small).
  explicit VertexWords(const Arrangement& a);
  Point origin() const { return origin_; }
  /// The coordinates of end e's point minus origin(); false when it has no double-word form.
  /// pre: e.vertex is a vertex of the arrangement.
  bool get(const AreaEnd& e, dw::Num* x, dw::Num* y);

 private:
  struct Entry {
    dw::Num x, y;
    signed char state;  // 0 not yet computed, 1 computed, -1 no double-word form
  };
  struct Free {
    void operator()(Entry* e) const { std::free(e); }
  };
  Point origin_;
  // Zeroed by calloc (state 0), not by a loop: pages of entries never read are never touched.
  std::unique_ptr<Entry[], Free> entries_;
};

using AreaSideSink = std::function<void(const AreaSide&)>;
/// Calls its argument once per side of the region (it is called once per precision tried).
using AreaSides = std::function<void(const AreaSideSink&)>;

/// The region's area rounded to the nearest double (see the top of this file). With `words`, the
/// double-word stage first reads vertices from it (ends with a vertex), then, where that does not
/// decide, evaluates the region about an origin of its own.
double certified_area(const AreaSides& sides, VertexWords* words = nullptr);
/// n <= 4 such sums at once, side k counted weight[k] times in sum k (one pass evaluates each
/// side's exact ends once for all of them), into out[0 .. n).
void certified_areas(const AreaSides& sides, int n, double* out, VertexWords* words = nullptr);

/// The areas of several cycles, each over its own sides (sides(i, sink) gives cycle i's), and of
/// groups of them (cycle i in group_of[i] < groups; the exact sum of the group's cycles rounded
/// once), each cycle's sides evaluated once for both where double words decide: a group's double
/// words are the sum of its cycles' (each certified). A cycle or group they do not decide goes
/// through all of certified_area. cycle_out gets `cycles` areas, group_out `groups`.
void certified_cycle_areas(std::size_t cycles, const std::function<void(std::size_t, const AreaSideSink&)>& sides,
                           const std::vector<std::uint32_t>& group_of, std::size_t groups, VertexWords* words,
                           double* cycle_out, double* group_out);

/// Which stages decide the sums (for tests, which compare them): all of them (the double-word stage
/// first), or the MPFR stages only. Per thread.
enum class AreaStages { All, MultiplePrecisionOnly };
void set_area_stages(AreaStages stages);
/// Sums decided on this thread so far: by the double-word stage, by the mixed stage (a few sides
/// exactly, the rest in double words) and by the MPFR stages.
struct AreaStageCounts {
  long double_word = 0, mixed = 0, multiple_precision = 0;
};
AreaStageCounts area_stage_counts();

/// Half-edge h as a side (the face on its left), from its origin to its target.
AreaSide halfedge_side(const Arrangement& a, HalfedgeId h);
/// The sides of one cycle of half-edges (the face on their left).
void cycle_sides(const Arrangement& a, HalfedgeId start, const AreaSideSink& sink);

}  // namespace arcsweep::detail
