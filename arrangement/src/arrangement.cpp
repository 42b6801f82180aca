// Builds the DCEL from what the sweep reports, then faces (cycles, holes from the sweep's "below"
// answers) and winding numbers; the faces' areas when first asked for (Arrangement::areas).
#include <arcsweep/arrangement/arrangement.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "certified_area.hpp"
#include "sweep.hpp"

namespace arcsweep {

namespace {

// theta - sin(theta) without cancellation for small angles (circular_segment calls it for
// theta > 0.2507 only, so the series serves only arcs whose rounded ends stray from their circle).
double theta_minus_sin(double t) {
  if (std::fabs(t) > 0.25) return t - std::sin(t);  // the series' switch point, not a tolerance
  const double t2 = t * t;
  // t^3/3! - t^5/5! + t^7/7! - t^9/9! + t^11/11!
  return t * t2 * (1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 / 39916800))));
}

// The shoelace term of u -> v about o.
double chord_term(Point u, Point v, Point o) { return 0.5 * ((u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x)); }

// C(2k, k) / (4^k (2k + 3)), k = 0 .. 8: 1/3, 1/10, 3/56, ... (circular_segment's
// series)
constexpr std::array<double, 9> kChordSeries = [] {
  std::array<double, 9> d{};
  double c = 1;  // C(2k, k) / 4^k
  for (int k = 0; k < 9; ++k) {
    d[k] = c / (2 * k + 3);
    c = c * (2 * k + 1) / (2 * k + 2);
  }
  return d;
}();

// The signed area between the chord u -> v and the arc of circle's upper or lower half over it
// (an arc on one half: its angle theta is at most pi).
//
// The area is r^2 (theta - sin theta) / 2. For short arcs (nearly every edge of a dense
// arrangement) it comes from the chord instead of the angle: with s = sin(theta / 2) = |v - u| / 2r,
// theta - sin theta = 2 asin s - 2 s sqrt(1 - s^2) = 4 sum_k C(2k, k) / (4^k (2k + 3)) s^(2k + 3)
// (the integral of 4 t^2 / sqrt(1 - t^2)), so the area is |v - u|^2 / 2 * s * P(s^2). For
// s <= 1/8 (theta <= 0.2507) nine terms suffice for double precision:
//   remainder / sum < 2e-18  -- a proven truncation bound of the series, not a tolerance
// (areas are an output conversion to doubles, outside the exact predicates). The chord of two
// nearby points has no cancellation, and no atan2 is evaluated (it is costly on arc-heavy builds).
double circular_segment(Point u, Point v, const Circle& circle, bool upper, bool left_to_right) {
  const double r2 = circle.r2_approx().mid();
  const double wx = v.x - u.x, wy = v.y - u.y, c2 = wx * wx + wy * wy;
  const double sigma = c2 / (4 * r2);  // s^2
  double segment;
  if (sigma <= 1.0 / 64) {  // where the series switches to the angle formula, not a tolerance
    double p = kChordSeries[8];
    for (int k = 7; k >= 0; --k) p = p * sigma + kChordSeries[k];
    segment = 0.5 * c2 * std::sqrt(sigma) * p;
  } else {
    const double cx = circle.cx_approx().mid(), cy = circle.cy_approx().mid();
    const double ax = u.x - cx, ay = u.y - cy, bx = v.x - cx, by = v.y - cy;
    const double theta = std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);  // in [0, pi]
    segment = 0.5 * r2 * theta_minus_sin(theta);
  }
  const bool ccw = upper != left_to_right;  // lower halves run counterclockwise left to right
  return ccw ? segment : -segment;
}

}  // namespace

double area_term(Point u, Point v, const Circle* circle, bool upper, bool left_to_right, Point o) {
  const double chord = chord_term(u, v, o);
  if (!circle) return chord;
  return chord + circular_segment(u, v, *circle, upper, left_to_right);
}

double area_term(const XCurve& c, bool left_to_right, Point o) {
  const Point u = (left_to_right ? c.left() : c.right()).approx();
  const Point v = (left_to_right ? c.right() : c.left()).approx();
  return area_term(u, v, c.is_arc() ? &c.circle() : nullptr, c.is_arc() && c.is_upper(), left_to_right, o);
}

