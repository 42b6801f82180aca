#pragma once
// The arrangement of segments, circular arcs and circles as a DCEL (index-based, strong ids), with
// the winding number of every face, fill rules and areas.
//
//   build_arrangement(records) -> Arrangement
//
// Counting follows CGAL's Arrangement_2 with Arr_circle_segment_traits_2 (docs/design.md, "Counting convention"): every curve
// end, intersection or tangency point, and every point where an arc is cut into x-monotone pieces
// is a vertex; coinciding pieces of several curves are one edge that remembers all of them; the
// unbounded face is a face.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <arcsweep/arrangement/ids.hpp>
#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/fill_rule.hpp>
#include <arcsweep/kernel/huge_pages.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/progress.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/xcurve.hpp>

namespace arcsweep {

/// An input curve running along an edge: its index and whether it runs left to right there.
/// Four bytes (one per edge is the common case), so an input holds fewer than 2^31 records.
struct CurveRef {
  std::uint32_t curve : 31;
  std::uint32_t rightward : 1;
  CurveRef() : curve(0), rightward(1) {}
  CurveRef(std::uint32_t c, bool r) : curve(c), rightward(r ? 1u : 0u) {}
  friend bool operator==(const CurveRef& a, const CurveRef& b) { return a.curve == b.curve && a.rightward == b.rightward; }
};

/// The crossing number of a list of curve references (CurveRefs, Arrangement::curves(e)): the sum
/// of +1 for each curve running left to right and -1 for each running right to left, which is the
/// winding number above an edge minus the one below it.
template <class Refs>
int crossing_number(const Refs& refs) {
  int c = 0;
  for (const CurveRef& r : refs) c += r.rightward ? 1 : -1;
  return c;
}

/// What the sweep did (for benchmarks and tests).
struct SweepStats {
  std::uint64_t events = 0;
  std::uint64_t intersection_tests = 0;
  std::uint64_t max_status = 0;
};


struct ArrangementOptions {
  /// Check the DCEL (twin/next/prev/face consistency, Euler) after building; a failure is an
  /// Error of kind Internal. On by default in debug builds.
#ifdef NDEBUG
  bool validate = false;
#else
  bool validate = true;
#endif
  /// Progress of the build (kernel/progress.hpp), stages in this order: "pieces" (the records cut
  /// into x-monotone subcurves, by record), "sort" (the subcurves in sweep order; one step), "sweep"
  /// (the subcurves' ends passed, out of twice their count; most of the time), "faces" (half-edges, faces
  /// and windings, by part) and, when `validate` is on, "validate" (one step). Empty (the
  /// default): no reports. Face areas are computed later, on first use (not reported).
  ProgressFn progress;
};

struct Subcurves;  // the sweep's input (internal: arrangement/src/sweep.hpp)

class Arrangement {
 public:
  struct Vertex {
    RootPoint point;
    HalfedgeId out;  ///< the bottom half-edge leaving it to the right, else the twin of the bottom one arriving
    EdgeId below;    ///< see below() (in what would be the record's padding: it costs no memory)
  };
  /// Half-edge 2e runs along edge e from its left to its right end; 2e+1 is its twin (so its
  /// origin is read off the edge: origin()).
  struct Halfedge {
    HalfedgeId next, prev;
    FaceId face;  ///< the face to its left
  };
  /// The line or circle half an edge lies on (shared by all edges of one x-monotone subcurve of an
  /// input curve). One per subcurve, made from it once the sweep is done: the line's points or the circle
  /// (kept alive by the arrangement) in the same place.
  class Support {
   public:
    /// The line through a and b. pre: a < b in xy order.
    static Support line(Point a, Point b) {
      Support s;
      s.u_.line = {a, b};
      return s;
    }
    /// The upper (y >= cy) or lower half of *circle, which must outlive the support.
    static Support arc(const Circle* circle, bool upper) {
      Support s;
      s.u_.arc = {circle, upper};
      s.arc_ = true;
      return s;
    }
    bool is_arc() const { return arc_; }
    /// Segments: the line's points (a < b in xy order). pre: !is_arc().
    Point a() const { return u_.line.a; }
    Point b() const { return u_.line.b; }
    /// Arcs: the circle; null for a line.
    const Circle* circle() const { return arc_ ? u_.arc.circle : nullptr; }
    /// Arcs: the upper half; false for a line.
    bool upper() const { return arc_ && u_.arc.upper; }

