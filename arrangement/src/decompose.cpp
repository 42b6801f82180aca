// Pseudo-trapezoids of the filled region (decompose.hpp explains the sweep) and their triangles.
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include <cassert>
#include <cmath>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "certified_area.hpp"
#include "sweep.hpp"
#include "thread_work.hpp"

namespace arcsweep {
namespace {

// What the pieces' corners and triangles are made from: the vertices' points, the edges' ends and
// supports. An arrangement has them beside its DCEL; the decomposition done during the sweep
// (SweepDecomposer) has only them, in lists of its own.
class Skeleton {
 public:
  Skeleton(const BigVector<Arrangement::Vertex>& vertices, const BigVector<Arrangement::Edge>& edges,
           const BigVector<Arrangement::Support>& supports)
      : vertices_(vertices), edges_(edges), supports_(supports) {}
  Skeleton(const Arrangement& a) : Skeleton(a.vertices(), a.edges(), a.supports()) {}  // NOLINT: a view of it

  std::size_t number_of_vertices() const { return vertices_.size(); }
  const BigVector<Arrangement::Vertex>& vertices() const { return vertices_; }
  const BigVector<Arrangement::Edge>& edges() const { return edges_; }
  const Arrangement::Vertex& vertex(VertexId v) const { return vertices_[v.index]; }
  const Arrangement::Edge& edge(EdgeId e) const { return edges_[e.index]; }
  const Arrangement::Support& support(std::uint32_t s) const { return supports_[s]; }

 private:
  const BigVector<Arrangement::Vertex>& vertices_;
  const BigVector<Arrangement::Edge>& edges_;
  const BigVector<Arrangement::Support>& supports_;
};

// Whether edges e1 and e2, which both pass through one vertex, lie on one line or circle half.
// Two lines through a common point are one line exactly when their directions are parallel: one
// cross product instead of two orientations.
bool same_support(const Skeleton& a, EdgeId e1, EdgeId e2) {
  const std::uint32_t s1 = a.edge(e1).support, s2 = a.edge(e2).support;
  if (s1 == s2) return true;
  const Arrangement::Support& p = a.support(s1);
  const Arrangement::Support& q = a.support(s2);
  if (p.is_arc() != q.is_arc()) return false;
  if (!p.is_arc()) return cross_sign(p.a(), p.b(), q.a(), q.b()) == Sign::Zero;
  // (The kernel's test of two circle halves; it reads no points for circles.)
  return arcsweep::same_circle_half(*p.circle(), p.upper(), *q.circle(), q.upper());
}

// Whether two points have the same x, exactly (two double points, most vertices of flattened
// paths, compare as doubles).
bool same_x(const RootPoint& p, const RootPoint& q) {
  return p.is_double() && q.is_double() ? p.to_point().x == q.to_point().x : compare_x(p, q) == Comparison::Equal;
}

// Decomposition::x_rank: the vertices are numbered in xy order, so one exact comparison of each
// vertex's x with its predecessor's ranks them all.
std::vector<std::uint32_t> x_ranks(const Skeleton& a) {
  std::vector<std::uint32_t> rank(a.number_of_vertices());
  std::uint32_t r = 0;
  for (std::size_t v = 1; v < rank.size(); ++v) {
    r += same_x(a.vertices()[v - 1].point, a.vertices()[v].point) ? 0 : 1;
    rank[v] = r;
  }
  return rank;
}

// The sweep over the boundary edges. Status lines are doubly linked lists over keys: kBot and kTop
// (sentinels) and edge e as key(e) (= e + 2). One list holds all edges (to place vertices that have no edge
// to their left, from the edge right below them), one the boundary edges only. A gap is keyed by
// the boundary edge below it (kBot for the lowest). What drives it (the DCEL's vertices in order,
// or the arrangement's sweep itself) adds each edge before the step at its left vertex.
class RegionSweep {
 public:
  static constexpr std::uint32_t kBot = 0, kTop = 1;

  RegionSweep(bool merge, Decomposition& out) : merge_(merge), out_(out) {
    b_->nodes.assign(2, Node{});
    b_->nodes[kBot].up = b_->nodes[kBot].bup = kTop;
    b_->nodes[kTop].down = b_->nodes[kTop].bdown = kBot;
    for (std::vector<std::uint32_t>* l : {&b_->arriving, &b_->leaving, &b_->arriving_boundary, &b_->leaving_boundary}) l->reserve(8);
    b_->piece_index.reserve(16);  // (a path of an SVG has a few monotone pieces)
  }
  RegionSweep(const RegionSweep&) = delete;
  RegionSweep& operator=(const RegionSweep&) = delete;

  void reserve(std::size_t edges, std::size_t vertices) {
    b_->nodes.reserve(edges + 2);
    // About one piece per vertex (walls from every vertex).
    out_.trapezoids.reserve(vertices);
  }
  // Edge e: whether it is a boundary edge (filled on one side only), whether its upper side is.
  void add_edge(EdgeId e, bool boundary, bool filled_above) {
    const std::uint32_t k = key(e);
    if (k == b_->nodes.size()) b_->nodes.emplace_back();  // (edges arrive in order during the sweep)
    else if (k > b_->nodes.size()) b_->nodes.resize(k + 1);
    b_->nodes[k].boundary = boundary;
    b_->nodes[k].filled_above = filled_above;
    out_.boundary_edges += boundary;
  }