namespace {

// Per-vertex lists of edge ids in one flat array (sizes are known when a vertex is reported).
class FlatLists {
 public:
  struct List {
    std::uint32_t* p;
    std::size_t n;
    std::size_t size() const { return n; }
    bool empty() const { return n == 0; }
    std::uint32_t& operator[](std::size_t i) const { return p[i]; }
    std::uint32_t front() const { return p[0]; }
    std::uint32_t back() const { return p[n - 1]; }
  };
  void reserve(std::size_t lists, std::size_t items) {
    offset_.reserve(lists + 1);
    data_.reserve(items);
  }
  void add(std::size_t n) {
    size_ += n;
    // Zeros (empty slots) past size_, grown by a quarter at a time rather than per list (a resize
    // per vertex is far slower); reserved capacity is touched only as it is reached.
    if (size_ > data_.size()) data_.resize(std::max(size_, data_.size() + data_.size() / 4 + 64));
    offset_.push_back(static_cast<std::uint32_t>(size_));  // ids are 32-bit: so are their counts
  }
  List operator[](std::size_t v) { return {data_.data() + offset_[v], offset_[v + 1] - offset_[v]}; }
  List operator[](std::size_t v) const {
    return {const_cast<std::uint32_t*>(data_.data()) + offset_[v], offset_[v + 1] - offset_[v]};
  }
  std::size_t items() const { return size_; }

 private:
  BigVector<std::uint32_t> offset_{0};
  BigVector<std::uint32_t> data_;
  std::size_t size_ = 0;  // slots in use (data_ holds zeros past it)
};

}  // namespace

// below() lives in the padding after the vertex's half-edge id (so storing it costs nothing).
static_assert(sizeof(Arrangement::Vertex) <= sizeof(RootPoint) + 8, "Vertex grew: below() is meant to fit its padding");

class ArrangementBuilder : public SweepVisitor {
 public:
  // Room for `vertices` vertices and `edges` edges in the rotation lists (each edge is in one left
  // and one right list), so that they do not grow by copies.
  ArrangementBuilder(Arrangement& a, std::size_t vertices, std::size_t edges) : a_(a) {
    left_.reserve(vertices, edges);
    right_.reserve(vertices, edges);
  }

  // Vertices and edges are numbered as the sweep reaches them: an edge when its right end is
  // reached (the order of its arriving list), so the arrangement's edges are in xy order of their
  // right ends. A vertex's `below` holds the sweep's number (opening order) of the edge below it
  // until finish() renumbers it.
  void event(const SweepEvent& ev) override {
    assert(ev.vertex.index == a_.vertices_.size());
    a_.vertices_.push_back(Arrangement::Vertex{ev.point, HalfedgeId(), ev.below});
    left_.add(ev.arriving.size());
    right_.add(ev.leaving.size());
    for (std::size_t i = 0; i < ev.leaving.size(); ++i) number_of_opened_.push_back(kNoIndex);
    for (std::uint32_t rank = 0; rank < ev.arriving.size(); ++rank) {
      const SweepEdge& x = ev.arriving[rank];
      const std::uint32_t e = static_cast<std::uint32_t>(a_.edges_.size());
      Arrangement::Edge edge;
      edge.left = x.left;
      edge.right = ev.vertex;
      edge.support = x.support;
      edge.curves_begin = static_cast<std::uint32_t>(a_.curve_refs_.size());
      if (x.curves.size() == 1) a_.curve_refs_.push_back(x.curves.front());  // the common case: no range insert
      else a_.curve_refs_.insert(a_.curve_refs_.end(), x.curves.begin(), x.curves.end());
      a_.edges_.push_back(edge);
      number_of_opened_[x.id.index] = e;
      take(right_, x.left.index, x.left_rank, e);
      take(left_, ev.vertex.index, rank, e);
    }
  }

  /// The half-edges, closedness, faces and windings; `step` is called after each of its
  /// kFinishSteps parts (for progress).
  static constexpr int kFinishSteps = 4;
  template <class Step>
  void finish(Step step) {
    // Every rotation slot taken by exactly one edge (each edge takes one of each kind, so that
    // holds when the counts match): next() is then a permutation and every face walk closes.
    if (left_.items() != a_.edges_.size() || right_.items() != a_.edges_.size())
      inconsistent("vertices announced " + std::to_string(left_.items()) + " edge ends from the left and " +
                   std::to_string(right_.items()) + " to the right, " + std::to_string(a_.edges_.size()) +
                   " edges arrived");
    for (Arrangement::Vertex& v : a_.vertices_)
      if (v.below.valid()) v.below = EdgeId(number_of_opened_[v.below.index]);
    BigVector<std::uint32_t>().swap(number_of_opened_);
    link_halfedges();
    step();
    check_closed();
    if (a_.closed_) windings_above_edges();
    step();
    left_ = FlatLists();  // the rotations are in next/prev now
    right_ = FlatLists();
    make_faces();
    step();
    if (a_.closed_) set_face_windings();
    step();
    // (face areas: on first use, Arrangement::areas)
  }

