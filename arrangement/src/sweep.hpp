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
//  * zero-length segments and degenerate arcs never reach the sweep: make_pieces() counts them.
#include <cstdint>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/huge_pages.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/progress.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

/// A view of the input curves along an edge (valid during the visitor call).
struct CurveRefs {
  const CurveRef* first = nullptr;
  std::size_t count = 0;
  const CurveRef* begin() const { return first; }
  const CurveRef* end() const { return first + count; }
  std::size_t size() const { return count; }
};

/// An x-monotone piece of input curve `curve`.
struct Piece {
  Piece() = default;
  Piece(XCurve c, std::uint32_t in) : curve(std::move(c)), input(in) {}
  /// The piece of a (non-degenerate) segment record, made in place (no copy of the curve).
  Piece(const Segment& s, std::uint32_t in);
  XCurve curve;
  std::uint32_t input = 0;
};

/// The x-monotone pieces of the input, and what was skipped.
struct Pieces {
  BigVector<Piece> pieces;
  std::uint32_t curves = 0;    ///< input records that became pieces
  std::uint32_t skipped = 0;   ///< degenerate records (zero-length segments, ...), counted, not lost
  std::vector<std::uint32_t> skipped_records;  ///< their indices in the input
};
/// `meter`, when given, is updated with the records done (out of records.size()); not finished.
Pieces make_pieces(const std::vector<CurveRecord>& records, ProgressMeter* meter = nullptr);
/// The same into `out` (its arrays' capacity reused: for many small calls).
void make_pieces(const std::vector<CurveRecord>& records, Pieces& out, ProgressMeter* meter = nullptr);

/// What the sweep reports. Vertices arrive in xy order; every edge is reported once, when its right
/// end is reached, with its rank among the edges leaving its left vertex to the right and among
/// those arriving at its right vertex from the left (both counted bottom to top).
class SweepVisitor {
 public:
  virtual ~SweepVisitor() = default;
  /// A vertex at p with n_left edges arriving from the left and n_right leaving to the right.
  virtual void vertex(std::uint32_t v, const RootPoint& p, std::uint32_t n_left, std::uint32_t n_right) = 0;
  /// `piece` is the index of the input piece whose support (line or circle half) the edge lies on.
  virtual void edge(std::uint32_t e, std::uint32_t left_vertex, std::uint32_t left_rank, std::uint32_t right_vertex,
                    std::uint32_t right_rank, std::uint32_t piece, CurveRefs curves) = 0;
  /// For a vertex with no edges to its left: the edge right below it (reported once that edge is
  /// known), or nothing when nothing lies below (the unbounded face).
  virtual void below(std::uint32_t v, std::uint32_t e) = 0;

  /// Visitors that follow the status line itself (the decomposition done during the sweep, without
  /// a DCEL) return true; the sweep then numbers the edges a second way, in the order it opens
  /// them (when it leaves their left vertex), and calls strands() right after each vertex().
  virtual bool wants_strands() const { return false; }
  /// A visitor that reads the edges through strands() only may return false here: edge() and
  /// below() are then not called (and the sweep keeps no list of the vertices waiting for the edge
  /// below them).
  virtual bool wants_edges() const { return true; }
  /// An edge as it leaves vertex v: its number in opening order, the sum over its input curves of
  /// +1 (running left to right) or -1, and the input piece whose support it lies on.
  struct Opened {
    std::uint32_t edge;
    int crossing;
    std::uint32_t piece;
  };
  /// At vertex v: the edges arriving from the left (their opening numbers) and those leaving to the
  /// right, each bottom to top, and the edge right below v (opening number; kNoEdge when nothing
  /// lies below, or when edges arrive from the left).
  static constexpr std::uint32_t kNoEdge = 0xffffffffu;
  virtual void strands(std::uint32_t /*v*/, const std::uint32_t* /*left*/, std::size_t /*n_left*/,
                       const Opened* /*right*/, std::size_t /*n_right*/, std::uint32_t /*below*/) {}
};


/// Runs the sweep over the pieces. Deterministic: the output depends only on the input. Reports
/// the stage "sweep" to `progress` (when set): the pieces' ends passed, out of twice their count.
SweepStats sweep(const BigVector<Piece>& pieces, SweepVisitor& visitor, const ProgressFn& progress = ProgressFn());

/// Reorders pieces into the xy order of their left ends (ties keep their order), the order in
/// which the sweep takes them in: it then reads them front to back instead of one cache miss per
/// piece on large inputs. Optional (sweep() takes pieces in any order); a visitor's piece
/// indices are indices into the reordered array.
void sort_pieces(BigVector<Piece>& pieces);

}  // namespace arcsweep
