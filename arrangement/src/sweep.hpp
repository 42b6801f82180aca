#pragma once
// Internal (not installed): the engine behind build_arrangement, decompose and triangulate.
//
// The Bentley-Ottmann sweep over x-monotone segments and circular arcs (de Berg et al., ch. 2),
// purely combinatorial: every geometric question goes to the exact kernel predicates.
//
// Events are the curve ends and the intersection points, in xy-lexicographic order; that order is
// the sweep line rotated by an infinitesimal angle (symbolic perturbation), under which vertical
// segments are ordinary curves. The status line is the vector of active curves from bottom to top,
// ordered by compare_y_at_x and, at a common point, by compare_y_right_of.
//
// Degenerate cases handled, exactly:
//  * shared endpoints, and any number of curves through one point (one event, one vertex);
//  * an endpoint in the interior of another curve (found by locating the event in the status line;
//    the other curve is split there);
//  * overlapping segments and coincident arcs: curves that coincide to the right of a point travel
//    as one bundle (one edge) that remembers every input curve on it and its direction; the bundle
//    ends where the shortest member ends and the others go on;
//  * tangent arcs and arc-segment tangency: the tangency point is a vertex; the order of the
//    curves on each side comes from curvature;
//  * vertical segments (steepest curves under the perturbation) and arcs with vertical tangents at
//    the leftmost and rightmost points of their circles;
//  * full circles (two x-monotone halves) and duplicate curves (one bundle);
//  * zero-length segments and degenerate arcs never reach the sweep: make_subcurves() counts them.
//
// The sweep's parts (sweep.cpp): the EventQueue (the subcurves' ends in two sorted lists and the
// pending intersections), the StatusLine (the strands the sweep line crosses, bottom to top), the
// Strands (their records), and Sweep::process_event, which takes one event point through its steps.
#include <cstdint>
#include <memory>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/huge_pages.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/progress.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

/// A view of an array owned by the sweep (valid during the visitor call).
template <class T>
struct Span {
  const T* first = nullptr;
  std::size_t count = 0;
  const T* begin() const { return first; }
  const T* end() const { return first + count; }
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  const T& operator[](std::size_t i) const { return first[i]; }
  const T& front() const { return first[0]; }
  const T& back() const { return first[count - 1]; }
};
/// The input curves along an edge.
using CurveRefs = Span<CurveRef>;

/// An x-monotone piece of input curve `input` (a segment, an arc within one half of its circle):
/// what the sweep takes in.
struct Subcurve {
  Subcurve() = default;
  Subcurve(XCurve c, std::uint32_t in) : curve(std::move(c)), input(in) {}
  /// The subcurve of a (non-degenerate) segment record, made in place (no copy of the curve).
  Subcurve(const Segment& s, std::uint32_t in);
  XCurve curve;
  std::uint32_t input = 0;
  /// Subcurves of one group (> 0) are known to meet only at their ends, which are among their
  /// ends (the edges of one arrangement): the sweep does not intersect them with each other.
  /// 0: no group.
  std::uint32_t group = 0;
};

/// The x-monotone subcurves of the input, and what was skipped.
struct Subcurves {
  BigVector<Subcurve> subcurves;
  std::uint32_t curves = 0;    ///< input records that became subcurves
  std::uint32_t skipped = 0;   ///< degenerate records (zero-length segments, ...), counted, not lost
  std::vector<std::uint32_t> skipped_records;  ///< their indices in the input
};
/// The arrangement of subcurves made by hand (for instance the edges of other arrangements, with
/// their exact ends): what build_arrangement does once it has made its subcurves. A subcurve's
/// `input` is the curve it reports along its edges (CurveRef::curve); `curves` is taken as the
/// number of input curves.
Result<Arrangement> build_arrangement_from(Subcurves&& input, const ArrangementOptions& options = {});
/// `meter`, when given, is updated with the records done (out of records.size()); not finished.
Subcurves make_subcurves(const std::vector<CurveRecord>& records, ProgressMeter* meter = nullptr);
/// The same into `out` (its arrays' capacity reused: for many small calls).
void make_subcurves(const std::vector<CurveRecord>& records, Subcurves& out, ProgressMeter* meter = nullptr);

/// An edge as the sweep reports it. Edges are numbered once, in the order the sweep opens them
/// (leaves their left vertex); an edge appears in the `leaving` list of its left vertex's event and
/// in the `arriving` list of its right vertex's.
struct SweepEdge {
  EdgeId id;                  ///< opening order
  VertexId left;              ///< its left vertex
  std::uint32_t left_rank;    ///< its place among the edges leaving `left`, from the bottom
  std::uint32_t support;      ///< the subcurve (index into the sweep's input) whose line or circle half it lies on
  CurveRefs curves;           ///< the input curves along it, with their directions
};

/// One event point of the sweep, reported once everything at it is known.
struct SweepEvent {
  VertexId vertex;                ///< vertices are numbered in xy order
  const RootPoint& point;
  Span<SweepEdge> arriving;       ///< edges ending here (from the left), bottom to top: their right rank is their index
  Span<SweepEdge> leaving;        ///< edges starting here (to the right), bottom to top: left == vertex, left_rank = index
  EdgeId below;                   ///< when nothing arrives: the edge right below the vertex; invalid when nothing lies below
};

/// What follows the sweep: one call per event point, in xy order.
class SweepVisitor {
 public:
  virtual ~SweepVisitor() = default;
  virtual void event(const SweepEvent& e) = 0;
};

/// One support per subcurve, in their order, appended to `supports` (edges name them by the
/// sweep's SweepEdge::support); with `circles`, the circles' owners, one per circle, sorted by
/// address.
void make_supports(const BigVector<Subcurve>& subcurves, BigVector<Arrangement::Support>& supports,
                   std::vector<std::shared_ptr<const Circle>>* circles);

/// Runs the sweep over the subcurves. Deterministic: the output depends only on the input. Reports
/// the stage "sweep" to `progress` (when set): the subcurves' ends passed, out of twice their count.
SweepStats sweep(const BigVector<Subcurve>& subcurves, SweepVisitor& visitor, const ProgressFn& progress = ProgressFn());

/// Reorders subcurves into the xy order of their left ends (ties keep their order), the order in
/// which the sweep takes them in: it then reads them front to back instead of one cache miss per
/// subcurve on large inputs. Optional (sweep() takes them in any order); a visitor's support
/// indices are indices into the reordered array.
void sort_subcurves(BigVector<Subcurve>& subcurves);

}  // namespace arcsweep