 private:
  // The sweep's reports contradict each other: only a kernel whose predicates disagree can do that
  // (never valid input). An error instead of a walk around a face that never closes.
  [[noreturn, gnu::cold, gnu::noinline]] static void inconsistent(const std::string& what) {
    throw std::logic_error("internal error: the sweep's output is inconsistent (" + what + ")");
  }
  [[noreturn, gnu::cold, gnu::noinline]] static void bad_rank(std::uint32_t e, std::uint32_t rank, std::uint32_t v,
                                                              std::size_t n) {
    inconsistent("edge " + std::to_string(e) + " reported at rank " + std::to_string(rank) + " of vertex " +
                 std::to_string(v) + ", which has " + std::to_string(n));
  }
  static void take(FlatLists& lists, std::uint32_t v, std::uint32_t rank, std::uint32_t e) {
    const FlatLists::List l = lists[v];
    if (rank >= l.size() || l[rank] != 0)  // (bad_rank is cold: the branch is laid out as unlikely)
      bad_rank(e, rank, v, l.size());
    l[rank] = e + 1;  // (0 is an empty slot)
  }

  // Around each vertex, counterclockwise from straight down: the edges leaving to the right from
  // bottom to top, then the edges arriving from the left from top to bottom.
  //
  //            left[2] \   / right[1]
  //            left[1] -- v -- right[0]        (ccw: right[0], right[1], left[1], left[0] ...)
  //
  // next(h) for h = u->v is the half-edge leaving v just clockwise of twin(h), so that the face
  // stays on the left: around v, the half-edge arriving as the twin of the k-th one leaving
  // continues with the (k-1)-th.
  void link_halfedges() {
    a_.halfedges_.assign(2 * a_.edges_.size(), Arrangement::Halfedge{});
    for (std::uint32_t v = 0; v < a_.vertices_.size(); ++v) {
      const FlatLists::List r = right_[v], l = left_[v];
      const std::size_t nr = r.size(), deg = nr + l.size();
      if (deg == 0) continue;
      // The k-th half-edge leaving v counterclockwise from straight down (the lists hold edge
      // ids + 1).
      const auto rotation = [&](std::size_t k) {
        return k < nr ? HalfedgeId(2 * (r[k] - 1)) : HalfedgeId(2 * (l[l.size() - 1 - (k - nr)] - 1) + 1);
      };
      // The bottom edge leaving to the right, else the bottom one arriving from the left (the
      // last in the rotation then).
      a_.vertices_[v].out = rotation(nr == 0 ? deg - 1 : 0);
      // The twin of the k-th continues with the (k-1)-th, cyclically.
      HalfedgeId before = rotation(deg - 1);
      for (std::size_t k = 0; k < deg; ++k) {
        const HalfedgeId out = rotation(k);
        const HalfedgeId h = Arrangement::twin(out);
        a_.halfedges_[h.index].next = before;
        a_.halfedges_[before.index].prev = h;
        before = out;
      }
    }
  }

  // The faces: the cycles of next(), the connected components and their outer cycles, a bounded
  // face per remaining cycle, and each component's outer cycle as a hole of the face it lies in.
  void make_faces() {
    Cycles c;
    trace_cycles(c);
    find_components(c);
    find_outer_cycles(c);
    make_bounded_faces(c);
    place_holes(c);
    auto& halfedges = a_.halfedges_;
    for (std::size_t h = 0; h < halfedges.size(); ++h) halfedges[h].face = FaceId(c.face_of[cycle_of(HalfedgeId(static_cast<std::uint32_t>(h)))]);
  }

  // What make_faces() finds on the way.
  struct Cycles {
    BigVector<HalfedgeId> start;          // a half-edge of each cycle of next()
    std::vector<std::uint32_t> leftmost;  // per connected component: its first vertex in xy order
    std::vector<std::uint32_t> outer;     // per component: its outer cycle
    std::vector<bool> is_outer;           // per cycle
    BigVector<std::uint32_t> face_of;     // per cycle: its face
  };
  // Until the faces are known, a half-edge's face field holds its cycle.
  std::uint32_t cycle_of(HalfedgeId h) const { return a_.halfedges_[h.index].face.index; }