  // Vertex v with the edges arriving from the left and those leaving to the right (each bottom to
  // top; EdgeIds or SweepEdges), and, when none arrive, the edge right below v (invalid for none).
  // same(e1, e2): whether two edges through v lie on one line or circle half.
  template <class Left, class Right, class Same>
  void step(std::uint32_t v, const Left& left, const Right& right, EdgeId below_edge, const Same& same) {
    if (left.end() - left.begin() == 1 && right.end() - right.begin() == 1 &&
        pass_through(v, key(*left.begin()), key(*right.begin()), same))
      return;
    // The full status line.
    b_->arriving.clear();
    b_->leaving.clear();
    for (const auto& e : left) b_->arriving.push_back(key(e));
    for (const auto& e : right) b_->leaving.push_back(key(e));
    std::uint32_t below, above;
    if (!b_->arriving.empty()) {
      below = b_->nodes[b_->arriving.front()].down;
      above = b_->nodes[b_->arriving.back()].up;
#ifndef NDEBUG
      for (std::size_t i = 0; i + 1 < b_->arriving.size(); ++i) assert(b_->nodes[b_->arriving[i]].up == b_->arriving[i + 1]);
#endif
    } else {
      below = below_edge.valid() ? key(below_edge) : kBot;
      above = b_->nodes[below].up;
    }
    link<&Node::up, &Node::down>(below, b_->leaving, above);

    // The boundary status line.
    b_->arriving_boundary.clear();
    b_->leaving_boundary.clear();
    for (const std::uint32_t e : b_->arriving)
      if (b_->nodes[e].boundary) b_->arriving_boundary.push_back(e);
    for (const std::uint32_t e : b_->leaving)
      if (b_->nodes[e].boundary) b_->leaving_boundary.push_back(e);
    if (b_->arriving_boundary.empty() && b_->leaving_boundary.empty()) return;
    ++out_.walls;
    std::uint32_t bbelow;
    if (!b_->arriving_boundary.empty()) {
      bbelow = b_->nodes[b_->arriving_boundary.front()].bdown;
    } else {
      bbelow = below;
      while (bbelow != kBot && !b_->nodes[bbelow].boundary) {
        bbelow = b_->nodes[bbelow].down;
      }
    }
    const std::uint32_t babove = b_->arriving_boundary.empty() ? b_->nodes[bbelow].bup : b_->nodes[b_->arriving_boundary.back()].bup;

    if (b_->arriving_boundary.empty()) {  // v splits the gap it lies in
      close(bbelow, babove, v);
      link<&Node::bup, &Node::bdown>(bbelow, b_->leaving_boundary, babove);
      open(bbelow, b_->leaving_boundary.front(), v, new_piece());
      for (std::size_t i = 0; i + 1 < b_->leaving_boundary.size(); ++i) open(b_->leaving_boundary[i], b_->leaving_boundary[i + 1], v, new_piece());
      open(b_->leaving_boundary.back(), babove, v, new_piece());
      return;
    }
    if (b_->leaving_boundary.empty()) {  // the gaps around v's left edges end; one gap goes on
      close(bbelow, b_->arriving_boundary.front(), v);
      for (std::size_t i = 0; i + 1 < b_->arriving_boundary.size(); ++i) close(b_->arriving_boundary[i], b_->arriving_boundary[i + 1], v);
      close(b_->arriving_boundary.back(), babove, v);
      link<&Node::bup, &Node::bdown>(bbelow, b_->leaving_boundary, babove);
      open(bbelow, babove, v, new_piece());
      return;
    }
    // Edges on both sides. The lowest and highest gaps go on through v when their curve at v goes
    // on along the same support. Either way they stay in their x-monotone pieces: the two curves
    // beside each of those walls lie on opposite sides of v, so v is not pointy towards them.
    const bool lower_on = merge_ && same(edge_of(b_->arriving_boundary.front()), edge_of(b_->leaving_boundary.front()));
    // (one boundary edge on each side, the common case: the same pair)
    const bool upper_on = b_->arriving_boundary.size() == 1 && b_->leaving_boundary.size() == 1 ? lower_on
                                                              : merge_ && same(edge_of(b_->arriving_boundary.back()), edge_of(b_->leaving_boundary.back()));
    std::uint32_t lower_piece = kNoIndex, upper_piece = kNoIndex;
    if (!lower_on) {
      close(bbelow, b_->arriving_boundary.front(), v);
      lower_piece = b_->nodes[bbelow].gap.piece;
    }
    for (std::size_t i = 0; i + 1 < b_->arriving_boundary.size(); ++i) close(b_->arriving_boundary[i], b_->arriving_boundary[i + 1], v);
    const Gap upper_gap = b_->nodes[b_->arriving_boundary.back()].gap;
    if (!upper_on) {
      close(b_->arriving_boundary.back(), babove, v);
      upper_piece = upper_gap.piece;
    }
    link<&Node::bup, &Node::bdown>(bbelow, b_->leaving_boundary, babove);
    if (!lower_on) open(bbelow, b_->leaving_boundary.front(), v, lower_piece);
    for (std::size_t i = 0; i + 1 < b_->leaving_boundary.size(); ++i) open(b_->leaving_boundary[i], b_->leaving_boundary[i + 1], v, new_piece());
    if (upper_on) {
      b_->nodes[b_->leaving_boundary.back()].gap = upper_gap;
    } else {
      open(b_->leaving_boundary.back(), babove, v, upper_piece);
    }
  }