   private:
    Support() : u_{} {}
    union {
      struct {
        Point a, b;
      } line;
      struct {
        const Circle* circle;
        bool upper;
      } arc;
    } u_;
    bool arc_ = false;
  };
  struct Edge {
    VertexId left, right;
    std::uint32_t support = 0;
    std::uint32_t curves_begin = 0;  ///< into the flat list of CurveRefs (up to the next edge's)
  };
  /// A range of an arrangement's flat lists (CurveRefs of an edge, hole half-edges of a face).
  template <class T>
  struct Range {
    const T* first;
    const T* last;
    const T* begin() const { return first; }
    const T* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    bool empty() const { return first == last; }
  };
  using CurveRange = Range<CurveRef>;
  using HoleRange = Range<HalfedgeId>;
  struct Face {
    HalfedgeId outer;                ///< a half-edge of the outer boundary; invalid for the unbounded face
    std::uint32_t holes_begin = 0, holes_count = 0;  ///< into the flat list of holes (see holes())
    int winding = 0;                 ///< valid when closed()
  };

  std::size_t number_of_vertices() const { return vertices_.size(); }
  std::size_t number_of_edges() const { return edges_.size(); }
  std::size_t number_of_halfedges() const { return halfedges_.size(); }
  std::size_t number_of_faces() const { return faces_.size(); }
  std::size_t number_of_components() const { return components_; }

  const Vertex& vertex(VertexId v) const { return vertices_[v.index]; }
  const Halfedge& halfedge(HalfedgeId h) const { return halfedges_[h.index]; }
  const Edge& edge(EdgeId e) const { return edges_[e.index]; }
  const Face& face(FaceId f) const { return faces_[f.index]; }
  const BigVector<Vertex>& vertices() const { return vertices_; }
  const BigVector<Edge>& edges() const { return edges_; }
  const BigVector<Face>& faces() const { return faces_; }
  /// The lines and circle halves the edges lie on (Edge::support indexes them).
  const BigVector<Support>& supports() const { return supports_; }
  /// The geometry of an edge, left to right (made on demand from its support and its vertices).
  XCurve curve(EdgeId e) const;
  /// One half-edge of each inner boundary of face f (components inside it, in xy order of their
  /// leftmost vertices).
  HoleRange holes(FaceId f) const {
    const Face& x = faces_[f.index];
    return {holes_.data() + x.holes_begin, holes_.data() + x.holes_begin + x.holes_count};
  }
  /// The input curves along an edge, with their directions.
  CurveRange curves(EdgeId e) const {
    const std::uint32_t end = e.index + 1 < edges_.size() ? edges_[e.index + 1].curves_begin
                                                          : static_cast<std::uint32_t>(curve_refs_.size());
    return {curve_refs_.data() + edges_[e.index].curves_begin, curve_refs_.data() + end};
  }
  /// Sum over the curves along e of +1 (running left to right) or -1: the winding number of the
  /// face above e minus that of the face below.
  int crossing(EdgeId e) const { return crossing_number(curves(e)); }
  const Support& support(std::uint32_t s) const { return supports_[s]; }
  /// For a vertex with no edge arriving from the left: the edge right below it (as the sweep
  /// found it), or an invalid id when nothing lies below; invalid for the other vertices.
  EdgeId below(VertexId v) const { return vertices_[v.index].below; }
  /// The edges arriving at v from the left and those leaving it to the right, each bottom to top
  /// (read off the rotation around v, so no geometry).
  void incident_edges(VertexId v, std::vector<EdgeId>& left, std::vector<EdgeId>& right) const;