  void trace_cycles(Cycles& c) {
    auto& halfedges = a_.halfedges_;
    for (std::size_t h = 0; h < halfedges.size(); ++h) {
      if (halfedges[h].face.valid()) continue;
      const FaceId cycle(static_cast<std::uint32_t>(c.start.size()));
      c.start.push_back(HalfedgeId(static_cast<std::uint32_t>(h)));
      for (HalfedgeId x(static_cast<std::uint32_t>(h)); !halfedges[x.index].face.valid(); x = halfedges[x.index].next)
        halfedges[x.index].face = cycle;
    }
  }

  // Connected components (union-find over the edges), each by its first vertex: the sweep numbers
  // vertices in xy order, so that is its leftmost.
  void find_components(Cycles& c) {
    BigVector<std::uint32_t> parent(a_.vertices_.size());
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const Arrangement::Edge& e : a_.edges_) {
      const std::uint32_t a = find(e.left.index), b = find(e.right.index);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    c.leftmost.reserve(8);  // (a few for a path of an SVG: no growth by copies)
    for (std::uint32_t v = 0; v < a_.vertices_.size(); ++v)
      if (find(v) == v) c.leftmost.push_back(v);
    a_.components_ = c.leftmost.size();
  }

  // A component's outer cycle runs through the top edge leaving its leftmost vertex: that
  // vertex's out is the bottom edge leaving it, and with nothing to its left the top one comes
  // next clockwise (link_halfedges).
  void find_outer_cycles(Cycles& c) {
    c.is_outer.assign(c.start.size(), false);
    c.outer.resize(c.leftmost.size());
    for (std::size_t k = 0; k < c.leftmost.size(); ++k) {
      const HalfedgeId out = a_.vertices_[c.leftmost[k]].out;
      assert(Arrangement::is_left_to_right(out));
      const HalfedgeId top = a_.halfedges_[Arrangement::twin(out).index].next;
      c.outer[k] = cycle_of(top);
      c.is_outer[c.outer[k]] = true;
    }
  }

  // The unbounded face, then one per cycle that is no component's outer cycle (a bounded face's
  // outer boundary).
  void make_bounded_faces(Cycles& c) {
    a_.faces_.reserve(1 + c.start.size() - c.leftmost.size());  // exactly: no growth peak
    a_.faces_.assign(1, Arrangement::Face{});
    c.face_of.assign(c.start.size(), kNoIndex);
    for (std::uint32_t k = 0; k < c.start.size(); ++k) {
      if (c.is_outer[k]) continue;
      c.face_of[k] = static_cast<std::uint32_t>(a_.faces_.size());
      Arrangement::Face f;
      f.outer = c.start[k];
      a_.faces_.push_back(std::move(f));
    }
  }

  // A component lies in the face right above the edge below its leftmost vertex (the face to the
  // left of that edge's left-to-right half-edge), or in the unbounded face: its outer cycle is a
  // hole of that face. The holes go into one flat list grouped by face (a counting sort; within a
  // face in xy order of the components).
  void place_holes(Cycles& c) {
    std::vector<std::uint32_t> hole_face(c.leftmost.size());
    for (std::size_t k = 0; k < c.leftmost.size(); ++k) {
      std::uint32_t f = 0;
      if (const EdgeId b = a_.vertices_[c.leftmost[k]].below; b.valid()) {
        f = c.face_of[cycle_of(HalfedgeId(2 * b.index))];
        assert(f != kNoIndex);  // a component's outer cycle is resolved before any to its right
      }
      c.face_of[c.outer[k]] = f;
      hole_face[k] = f;
      ++a_.faces_[f].holes_count;
    }
    std::uint32_t at = 0;
    for (Arrangement::Face& f : a_.faces_) {
      f.holes_begin = at;
      at += f.holes_count;
      f.holes_count = 0;
    }
    a_.holes_.resize(at);
    for (std::size_t k = 0; k < c.leftmost.size(); ++k) {
      Arrangement::Face& f = a_.faces_[hole_face[k]];
      a_.holes_[f.holes_begin + f.holes_count++] = c.start[c.outer[k]];
    }
  }