 private:
  struct Gap {
    std::uint32_t open = kNoIndex;  // the vertex whose wall is its left side
    std::uint32_t bottom = kNoIndex, top = kNoIndex;  // its curves at that wall (keys)
    std::uint32_t piece = kNoIndex;  // its x-monotone piece (walls only at pointy vertices)
  };
  // Per key: its neighbours in both status lines, the gap above it, and its sides.
  struct Node {
    std::uint32_t up = kNoIndex, down = kNoIndex, bup = kNoIndex, bdown = kNoIndex;
    Gap gap;
    bool boundary = false, filled_above = false;
  };

  // The common vertex of a path: one boundary edge l arriving, one boundary edge r leaving. What
  // step() does then, without its lists: r takes l's place in both status lines, and the gaps
  // below and above close and reopen at v's wall (or go on through v when r continues l's
  // support). False (nothing done) when l or r is not a boundary edge.
  template <class Same>
  bool pass_through(std::uint32_t v, std::uint32_t l, std::uint32_t r, const Same& same) {
    if (!b_->nodes[l].boundary || !b_->nodes[r].boundary) return false;
    const std::uint32_t below = b_->nodes[l].down, above = b_->nodes[l].up;
    const std::uint32_t bbelow = b_->nodes[l].bdown, babove = b_->nodes[l].bup;
    b_->nodes[r].down = below;
    b_->nodes[r].up = above;
    b_->nodes[below].up = r;
    b_->nodes[above].down = r;
    ++out_.walls;
    const Gap upper_gap = b_->nodes[l].gap;
    const bool on = merge_ && same(edge_of(l), edge_of(r));
    if (!on) {
      close(bbelow, l, v);
      close(l, babove, v);
    }
    b_->nodes[r].bdown = bbelow;
    b_->nodes[r].bup = babove;
    b_->nodes[bbelow].bup = r;
    b_->nodes[babove].bdown = r;
    if (on) {
      b_->nodes[r].gap = upper_gap;
    } else {
      open(bbelow, r, v, b_->nodes[bbelow].gap.piece);
      open(r, babove, v, upper_gap.piece);
    }
    return true;
  }

  // Keys of the status lines: the two sentinels, then the edges.
  static std::uint32_t key(EdgeId e) { return e.index + 2; }
  static std::uint32_t key(const SweepEdge& e) { return key(e.id); }
  static EdgeId edge_of(std::uint32_t key) { return EdgeId(key - 2); }

  template <std::uint32_t Node::*Up, std::uint32_t Node::*Down>
  void link(std::uint32_t below, const std::vector<std::uint32_t>& chain, std::uint32_t above) {
    std::uint32_t prev = below;
    for (const std::uint32_t e : chain) {
      b_->nodes[e].*Down = prev;
      b_->nodes[prev].*Up = e;
      prev = e;
    }
    b_->nodes[prev].*Up = above;
    b_->nodes[above].*Down = prev;
  }

  std::uint32_t new_piece() {
    b_->piece_index.push_back(kNoIndex);
    return static_cast<std::uint32_t>(b_->piece_index.size() - 1);
  }

  void open(std::uint32_t key, std::uint32_t top, std::uint32_t v, std::uint32_t piece) {
    b_->nodes[key].gap = Gap{v, key == kBot ? kNoIndex : key, top, piece};
  }

  // The gap keyed `key` ends at the wall of v, under `top`.
  void close(std::uint32_t key, std::uint32_t top, std::uint32_t v) {
    if (key == kBot || !b_->nodes[key].filled_above) return;
    const Gap& g = b_->nodes[key].gap;
    assert(top != kTop && g.open != kNoIndex);
    if (out_.x_rank[g.open] == out_.x_rank[v]) return;  // a wall of length zero in x
    Trapezoid t;
    t.left = VertexId(g.open);
    t.right = VertexId(v);
    t.bottom = edge_of(g.bottom);
    t.top = edge_of(g.top);
    t.bottom_end = edge_of(key);
    t.top_end = edge_of(top);
    if (b_->piece_index[g.piece] == kNoIndex) b_->piece_index[g.piece] = static_cast<std::uint32_t>(out_.monotone_pieces++);
    t.monotone_piece = b_->piece_index[g.piece];
    out_.trapezoids.push_back(t);
  }