  static HalfedgeId twin(HalfedgeId h) { return HalfedgeId(h.index ^ 1u); }
  static EdgeId edge_of(HalfedgeId h) { return EdgeId(h.index >> 1); }
  static bool is_left_to_right(HalfedgeId h) { return (h.index & 1u) == 0; }
  VertexId origin(HalfedgeId h) const {
    const Edge& e = edges_[edge_of(h).index];
    return is_left_to_right(h) ? e.left : e.right;
  }
  VertexId target(HalfedgeId h) const { return origin(twin(h)); }
  FaceId unbounded_face() const { return FaceId(0); }

  /// Whether the curves form closed cycles (at every vertex as many curve ends arrive as leave):
  /// only then are winding numbers and filled areas defined.
  bool closed() const { return closed_; }
  /// Filled area under a rule: the exact value rounded to the nearest double (+-infinity beyond
  /// the largest; docs/arrangement.md, "Areas"), computed on each call; nullopt when !closed().
  std::optional<double> filled_area(FillRule r) const;
  /// Signed area of face f, counterclockwise positive, inner boundaries subtracted (0 for the
  /// unbounded face): the exact value (chords and circular segments of the exact geometry) rounded
  /// to the nearest double. Defined whether or not closed(). The areas of all faces are computed on the first call (filled_area
  /// makes that call), once, safely from several threads: a build whose areas nobody asks for
  /// does not pay for them. pre: f is a face of this arrangement.
  double face_area(FaceId f) const;

  /// Input bookkeeping.
  std::uint32_t number_of_input_curves() const { return curves_; }  ///< input records that took part
  std::uint32_t skipped() const { return skipped_; }                ///< degenerate records, counted not lost
  const std::vector<std::string>& warnings() const { return warnings_; }
  const SweepStats& sweep_stats() const { return sweep_stats_; }

  /// Empty when the DCEL is consistent; otherwise what is wrong (first problem found).
  std::string validate() const;

 private:
  friend class ArrangementBuilder;
  friend Result<Arrangement> build_arrangement(const std::vector<CurveRecord>&, const ArrangementOptions&);
  friend Result<Arrangement> build_arrangement_from(Subcurves&&, const ArrangementOptions&);
  struct AreaCache;   // the faces' areas, made on first use (arrangement.cpp)
  struct Validation;  // validate()'s checks (arrangement.cpp)
  const std::vector<double>& areas() const;
  std::vector<double> compute_areas() const;
  void share_points() const;  // RootPoint::share() for every vertex: readers on many threads may copy them
  // Arrays that reach megabytes are BigVectors (kernel/huge_pages.hpp: fewer page faults).
  BigVector<Vertex> vertices_;
  BigVector<Halfedge> halfedges_;
  BigVector<Edge> edges_;
  BigVector<Face> faces_;
  BigVector<Support> supports_;
  std::vector<std::shared_ptr<const Circle>> circles_;  // what the arc supports point to
  BigVector<CurveRef> curve_refs_;
  BigVector<HalfedgeId> holes_;  // per face, contiguous (Face::holes_begin, holes_count)
  std::size_t components_ = 0;
  bool closed_ = false;
  std::uint32_t curves_ = 0, skipped_ = 0;
  std::vector<std::string> warnings_;
  SweepStats sweep_stats_;
  std::shared_ptr<AreaCache> areas_;  // shared by copies (same faces)
};

/// The arrangement of the records, or an Error: Kind::Value for input the .curves reader would
/// refuse (check_records; the message names the record, "record 3: ..."), Kind::Internal when the
/// sweep's or validate()'s own checks fail (a bug, never the input's fault: please report it).
/// Only std::bad_alloc is thrown.
Result<Arrangement> build_arrangement(const std::vector<CurveRecord>& records, const ArrangementOptions& options = {});

/// Signed area enclosed between an x-monotone curve traversed from `from` to `to` (its ends) and
/// the origin o: the shoelace term of the chord plus the circular segment for arcs. Summed over a
/// closed cycle it gives the enclosed signed area (counterclockwise positive). Floating point: this
/// is an output conversion, not a predicate.
double area_term(const XCurve& c, bool left_to_right, Point o);
/// The same from the ends u, v as doubles, on a line (circle == nullptr) or on the upper or lower
/// half of a circle, traversed left to right or not.
double area_term(Point u, Point v, const Circle* circle, bool upper, bool left_to_right, Point o);

}  // namespace arcsweep