  // The winding number just above every edge, in the order of the sweep (vertices are numbered in
  // xy order): above the k-th edge leaving a vertex to the right it is that below the vertex plus
  // the crossing numbers of edges 0..k. Below a vertex it is what lies below the lowest edge
  // arriving from the left (above it, minus its crossing: the same face lies below both that edge
  // and the lowest edge leaving, as nothing separates them at the vertex), or, with nothing
  // arriving, what lies above the edge the sweep found below the vertex (0: nothing below). Those
  // edges left the sweep's earlier vertices, so their values are known. (As a downward ray
  // counts crossings, this is the winding number exactly when the curves form closed paths; it is
  // kept only then.) The same rules hold for vertical edges under the sweep's symbolic rotation:
  // one arriving from below is the lowest of its vertex's left edges, one leaving upwards the
  // highest of the right ones, and "above" a vertical edge is its left side.
  void windings_above_edges() {
    winding_above_.assign(a_.edges_.size(), 0);
    for (std::uint32_t v = 0; v < a_.vertices_.size(); ++v) {
      const FlatLists::List r = right_[v];
      if (r.empty()) continue;
      int w = 0;
      if (const FlatLists::List l = left_[v]; !l.empty()) {
        const EdgeId lowest(l.front() - 1);  // (the lists hold edge ids + 1)
        w = winding_above_[lowest.index] - a_.crossing(lowest);
      } else if (const EdgeId b = a_.vertices_[v].below; b.valid()) {
        w = winding_above_[b.index];
      }
      for (std::size_t k = 0; k < r.size(); ++k) {
        const EdgeId e(r[k] - 1);
        w += a_.crossing(e);
        winding_above_[e.index] = w;
      }
    }
  }

  void check_closed() {
    // Closed cycles: at every vertex as many curve ends arrive as leave.
    BigVector<int> balance(a_.vertices_.size(), 0);  // (at most 2^31 - 1 curves)
    for (std::uint32_t i = 0; i < a_.edges_.size(); ++i) {
      const Arrangement::Edge& e = a_.edges_[i];
      for (const CurveRef& r : a_.curves(EdgeId(i))) {
        balance[(r.rightward ? e.right : e.left).index] += 1;
        balance[(r.rightward ? e.left : e.right).index] -= 1;
      }
    }
    std::size_t open = 0;
    for (const int b : balance) open += b != 0;
    a_.closed_ = open == 0;
    if (!a_.closed_) {
      std::ostringstream w;
      w << "the curves do not form closed paths (" << open
        << " vertices where curve ends do not pair up): winding numbers and filled areas are undefined";
      a_.warnings_.push_back(w.str());
    }
  }

  // pre: closed(), windings_above_edges() and make_faces() done.
  void set_face_windings() {
    // A bounded face lies above the edge at its lowest boundary point, the unbounded face keeps 0
    // (0 is also what lies above the curves' topmost edges of closed paths).
    for (std::uint32_t e = 0; e < a_.edges_.size(); ++e) {
      const std::uint32_t above = a_.halfedges_[2 * e].face.index;
      if (above != 0) a_.faces_[above].winding = winding_above_[e];
    }
    // (That every edge's two faces then differ by its crossing number is validate()'s to check.)
    BigVector<int>().swap(winding_above_);
  }

  Arrangement& a_;
  FlatLists left_, right_;  // per vertex: edge ids, bottom to top
  BigVector<std::uint32_t> number_of_opened_;  // per edge in the sweep's numbering: the arrangement's
  BigVector<int> winding_above_;  // per edge: the winding number right above it (when closed)
};

struct Arrangement::AreaCache {
  std::once_flag once;
  std::vector<double> area;
  std::once_flag filled_once;
  double filled[4] = {0, 0, 0, 0};  // by FillRule
};

const std::vector<double>& Arrangement::areas() const {
  static const std::vector<double> none;
  if (!areas_) return none;  // (a default-constructed arrangement: no faces)
  std::call_once(areas_->once, [this] { areas_->area = compute_areas(); });
  return areas_->area;
}

double Arrangement::face_area(FaceId f) const {
  const std::vector<double>& a = areas();
  assert(f.index < a.size());  // (a face of this arrangement)
  return a[f.index];
}

std::vector<double> Arrangement::compute_areas() const {
  std::vector<double> area(faces_.size(), 0.0);
  detail::VertexWords words(*this);
  for (std::uint32_t f = 1; f < faces_.size(); ++f) {
    area[f] = detail::certified_area(
        [&](const detail::AreaSideSink& sink) {
          detail::cycle_sides(*this, faces_[f].outer, sink);
          for (const HalfedgeId h : holes(FaceId(f))) detail::cycle_sides(*this, h, sink);
        },
        &words);
  }
  return area;
}