  const bool merge_;
  Decomposition& out_;
  struct Buffers {
    std::vector<Node> nodes;
    std::vector<std::uint32_t> piece_index;  // gap piece id -> index among the emitted monotone pieces
    // step()'s lists, bottom to top: the keys of the edges arriving and leaving, and of the
    // boundary edges among them.
    std::vector<std::uint32_t> arriving, leaving, arriving_boundary, leaving_boundary;
  };
  detail::Kept<Buffers> b_;
};

// y of the support of edge e at x (doubles; output conversion).
double y_on(const Skeleton& a, std::uint32_t e, double x) {
  const Arrangement::Support& s = a.support(a.edges()[e].support);
  if (!s.is_arc()) {
    const Point p = s.a(), q = s.b();
    if (q.x == p.x) return p.y;
    return p.y + (x - p.x) / (q.x - p.x) * (q.y - p.y);
  }
  const double cx = s.circle()->cx_approx().mid(), cy = s.circle()->cy_approx().mid();
  const double r = std::sqrt(s.circle()->r2_approx().mid()), dx = x - cx;
  const double h = std::sqrt(std::fmax(0.0, (r - dx) * (r + dx)));
  return s.upper() ? cy + h : cy - h;
}

// Where the wall at vertex u meets edge e (e's end, when that end has u's x): the vertex it is, or
// kNoIndex; and the point as doubles. With x_rank (Decomposition::x_rank), x is compared by rank.
[[gnu::always_inline]] inline std::uint32_t wall_vertex(const Skeleton& a, std::uint32_t e, VertexId u, bool left_wall,
                          const std::uint32_t* x_rank = nullptr) {
  const Arrangement::Edge& x = a.edges()[e];
  const VertexId end = left_wall ? x.left : x.right;
  if (end == u) return end.index;
  const bool same_x = x_rank ? x_rank[end.index] == x_rank[u.index]
                             : compare_x(a.vertex(end).point, a.vertex(u).point) == Comparison::Equal;
  return same_x ? end.index : kNoIndex;
}

bool straight(const Skeleton& a, const Trapezoid& t) {
  return !a.support(a.edge(t.bottom).support).is_arc() && !a.support(a.edge(t.top).support).is_arc();
}

Point wall_point(const Skeleton& a, std::uint32_t e, VertexId u, bool left_wall) {
  const std::uint32_t w = wall_vertex(a, e, u, left_wall);
  if (w != kNoIndex) return a.vertex(VertexId(w)).point.approx();
  const double x = a.vertex(u).point.approx().x;
  return {x, y_on(a, e, x)};
}

}  // namespace

Result<Decomposition> decompose(const Arrangement& a, FillRule rule, const DecomposeOptions& options) {
  if (!a.closed())
    return Error{Error::Kind::Value,
                 "the curves do not form closed paths, so there is no filled region to decompose", "", 0};
  Decomposition d;
  d.rule = rule;
  // Progress: the vertices ranked, the edges classified, then the vertices swept.
  const std::size_t ne = a.number_of_edges(), nv = a.number_of_vertices();
  ProgressMeter meter(options.progress, "decompose", 2 * static_cast<std::uint64_t>(nv) + ne);
  d.x_rank = x_ranks(a);
  meter.update(nv);
  RegionSweep sweep(options.merge, d);
  sweep.reserve(ne, nv);
  std::vector<bool> face_filled(a.number_of_faces());
  for (std::size_t f = 0; f < a.number_of_faces(); ++f) face_filled[f] = is_filled(rule, a.faces()[f].winding);
  for (std::uint32_t e = 0; e < ne; ++e) {
    meter.update(nv + e);
    const bool above = face_filled[a.halfedge(HalfedgeId(2 * e)).face.index];
    const bool below = face_filled[a.halfedge(HalfedgeId(2 * e + 1)).face.index];
    sweep.add_edge(EdgeId(e), above != below, above);
  }
  std::vector<EdgeId> left, right;
  left.reserve(8);
  right.reserve(8);
  const Skeleton skeleton(a);
  const auto same = [&skeleton](EdgeId e1, EdgeId e2) { return same_support(skeleton, e1, e2); };
  for (std::uint32_t v = 0; v < nv; ++v) {
    meter.update(nv + ne + v);
    a.incident_edges(VertexId(v), left, right);
    const EdgeId b = left.empty() ? a.below(VertexId(v)) : EdgeId();
    sweep.step(v, left, right, b, same);
  }
  meter.finish();
  return d;
}

std::array<Point, 4> corners(const Arrangement& a, const Trapezoid& t) {
  std::array<Point, 4> c;
  for (int k = 0; k < 4; ++k) c[k] = wall_point(a, corner_edge(t, k).index, corner_wall(t, k), k == 0 || k == 3);
  return c;
}

std::optional<RootPoint> corner_point(const Arrangement& a, const Trapezoid& t, int k) {
  const std::uint32_t e = corner_edge(t, k).index;
  const VertexId u = corner_wall(t, k);
  const std::uint32_t w = wall_vertex(a, e, u, k == 0 || k == 3);
  if (w != kNoIndex) return a.vertex(VertexId(w)).point;
  const Arrangement::Support& s = a.support(a.edges()[e].support);
  if (!s.is_arc()) return point_on_line_at_x(s.a(), s.b(), a.vertex(u).point);
  return point_on_circle_at_x(*s.circle(), s.upper(), a.vertex(u).point);
}

namespace {

// Corner k of a piece as an exact end: its vertex, or its wall's x on the edge.
detail::AreaEnd corner_end(const Skeleton& a, const Trapezoid& t, int k) {
  const std::uint32_t e = corner_edge(t, k).index;
  const VertexId u = corner_wall(t, k);
  const std::uint32_t w = wall_vertex(a, e, u, k == 0 || k == 3);
  if (w != kNoIndex) return detail::AreaEnd{&a.vertex(VertexId(w)).point, nullptr, w};
  return detail::AreaEnd{&a.vertex(u).point, &a.support(a.edges()[e].support), u.index};
}

// The four sides of a piece, counterclockwise: bottom left to right, right wall up, top right to
// left, left wall down.
void trapezoid_sides(const Skeleton& a, const Trapezoid& t, const detail::AreaSideSink& sink) {
  const detail::AreaEnd c[4] = {corner_end(a, t, 0), corner_end(a, t, 1), corner_end(a, t, 2), corner_end(a, t, 3)};
  const Arrangement::Support& b = a.support(a.edge(t.bottom).support);
  const Arrangement::Support& u = a.support(a.edge(t.top).support);
  sink(detail::AreaSide{c[0], c[1], b.circle(), b.is_arc() && !b.upper()});  // lower halves: ccw left to right
  sink(detail::AreaSide{c[1], c[2], nullptr, false});
  sink(detail::AreaSide{c[2], c[3], u.circle(), u.is_arc() && u.upper()});  // upper halves: ccw right to left
  sink(detail::AreaSide{c[3], c[0], nullptr, false});
}

}  // namespace

double area(const Arrangement& a, const Trapezoid& t) {
  return detail::certified_area([&](const detail::AreaSideSink& sink) { trapezoid_sides(a, t, sink); });
}

double total_area(const Arrangement& a, const Decomposition& d) {
  // One exact sum over every piece's sides (from their exact corners), rounded once.
  detail::VertexWords words(a);
  return detail::certified_area(
      [&](const detail::AreaSideSink& sink) {
        for (const Trapezoid& t : d.trapezoids) trapezoid_sides(a, t, sink);
      },
      &words);
}

bool is_straight(const Arrangement& a, const Trapezoid& t) { return straight(a, t); }

namespace {

// Corners of pieces, shared: a vertex, or where the wall of vertex u meets the first boundary edge
// below u (slot 2u) or above u (slot 2u + 1); every piece beside that wall meets that same point
// there (were the edge to change at u's x, its end would be a vertex at that x).
class Corners {
 public:
  Corners(const Skeleton& a, const std::uint32_t* x_rank, Triangulation& out)
      : a_(a), x_rank_(x_rank), out_(out), nv_(static_cast<std::uint32_t>(a.number_of_vertices())) {
    b_->slot.assign(3 * a.number_of_vertices(), kNoIndex);
    b_->wall_edge.assign(2 * a.number_of_vertices(), kNoIndex);
    b_->exact_slot.assign(2 * a.number_of_vertices(), kNoIndex);
    b_->exact.clear();
  }
  // The corner where the wall of u meets edge e (below u unless top): keys 0 .. V-1 are vertices,
  // V + 2u (+1) the wall points below (above) u.
  std::uint32_t key(std::uint32_t e, VertexId u, bool left_wall, bool top) {
    const std::uint32_t w = wall_vertex(a_, e, u, left_wall, x_rank_);
    if (w != kNoIndex) return w;
    const std::uint32_t k = 2 * u.index + (top ? 1 : 0);
    b_->wall_edge[k] = e;
    return nv_ + k;
  }
  bool is_vertex(std::uint32_t key) const { return key < nv_; }
  // Its index in the output vertex array (the point as doubles, added on first use).
  std::uint32_t slot(std::uint32_t key) {
    std::uint32_t& s = b_->slot[key];
    if (s == kNoIndex) {
      s = static_cast<std::uint32_t>(out_.vertices.size());
      // (Written in place: a Point pushed from registers is stored in halves and reloaded whole, a
      // store-forwarding stall per corner.)
      Point& q = out_.vertices.emplace_back();
      if (is_vertex(key)) {
        q = a_.vertex(VertexId(key)).point.approx();
      } else {
        const VertexId u((key - nv_) / 2);
        q = wall_point(a_, b_->wall_edge[key - nv_], u, true);
      }
    }
    return s;
  }
  // Whether corner p lies strictly left of corner q (by the x of their vertices).
  bool x_less(std::uint32_t p, std::uint32_t q) const { return x_rank_[vertex_of(p)] < x_rank_[vertex_of(q)]; }
  // The orientation of three corners when two of them stand on one vertical line, from the ranks
  // and the order along the line, without geometry: with q.x == r.x == X, (q - p) x (r - p) is
  // (X - p.x)(r.y - q.y). nullopt when no two share an x, or their order along it is not known
  // combinatorially.
  std::optional<Orientation> vertical_orientation(std::uint32_t p, std::uint32_t q, std::uint32_t r) const {
    const std::uint32_t xp = x_rank_[vertex_of(p)], xq = x_rank_[vertex_of(q)], xr = x_rank_[vertex_of(r)];
    if (xp == xq && xq == xr) return Collinear;
    // Rotations keep the orientation: put the pair on one vertical line last.
    if (xq == xr) return turn(xp, xq, q, r);
    if (xr == xp) return turn(xq, xr, r, p);
    if (xp == xq) return turn(xr, xp, p, q);
    return std::nullopt;
  }
  // The exact point: the vertex itself, or (made on first use) the point of the edge's line at the
  // wall's x.
  // (Valid until the next make_exact: all of a predicate's corners are made first.)
  const RootPoint& exact(std::uint32_t key) const {
    return is_vertex(key) ? a_.vertex(VertexId(key)).point : b_->exact[b_->exact_slot[key - nv_]];
  }
  void make_exact(std::uint32_t key) {
    if (is_vertex(key)) return;
    std::uint32_t& i = b_->exact_slot[key - nv_];
    if (i != kNoIndex) return;
    const Arrangement::Support& s = a_.support(a_.edges()[b_->wall_edge[key - nv_]].support);
    i = static_cast<std::uint32_t>(b_->exact.size());
    b_->exact.push_back(point_on_line_at_x(s.a(), s.b(), a_.vertex(VertexId(vertex_of(key))).point));
  }

 private:
  std::uint32_t vertex_of(std::uint32_t key) const { return key < nv_ ? key : (key - nv_) / 2; }
  // The order of two corners on one vertical line, bottom to top: vertices with equal x are
  // numbered bottom to top (xy order), and the wall points of vertex u lie below u (2u) and above
  // it (2u + 1). 0 when it does not follow from the keys (a wall point against another vertex).
  int rise(std::uint32_t q, std::uint32_t r) const {
    const auto height = [this](std::uint32_t k) { return k < nv_ ? 3 * std::uint64_t{k} + 1 : 3 * std::uint64_t{(k - nv_) / 2} + ((k - nv_) % 2 ? 2 : 0); };
    const bool q_wall = q >= nv_, r_wall = r >= nv_;
    if ((q_wall || r_wall) && vertex_of(q) != vertex_of(r)) return 0;
    const std::uint64_t hq = height(q), hr = height(r);
    return hr > hq ? 1 : hr < hq ? -1 : 0;
  }
  // (X - p.x)(r.y - q.y) as a sign: xo the odd corner's rank, x the pair's.
  std::optional<Orientation> turn(std::uint32_t xo, std::uint32_t x, std::uint32_t q, std::uint32_t r) const {
    const int up = rise(q, r);
    if (up == 0) return q == r ? std::optional<Orientation>(Collinear) : std::nullopt;
    return (x > xo) == (up > 0) ? LeftTurn : RightTurn;
  }
  const Skeleton a_;
  const std::uint32_t* x_rank_;  // Decomposition::x_rank
  Triangulation& out_;
  std::uint32_t nv_;
  struct Buffers {
    std::vector<std::uint32_t> slot;        // per key: its index in the output vertices, or kNoIndex
    std::vector<std::uint32_t> wall_edge;   // per wall point: the edge it lies on
    std::vector<std::uint32_t> exact_slot;  // per wall point: its index in `exact`, or kNoIndex
    std::vector<RootPoint> exact;           // wall points needed exactly (few)
  };
  detail::Kept<Buffers> b_;