std::optional<double> Arrangement::filled_area(FillRule r) const {
  if (!closed_) return std::nullopt;
  if (!areas_) return 0.0;  // (a default-constructed arrangement: no faces)
  // All four rules at once, on the first call: each is one exact sum over its filled region's
  // boundary (not a sum of rounded faces), each edge's exact ends evaluated once for the four.
  std::call_once(areas_->filled_once, [this] {
    constexpr FillRule kRules[4] = {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive, FillRule::Negative};
    const auto filled = [&](FaceId f, FillRule rule) { return f.index != 0 && is_filled(rule, faces_[f.index].winding); };
    detail::VertexWords words(*this);
    detail::certified_areas(
        [&](const detail::AreaSideSink& sink) {
          for (std::uint32_t i = 0; i < edges_.size(); ++i) {
            // Left to right (half-edge 2i), the face above on its left.
            detail::AreaSide side = detail::halfedge_side(*this, HalfedgeId(2 * i));
            bool any = false;
            for (int k = 0; k < 4; ++k) {
              const bool above = filled(halfedges_[2 * i].face, kRules[k]), below = filled(halfedges_[2 * i + 1].face, kRules[k]);
              // +1 when only the face above is filled, -1 when only the one below.
              side.weight[k] = static_cast<signed char>(above == below ? 0 : above ? 1 : -1);
              any = any || above != below;
            }
            if (any) sink(side);
          }
        },
        4, areas_->filled, &words);
  });
  return areas_->filled[static_cast<int>(r)];
}

// validate()'s checks, one per property of the DCEL; each gives the first problem it finds, or
// nothing.
struct Arrangement::Validation {
  using Problem = std::optional<std::string>;
  template <class... T>
  static Problem problem(const T&... parts) {
    std::ostringstream err;
    (err << ... << parts);
    return err.str();
  }

  // next and prev are inverse permutations, a half-edge's next starts where it ends, a cycle
  // keeps one face, and twins run opposite ways.
  static Problem halfedges(const Arrangement& a) {
    const std::size_t nh = a.halfedges_.size();
    if (nh != 2 * a.edges_.size()) return std::string("half-edge count is not twice the edge count");
    for (std::uint32_t i = 0; i < nh; ++i) {
      const HalfedgeId h(i);
      const Halfedge& x = a.halfedges_[i];
      if (!x.next.valid() || !x.prev.valid() || x.next.index >= nh || x.prev.index >= nh)
        return problem("half-edge ", i, ": next/prev unset");
      if (a.halfedges_[x.next.index].prev != h || a.halfedges_[x.prev.index].next != h)
        return problem("half-edge ", i, ": next/prev are not inverse");
      if (a.origin(x.next) != a.target(h)) return problem("half-edge ", i, ": next does not start where it ends");
      if (!x.face.valid() || x.face.index >= a.faces_.size() || a.halfedges_[x.next.index].face != x.face)
        return problem("half-edge ", i, ": face inconsistent along its cycle");
      if (a.origin(twin(h)) == a.origin(h)) return problem("half-edge ", i, ": twin starts at the same vertex");
    }
    return std::nullopt;
  }

  // Every vertex's half-edge leaves it.
  static Problem vertices(const Arrangement& a) {
    for (std::uint32_t v = 0; v < a.vertices_.size(); ++v) {
      const HalfedgeId o = a.vertices_[v].out;
      if (!o.valid() || o.index >= a.halfedges_.size() || a.origin(o).index != v)
        return problem("vertex ", v, ": its half-edge does not leave it");
    }
    return std::nullopt;
  }

  // Every edge's vertices are, left to right, the ends of a piece of its support (exactly).
  static Problem edges(const Arrangement& a) {
    for (std::uint32_t e = 0; e < a.edges_.size(); ++e) {
      const XCurve c = a.curve(EdgeId(e));
      if (compare_xy(c.left(), c.right()) != Comparison::Smaller || !on_curve(c.left(), c) || !on_curve(c.right(), c))
        return problem("edge ", e, ": its vertices are not ends of a piece of its support");
    }
    return std::nullopt;
  }

  // Only the unbounded face lacks an outer boundary, and every half-edge is on exactly one listed
  // boundary cycle of its face.
  static Problem face_cycles(const Arrangement& a) {
    const std::size_t nh = a.halfedges_.size();
    std::vector<int> seen(nh, 0);
    std::size_t listed = 0;
    for (std::uint32_t f = 0; f < a.faces_.size(); ++f) {
      const Face& face = a.faces_[f];
      if ((f == 0) == face.outer.valid())
        return problem("face ", f, ": outer boundary ", f == 0 ? "on the unbounded face" : "missing");
      const HoleRange hs = a.holes(FaceId(f));
      std::vector<HalfedgeId> starts(hs.begin(), hs.end());
      if (face.outer.valid()) starts.push_back(face.outer);
      for (const HalfedgeId s : starts) {
        HalfedgeId h = s;
        do {
          if (a.halfedges_[h.index].face.index != f || seen[h.index]++)
            return problem("face ", f, ": boundary cycles overlap or belong to another face");
          ++listed;
          h = a.halfedges_[h.index].next;
        } while (h != s);
      }
    }
    if (listed != nh) return std::string("some half-edges are on no face's boundary");
    return std::nullopt;
  }

  // Closed paths: winding number 0 outside, and across every edge a change by its crossing number.
  static Problem windings(const Arrangement& a) {
    if (!a.closed_) return std::nullopt;
    if (a.faces_[0].winding != 0) return std::string("the unbounded face has a nonzero winding number");
    for (std::uint32_t e = 0; e < a.edges_.size(); ++e) {
      const int above = a.faces_[a.halfedges_[2 * e].face.index].winding;
      const int below = a.faces_[a.halfedges_[2 * e + 1].face.index].winding;
      if (above - below != a.crossing(EdgeId(e)))
        return problem("edge ", e, ": the winding numbers of its faces differ by ", above - below,
                       ", its crossing number is ", a.crossing(EdgeId(e)));
    }
    return std::nullopt;
  }

  // Euler's formula for a planar graph with C components: V - E + F = 1 + C.
  static Problem euler(const Arrangement& a) {
    const long lhs = static_cast<long>(a.vertices_.size()) - static_cast<long>(a.edges_.size()) +
                     static_cast<long>(a.faces_.size());
    if (lhs != 1 + static_cast<long>(a.components_))
      return problem("Euler's formula fails: V - E + F = ", lhs, ", 1 + components = ", 1 + a.components_);
    return std::nullopt;
  }
};

std::string Arrangement::validate() const {
  // (In this order: each check may rely on the ones before, e.g. face_cycles on valid next ids.)
  for (const auto check : {&Validation::halfedges, &Validation::vertices, &Validation::edges, &Validation::face_cycles,
                           &Validation::windings, &Validation::euler})
    if (const Validation::Problem p = check(*this)) return *p;
  return {};
}

void Arrangement::incident_edges(VertexId v, std::vector<EdgeId>& left, std::vector<EdgeId>& right) const {
  left.clear();
  right.clear();
  // Counterclockwise around v from its bottom-most edge (link_halfedges): the edges leaving to the
  // right bottom to top, then those arriving from the left top to bottom. ccw(h) = twin(prev(h)),
  // cw(h) = next(twin(h)).
  const HalfedgeId out = vertices_[v.index].out;
  if (is_left_to_right(out)) {
    HalfedgeId h = out;
    do {
      if (is_left_to_right(h)) right.push_back(edge_of(h));
      else left.push_back(edge_of(h));
      h = twin(halfedges_[h.index].prev);
    } while (h != out);
    std::reverse(left.begin(), left.end());
  } else {  // no edge to the right: out is the bottom-most edge arriving from the left
    HalfedgeId h = out;
    do {
      left.push_back(edge_of(h));
      h = halfedges_[twin(h).index].next;
    } while (h != out);
  }
}

void Arrangement::share_points() const {
  // One pass over the vertices, touching every constructed point's recipe once: ahead of it, the
  // recipes a few vertices on are fetched, so that their cache misses overlap.
  constexpr std::size_t kAhead = 16;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      if (const RootPoint::Recipe* r = vertices_[i + kAhead].point.recipe()) __builtin_prefetch(r, 1);
    }
    vertices_[i].point.share();
  }
}

XCurve Arrangement::curve(EdgeId e) const {
  const Edge& x = edges_[e.index];
  const Support& s = supports_[x.support];
  const RootPoint& l = vertices_[x.left.index].point;
  const RootPoint& r = vertices_[x.right.index].point;
  if (!s.is_arc()) return XCurve::segment(s.a(), s.b(), l, r, true);
  // The circle's owner, for the curve's own reference (the supports hold plain pointers).
  const auto owner = std::lower_bound(circles_.begin(), circles_.end(), s.circle(),
                                      [](const std::shared_ptr<const Circle>& c, const Circle* k) { return c.get() < k; });
  return XCurve::arc(*owner, s.upper(), l, r, true);
}