 public:
  Corners(const Corners&) = delete;
  Corners& operator=(const Corners&) = delete;
};

struct PieceCorners {
  std::uint32_t bl, br, tr, tl;
};

// Appends a triangle, written in place (an array built on the stack and copied whole stalls on store forwarding).
void push_triangle(std::vector<std::array<std::uint32_t, 3>>& out, std::uint32_t p, std::uint32_t q, std::uint32_t r) {
  std::array<std::uint32_t, 3>& t = out.emplace_back();
  t[0] = p;
  t[1] = q;
  t[2] = r;
}

void trapezoid_triangles(const PieceCorners& k, Corners& corners, Triangulation& out) {
  const PieceCorners c{corners.slot(k.bl), corners.slot(k.br), corners.slot(k.tr), corners.slot(k.tl)};
  if (c.bl != c.tl && c.br != c.tr) {
    push_triangle(out.triangles, c.bl, c.br, c.tr);
    push_triangle(out.triangles, c.bl, c.tr, c.tl);
  } else if (c.bl != c.tl) {
    push_triangle(out.triangles, c.bl, c.br, c.tl);
  } else if (c.br != c.tr) {
    push_triangle(out.triangles, c.bl, c.br, c.tr);
  }
}

// A corner key and its chain, in one word (a struct of a key and a bool is built on the stack
// field by field and copied whole: a store-forwarding stall per corner).
struct ChainCorner {
  std::uint64_t bits;
  static ChainCorner make(std::uint32_t k, bool upper) { return ChainCorner{k | (std::uint64_t{upper} << 32)}; }
  std::uint32_t k() const { return static_cast<std::uint32_t>(bits); }
  bool upper() const { return (bits >> 32) != 0; }
};
// The buffers of monotone_triangles, and of triangulate's counting sort of trapezoids by piece.
struct Scratch {
  std::vector<PieceCorners> run;  // the trapezoids of one piece, left to right (triangulate's)
  std::vector<std::uint32_t> lower, upper;  // the piece's chains
  std::vector<ChainCorner> merged, stack;    // the chains merged in xy order; the stack algorithm's stack
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<std::uint32_t> start, order, fill;
};

// The x-monotone polygon of consecutive pieces (left to right) by the stack algorithm (de Berg et
// al., ch. 3.3) with exact orientations. False (nothing emitted) when an orientation cannot be
// decided (irrational corner).
bool monotone_triangles(const std::vector<PieceCorners>& run, Corners& corners, Scratch& sc, Triangulation& out) {
  // The chains: corners that are vertices, plus the four corners of the outer walls; the other
  // wall points lie inside chain edges.
  std::vector<std::uint32_t>& lower = sc.lower;
  std::vector<std::uint32_t>& upper = sc.upper;
  lower.clear();
  upper.clear();
  const auto add = [&](std::vector<std::uint32_t>& chain, std::uint32_t k, bool keep) {
    if ((keep || corners.is_vertex(k)) && (chain.empty() || chain.back() != k)) chain.push_back(k);
  };
  for (std::size_t i = 0; i < run.size(); ++i) {
    add(lower, run[i].bl, i == 0);
    add(lower, run[i].br, i + 1 == run.size());
    add(upper, run[i].tl, i == 0);
    add(upper, run[i].tr, i + 1 == run.size());
  }
  // Merge into xy order; a corner on both chains (a pointy end) once. At equal x the lower chain's
  // corners lie below the upper chain's (the piece is between them), so only x is compared: the
  // x of the corner's wall vertex, an arrangement vertex (no exact y of a wall point needed).
  std::vector<ChainCorner>& merged = sc.merged;
  merged.clear();
  std::size_t i = 0, j = 0;
  while (i < lower.size() || j < upper.size()) {
    if (i < lower.size() && j < upper.size() && lower[i] == upper[j]) {
      merged.push_back(ChainCorner::make(lower[i++], false));
      ++j;
    } else if (i == lower.size() || (j < upper.size() && corners.x_less(upper[j], lower[i]))) {
      merged.push_back(ChainCorner::make(upper[j++], true));
    } else {
      merged.push_back(ChainCorner::make(lower[i++], false));
    }
  }
  if (merged.size() < 3) return true;
  std::vector<std::array<std::uint32_t, 3>>& tris = sc.tris;
  tris.clear();
  bool ok = true;
  const auto orient = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
    if (const std::optional<Orientation> v = corners.vertical_orientation(p, q, r)) return *v;
    for (const std::uint32_t k : {p, q, r})
      if (!corners.is_vertex(k)) corners.make_exact(k);
    const std::optional<Orientation> o = orientation(corners.exact(p), corners.exact(q), corners.exact(r));
    if (!o) ok = false;
    return o.value_or(Collinear);
  };
  const auto emit = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
    const Orientation o = orient(p, q, r);
    if (o == LeftTurn) push_triangle(tris, p, q, r);
    else if (o == RightTurn) push_triangle(tris, p, r, q);
  };  // (corner keys; mapped to output slots once the whole piece succeeded)
  std::vector<ChainCorner>& stack = sc.stack;
  stack.assign({merged[0], merged[1]});
  for (std::size_t k = 2; k + 1 < merged.size() && ok; ++k) {
    if (merged[k].upper() != stack.back().upper()) {
      for (std::size_t s = stack.size() - 1; s > 0; --s) emit(merged[k].k(), stack[s].k(), stack[s - 1].k());
      const ChainCorner prev = merged[k - 1];
      stack.assign({prev, merged[k]});
    } else {
      ChainCorner v = stack.back();
      stack.pop_back();
      while (!stack.empty()) {
        const Orientation o = orient(stack.back().k(), v.k(), merged[k].k());
        if (merged[k].upper() ? o != RightTurn : o != LeftTurn) break;
        // (its orientation is o, just decided: not tested again)
        if (o == LeftTurn) push_triangle(tris, stack.back().k(), v.k(), merged[k].k());
        else push_triangle(tris, stack.back().k(), merged[k].k(), v.k());
        v = stack.back();
        stack.pop_back();
      }
      stack.push_back(v);
      stack.push_back(merged[k]);
    }
  }
  for (std::size_t s = stack.size() - 1; s > 0 && ok; --s) emit(merged.back().k(), stack[s].k(), stack[s - 1].k());
  if (!ok) return false;
  for (const auto& t : tris) push_triangle(out.triangles, corners.slot(t[0]), corners.slot(t[1]), corners.slot(t[2]));
  return true;
}

}  // namespace