void make_supports(const BigVector<Subcurve>& subcurves, BigVector<Arrangement::Support>& supports,
                   std::vector<std::shared_ptr<const Circle>>* circles) {
  supports.reserve(supports.size() + subcurves.size());
  for (const Subcurve& c : subcurves) {
    if (c.curve.is_segment()) {
      const XCurve::LinePoints l = c.curve.line_points();
      supports.push_back(Arrangement::Support::line(l.a, l.b));
    } else {
      supports.push_back(Arrangement::Support::arc(&c.curve.circle(), c.curve.is_upper()));
      if (circles) circles->push_back(c.curve.circle_ptr());
    }
  }
  if (!circles) return;
  // One owner per circle, sorted by address (Arrangement::curve() finds a support's there).
  std::sort(circles->begin(), circles->end());
  circles->erase(std::unique(circles->begin(), circles->end()), circles->end());
  circles->shrink_to_fit();
}

Result<Arrangement> build_arrangement(const std::vector<CurveRecord>& records, const ArrangementOptions& options) {
  if (auto e = check_records(records)) return *e;
  // Progress (ArrangementOptions::progress): "pieces" counts records, "sort" is one step, "sweep"
  // counts the subcurves' ends passed, "faces" its parts; all inactive (a comparison each) without
  // a callback.
  Subcurves input;
  try {
    ProgressMeter meter(options.progress, "pieces", records.size());
    make_subcurves(records, input, &meter);
    meter.finish();
  } catch (const std::logic_error& e) {  // (as build_arrangement_from's checks)
    return Error{Error::Kind::Internal, e.what(), "", 0};
  }
  return build_arrangement_from(std::move(input), options);
}

Result<Arrangement> build_arrangement_from(Subcurves&& input, const ArrangementOptions& options) {
  try {
    Arrangement a;
    a.areas_ = std::make_shared<Arrangement::AreaCache>();
    a.curves_ = input.curves;
    a.skipped_ = input.skipped;
    if (input.skipped > 0)
      a.warnings_.push_back(std::to_string(input.skipped) + " degenerate records skipped (zero-length segments, arcs with coinciding ends, radius-0 circles)");
    // Capacity never written costs no memory (it is not resident), and growing copies the array:
    // room for 4 vertices and edges per subcurve covers inputs with few crossings per curve (short
    // segments have about 3) without a copy.
    const std::size_t guess = 4 * input.subcurves.size() + 2;
    a.vertices_.reserve(guess);
    a.edges_.reserve(guess);
    a.curve_refs_.reserve(guess);
    ArrangementBuilder builder(a, guess, guess);
    {
      // Subcurves in the order the sweep takes them in, when there are enough of them for cache
      // misses to matter (4096 fill about an L2 cache); small inputs (a path of an SVG) would pay
      // the reordering for nothing. (The supports below are made in this order:
      // edges name them by it.)
      ProgressMeter meter(options.progress, "sort", 1);
      if (input.subcurves.size() >= 4096) sort_subcurves(input.subcurves);
      meter.finish();
    }
    a.sweep_stats_ = sweep(input.subcurves, builder, options.progress);
    {
      // The supports, the DCEL's parts (ArrangementBuilder::finish) and the points' sharing.
      ProgressMeter meter(options.progress, "faces", ArrangementBuilder::kFinishSteps + 2);
      std::uint64_t done = 0;
      // The supports hold what the DCEL needs of the subcurves (lines and circles), made only now so
      // that they and the sweep's structures are never in memory together; then the subcurves go,
      // before the half-edges and faces are made.
      make_supports(input.subcurves, a.supports_, &a.circles_);
      BigVector<Subcurve>().swap(input.subcurves);
      meter.update(++done);
      builder.finish([&] { meter.update(++done); });
      a.share_points();
      meter.finish();
    }
    if (options.validate) {
      ProgressMeter meter(options.progress, "validate", 1);
      const std::string problem = a.validate();
      if (!problem.empty()) throw std::logic_error("arrangement failed validation: " + problem);
      meter.finish();
    }
    return a;  // (moved into the Result: a local returned by value)
  } catch (const std::logic_error& e) {  // the sweep's and validate()'s consistency checks
    return Error{Error::Kind::Internal, e.what(), "", 0};
  }
}

}  // namespace arcsweep