namespace {

Result<Triangulation> triangulate_skeleton(const Skeleton& a, const Decomposition& d, TriangleMethod method) {
  for (std::size_t k = 0; k < d.trapezoids.size(); ++k)
    if (!straight(a, d.trapezoids[k]))
      return Error{Error::Kind::Unsupported,
                   "the filled region has a side on a circular arc (trapezoid " + std::to_string(k) +
                       "): triangles need straight edges (flatten the arcs)",
                   "", 0};
  Triangulation out;
  std::vector<std::uint32_t> own_rank;
  if (d.x_rank.size() != a.number_of_vertices()) own_rank = x_ranks(a);
  Corners corners(a, own_rank.empty() ? d.x_rank.data() : own_rank.data(), out);
  out.triangles.reserve(2 * d.trapezoids.size());
  out.vertices.reserve(a.number_of_vertices() + d.trapezoids.size());
  const auto corners_of = [&](const Trapezoid& t) {
    std::uint32_t k[4];
    for (int i = 0; i < 4; ++i) k[i] = corners.key(corner_edge(t, i).index, corner_wall(t, i), i == 0 || i == 3, i >= 2);
    return PieceCorners{k[0], k[1], k[2], k[3]};
  };
  if (method == TriangleMethod::Trapezoids) {
    for (const Trapezoid& t : d.trapezoids) trapezoid_triangles(corners_of(t), corners, out);
    return out;
  }
  // The trapezoids of each x-monotone piece, in order (the sweep emits each piece's trapezoids left
  // to right): a counting sort by piece.
  detail::Kept<Scratch> scratch;
  scratch->run.reserve(16);  // (room for typical pieces: the first ones do not grow the buffers)
  for (std::vector<std::uint32_t>* v : {&scratch->lower, &scratch->upper}) v->reserve(32);
  for (std::vector<ChainCorner>* v : {&scratch->merged, &scratch->stack}) v->reserve(64);
  scratch->tris.reserve(64);
  std::vector<std::uint32_t>& start = scratch->start;
  std::vector<std::uint32_t>& order = scratch->order;
  std::vector<std::uint32_t>& fill = scratch->fill;
  start.assign(d.monotone_pieces + 1, 0);
  order.resize(d.trapezoids.size());
  for (const Trapezoid& t : d.trapezoids) ++start[t.monotone_piece + 1];
  for (std::size_t p = 0; p < d.monotone_pieces; ++p) start[p + 1] += start[p];
  fill.assign(start.begin(), start.end() - 1);
  for (std::uint32_t k = 0; k < d.trapezoids.size(); ++k) order[fill[d.trapezoids[k].monotone_piece]++] = k;
  std::vector<PieceCorners>& run = scratch->run;
  for (std::size_t p = 0; p < d.monotone_pieces; ++p) {
    run.clear();
    for (std::uint32_t i = start[p]; i < start[p + 1]; ++i) run.push_back(corners_of(d.trapezoids[order[i]]));
    if (!monotone_triangles(run, corners, *scratch, out)) {
      ++out.fallback_pieces;
      for (const PieceCorners& c : run) trapezoid_triangles(c, corners, out);
    }
  }
  return out;
}

}  // namespace

Result<Triangulation> triangulate(const Arrangement& a, const Decomposition& d, TriangleMethod method) {
  return triangulate_skeleton(a, d, method);
}

// The decomposition done during the arrangement's sweep: each edge's winding numbers follow from
// the edge below it as it opens, so the region sweep needs no faces, and no DCEL is built. It
// keeps the vertices, the edges (numbered in the sweep's opening order) and their supports, what
// corners and triangles are made from.
class SweepDecomposer final : public SweepVisitor {
 public:
  static Result<Triangulation> run(const std::vector<CurveRecord>& records, FillRule rule, TriangleMethod method,
                                   const DecomposeOptions& options) {
    detail::Kept<Buffers> b;
    {
      ProgressMeter meter(options.progress, "pieces", records.size());
      make_subcurves(records, b->input, &meter);
      meter.finish();
    }
    {
      ProgressMeter meter(options.progress, "sort", 1);
      if (b->input.subcurves.size() >= 4096) sort_subcurves(b->input.subcurves);  // (as build_arrangement does)
      meter.finish();
    }
    make_supports(b->input.subcurves, b->supports, nullptr);  // (the subcurves own the circles)
    // The decomposition's arrays are the thread's kept ones, moved in and (emptied) back out.
    Decomposition d;
    d.rule = rule;
    d.x_rank = std::move(b->x_rank);
    d.trapezoids = std::move(b->trapezoids);
    bool closed = false;
    {
      SweepDecomposer visitor(rule, options.merge, d, *b, 4 * b->input.subcurves.size() + 2);
      sweep(b->input.subcurves, visitor, options.progress);
      closed = visitor.closed_;
    }
    std::optional<Result<Triangulation>> t;
    if (closed) {
      ProgressMeter meter(options.progress, "triangles", 1);
      t = triangulate_skeleton(Skeleton(b->vertices, b->edges, b->supports), d, method);
      if (*t) meter.finish();
    }
    b->x_rank = std::move(d.x_rank);
    b->trapezoids = std::move(d.trapezoids);
    if (!closed)
      return Error{Error::Kind::Value,
                   "the curves do not form closed paths, so there is no filled region to decompose", "", 0};
    return std::move(*t);
  }

  void event(const SweepEvent& ev) override {
    // Decomposition::x_rank as the vertices arrive (x_ranks() does the same after a build).
    d_.x_rank.push_back(b_.vertices.empty() ? 0 : d_.x_rank.back() + (same_x(b_.vertices.back().point, ev.point) ? 0 : 1));
    b_.vertices.push_back(Arrangement::Vertex{ev.point, HalfedgeId(), EdgeId()});
    if (!closed_) return;
    int in = 0;
    for (const SweepEdge& x : ev.arriving) {
      b_.edges[x.id.index].right = ev.vertex;
      in += b_.crossing[x.id.index];
    }
    // The winding number right below the edges leaving the vertex.
    int w = !ev.arriving.empty() ? b_.winding_above[ev.arriving.front().id.index] - b_.crossing[ev.arriving.front().id.index]
            : ev.below.valid()   ? b_.winding_above[ev.below.index]
                                 : 0;
    int out = 0;
    for (const SweepEdge& x : ev.leaving) {
      assert(x.id.index == b_.edges.size());
      Arrangement::Edge& e = b_.edges.emplace_back();
      e.left = ev.vertex;
      e.support = x.support;
      const int crossing = crossing_number(x.curves);
      const bool filled_below = is_filled(rule_, w);
      w += crossing;
      const bool filled_above = is_filled(rule_, w);
      b_.crossing.push_back(crossing);
      b_.winding_above.push_back(w);
      regions_.add_edge(x.id, filled_above != filled_below, filled_above);
      out += crossing;
    }
    if (in != out) {  // curve ends that do not pair up at v: no winding numbers from here on
      closed_ = false;
      return;
    }
    const Skeleton skeleton(b_.vertices, b_.edges, b_.supports);
    const auto same = [&skeleton](EdgeId e1, EdgeId e2) { return same_support(skeleton, e1, e2); };
    regions_.step(ev.vertex.index, ev.arriving, ev.leaving, ev.below, same);
  }

 private:
  // What run() keeps per thread between calls (thread_work.hpp).
  struct Buffers {
    Subcurves input;
    BigVector<Arrangement::Vertex> vertices;
    BigVector<Arrangement::Edge> edges;  // opening order; right ends set as they arrive
    BigVector<Arrangement::Support> supports;
    std::vector<std::uint32_t> x_rank;
    std::vector<Trapezoid> trapezoids;
    std::vector<int> crossing, winding_above;  // per edge
  };

  SweepDecomposer(FillRule rule, bool merge, Decomposition& d, Buffers& b, std::size_t guess)
      : rule_(rule), d_(d), b_(b), regions_(merge, d) {
    b_.vertices.reserve(guess);
    b_.edges.reserve(guess);
    d_.x_rank.reserve(guess);
    b_.crossing.reserve(guess);
    b_.winding_above.reserve(guess);
    regions_.reserve(guess, guess);
  }

  const FillRule rule_;
  Decomposition& d_;
  Buffers& b_;
  RegionSweep regions_;
  bool closed_ = true;
};

Result<Triangulation> triangulate(const std::vector<CurveRecord>& records, FillRule rule, TriangleMethod method,
                                  const DecomposeOptions& options) {
  if (auto e = check_records(records)) return *e;
  return SweepDecomposer::run(records, rule, method, options);
}

double total_area(const Triangulation& t) {
  double sum = 0;
  for (const auto& tri : t.triangles) {
    const Point p = t.vertices[tri[0]], q = t.vertices[tri[1]], r = t.vertices[tri[2]];
    sum += 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  return sum;
}

}  // namespace arcsweep
