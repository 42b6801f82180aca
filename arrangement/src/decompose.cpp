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

constexpr std::uint32_t kNone = 0xffffffffu;

// Whether edges e1 and e2, which both pass through one vertex, lie on one line or circle half.
// Two lines through a common point are one line exactly when their directions are parallel: one
// cross product instead of two orientations.
bool same_support(const Arrangement& a, std::uint32_t e1, std::uint32_t e2) {
  const std::uint32_t s1 = a.edges()[e1].support, s2 = a.edges()[e2].support;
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
std::vector<std::uint32_t> x_ranks(const Arrangement& a) {
  std::vector<std::uint32_t> rank(a.number_of_vertices());
  std::uint32_t r = 0;
  for (std::size_t v = 1; v < rank.size(); ++v) {
    r += same_x(a.vertices()[v - 1].point, a.vertices()[v].point) ? 0 : 1;
    rank[v] = r;
  }
  return rank;
}

// The sweep over the boundary edges. Status lines are doubly linked lists over keys: kBot and kTop
// (sentinels) and edge e as e + 2. One list holds all edges (to place vertices that have no edge
// to their left, from the edge right below them), one the boundary edges only. A gap is keyed by
// the boundary edge below it (kBot for the lowest). What drives it (the DCEL's vertices in order,
// or the arrangement's sweep itself) adds each edge before the step at its left vertex.
class RegionSweep {
 public:
  static constexpr std::uint32_t kBot = 0, kTop = 1;

  struct Buffers;  // its lists (below), kept by the caller
  RegionSweep(bool merge, Decomposition& out, Buffers& b) : merge_(merge), out_(out), kept_(b) {
    swap_lists();  // (members, not references: the steps read them directly)
    nodes_.assign(2, Node{});
    nodes_[kBot].up = nodes_[kBot].bup = kTop;
    nodes_[kTop].down = nodes_[kTop].bdown = kBot;
    for (std::vector<std::uint32_t>* l : {&piece_index_, &L_, &R_, &LB_, &RB_}) l->clear();
  }
  ~RegionSweep() { swap_lists(); }
  RegionSweep(const RegionSweep&) = delete;
  RegionSweep& operator=(const RegionSweep&) = delete;

  void reserve(std::size_t edges, std::size_t vertices) {
    nodes_.reserve(edges + 2);
    // About one piece per vertex (walls from every vertex).
    out_.trapezoids.reserve(vertices);
  }
  // Edge e: whether it is a boundary edge (filled on one side only), whether its upper side is.
  void add_edge(std::uint32_t e, bool boundary, bool filled_above) {
    const std::uint32_t k = e + 2;
    if (k == nodes_.size()) nodes_.emplace_back();  // (edges arrive in order during the sweep)
    else if (k > nodes_.size()) nodes_.resize(k + 1);
    nodes_[k].boundary = boundary;
    nodes_[k].filled_above = filled_above;
    out_.boundary_edges += boundary;
  }

  // Vertex v with the edges arriving from the left and those leaving to the right (each bottom to
  // top; edge ids, read by edge_index), and, when none arrive, the edge right below v (kNone for
  // none). same(e1, e2): whether two edges through v lie on one line or circle half.
  template <class Left, class Right, class Same>
  void step(std::uint32_t v, const Left& left, const Right& right, std::uint32_t below_edge, const Same& same) {
    if (left.end() - left.begin() == 1 && right.end() - right.begin() == 1 &&
        pass_through(v, edge_index(*left.begin()) + 2, edge_index(*right.begin()) + 2, same))
      return;
    // The full status line.
    L_.clear();
    R_.clear();
    for (const auto& e : left) L_.push_back(edge_index(e) + 2);
    for (const auto& e : right) R_.push_back(edge_index(e) + 2);
    std::uint32_t below, above;
    if (!L_.empty()) {
      below = nodes_[L_.front()].down;
      above = nodes_[L_.back()].up;
#ifndef NDEBUG
      for (std::size_t i = 0; i + 1 < L_.size(); ++i) assert(nodes_[L_[i]].up == L_[i + 1]);
#endif
    } else {
      below = below_edge == kNone ? kBot : below_edge + 2;
      above = nodes_[below].up;
    }
    link<&Node::up, &Node::down>(below, R_, above);

    // The boundary status line.
    LB_.clear();
    RB_.clear();
    for (const std::uint32_t e : L_)
      if (nodes_[e].boundary) LB_.push_back(e);
    for (const std::uint32_t e : R_)
      if (nodes_[e].boundary) RB_.push_back(e);
    if (LB_.empty() && RB_.empty()) return;
    ++out_.walls;
    std::uint32_t bbelow;
    if (!LB_.empty()) {
      bbelow = nodes_[LB_.front()].bdown;
    } else {
      bbelow = below;
      while (bbelow != kBot && !nodes_[bbelow].boundary) {
        bbelow = nodes_[bbelow].down;
        ++out_.locate_steps;
      }
    }
    const std::uint32_t babove = LB_.empty() ? nodes_[bbelow].bup : nodes_[LB_.back()].bup;

    if (LB_.empty()) {  // v splits the gap it lies in
      close(bbelow, babove, v);
      link<&Node::bup, &Node::bdown>(bbelow, RB_, babove);
      open(bbelow, RB_.front(), v, new_piece());
      for (std::size_t i = 0; i + 1 < RB_.size(); ++i) open(RB_[i], RB_[i + 1], v, new_piece());
      open(RB_.back(), babove, v, new_piece());
      return;
    }
    if (RB_.empty()) {  // the gaps around v's left edges end; one gap goes on
      close(bbelow, LB_.front(), v);
      for (std::size_t i = 0; i + 1 < LB_.size(); ++i) close(LB_[i], LB_[i + 1], v);
      close(LB_.back(), babove, v);
      link<&Node::bup, &Node::bdown>(bbelow, RB_, babove);
      open(bbelow, babove, v, new_piece());
      return;
    }
    // Edges on both sides. The lowest and highest gaps go on through v when their curve at v goes
    // on along the same support. Either way they stay in their x-monotone pieces: the two curves
    // beside each of those walls lie on opposite sides of v, so v is not pointy towards them.
    const bool lower_on = merge_ && same(LB_.front() - 2, RB_.front() - 2);
    // (one boundary edge on each side, the common case: the same pair)
    const bool upper_on = LB_.size() == 1 && RB_.size() == 1 ? lower_on
                                                              : merge_ && same(LB_.back() - 2, RB_.back() - 2);
    std::uint32_t lower_piece = kNone, upper_piece = kNone;
    if (!lower_on) {
      close(bbelow, LB_.front(), v);
      lower_piece = nodes_[bbelow].gap.piece;
    }
    for (std::size_t i = 0; i + 1 < LB_.size(); ++i) close(LB_[i], LB_[i + 1], v);
    const Gap upper_gap = nodes_[LB_.back()].gap;
    if (!upper_on) {
      close(LB_.back(), babove, v);
      upper_piece = upper_gap.piece;
    }
    link<&Node::bup, &Node::bdown>(bbelow, RB_, babove);
    if (!lower_on) open(bbelow, RB_.front(), v, lower_piece);
    for (std::size_t i = 0; i + 1 < RB_.size(); ++i) open(RB_[i], RB_[i + 1], v, new_piece());
    if (upper_on) {
      nodes_[RB_.back()].gap = upper_gap;
    } else {
      open(RB_.back(), babove, v, upper_piece);
    }
  }

 private:
  struct Gap {
    std::uint32_t open = kNone;  // the vertex whose wall is its left side
    std::uint32_t bottom = kNone, top = kNone;  // its curves at that wall (keys)
    std::uint32_t piece = kNone;  // its x-monotone piece (walls only at pointy vertices)
  };
  // Per key: its neighbours in both status lines, the gap above it, and its sides.
  struct Node {
    std::uint32_t up = kNone, down = kNone, bup = kNone, bdown = kNone;
    Gap gap;
    bool boundary = false, filled_above = false;
  };

  // The common vertex of a path: one boundary edge l arriving, one boundary edge r leaving. What
  // step() does then, without its lists: r takes l's place in both status lines, and the gaps
  // below and above close and reopen at v's wall (or go on through v when r continues l's
  // support). False (nothing done) when l or r is not a boundary edge.
  template <class Same>
  bool pass_through(std::uint32_t v, std::uint32_t l, std::uint32_t r, const Same& same) {
    if (!nodes_[l].boundary || !nodes_[r].boundary) return false;
    const std::uint32_t below = nodes_[l].down, above = nodes_[l].up;
    const std::uint32_t bbelow = nodes_[l].bdown, babove = nodes_[l].bup;
    nodes_[r].down = below;
    nodes_[r].up = above;
    nodes_[below].up = r;
    nodes_[above].down = r;
    ++out_.walls;
    const Gap upper_gap = nodes_[l].gap;
    const bool on = merge_ && same(l - 2, r - 2);
    if (!on) {
      close(bbelow, l, v);
      close(l, babove, v);
    }
    nodes_[r].bdown = bbelow;
    nodes_[r].bup = babove;
    nodes_[bbelow].bup = r;
    nodes_[babove].bdown = r;
    if (on) {
      nodes_[r].gap = upper_gap;
    } else {
      open(bbelow, r, v, nodes_[bbelow].gap.piece);
      open(r, babove, v, upper_gap.piece);
    }
    return true;
  }

  static std::uint32_t edge_index(EdgeId e) { return e.index; }
  static std::uint32_t edge_index(std::uint32_t e) { return e; }
  static std::uint32_t edge_index(const SweepVisitor::Opened& o) { return o.edge; }

  template <std::uint32_t Node::*Up, std::uint32_t Node::*Down>
  void link(std::uint32_t below, const std::vector<std::uint32_t>& chain, std::uint32_t above) {
    std::uint32_t prev = below;
    for (const std::uint32_t e : chain) {
      nodes_[e].*Down = prev;
      nodes_[prev].*Up = e;
      prev = e;
    }
    nodes_[prev].*Up = above;
    nodes_[above].*Down = prev;
  }

  std::uint32_t new_piece() {
    piece_index_.push_back(kNone);
    return static_cast<std::uint32_t>(piece_index_.size() - 1);
  }

  void open(std::uint32_t key, std::uint32_t top, std::uint32_t v, std::uint32_t piece) {
    nodes_[key].gap = Gap{v, key == kBot ? kNone : key, top, piece};
  }

  // The gap keyed `key` ends at the wall of v, under `top`.
  void close(std::uint32_t key, std::uint32_t top, std::uint32_t v) {
    if (key == kBot || !nodes_[key].filled_above) return;
    const Gap& g = nodes_[key].gap;
    assert(top != kTop && g.open != kNone);
    if (out_.x_rank[g.open] == out_.x_rank[v]) return;  // a wall of length zero in x
    Trapezoid t;
    t.left = VertexId(g.open);
    t.right = VertexId(v);
    t.bottom = EdgeId(g.bottom - 2);
    t.top = EdgeId(g.top - 2);
    t.bottom_end = EdgeId(key - 2);
    t.top_end = EdgeId(top - 2);
    if (piece_index_[g.piece] == kNone) piece_index_[g.piece] = static_cast<std::uint32_t>(out_.monotone_pieces++);
    t.piece = piece_index_[g.piece];
    out_.trapezoids.push_back(t);
  }

  void swap_lists() {
    nodes_.swap(kept_.nodes);
    piece_index_.swap(kept_.piece_index);
    L_.swap(kept_.L);
    R_.swap(kept_.R);
    LB_.swap(kept_.LB);
    RB_.swap(kept_.RB);
  }

  const bool merge_;
  Decomposition& out_;
  Buffers& kept_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> piece_index_;  // piece id -> index among the emitted ones
  std::vector<std::uint32_t> L_, R_, LB_, RB_;

 public:
  struct Buffers {
    Buffers() {
      for (std::vector<std::uint32_t>* l : {&L, &R, &LB, &RB}) l->reserve(8);
      piece_index.reserve(16);  // (a path of an SVG has a few; grown by copies from 1 it cost 4 each)
    }
    std::vector<Node> nodes;
    std::vector<std::uint32_t> piece_index, L, R, LB, RB;
    void trim() {
      detail::release_if_large(nodes);
      for (std::vector<std::uint32_t>* l : {&piece_index, &L, &R, &LB, &RB}) detail::release_if_large(*l);
    }
  };
};

// y of the support of edge e at x (doubles; output conversion).
double y_on(const Arrangement& a, std::uint32_t e, double x) {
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
// kNone; and the point as doubles. With x_rank (Decomposition::x_rank), x is compared by rank.
[[gnu::always_inline]] inline std::uint32_t wall_vertex(const Arrangement& a, std::uint32_t e, VertexId u, bool left_wall,
                          const std::uint32_t* x_rank = nullptr) {
  const Arrangement::Edge& x = a.edges()[e];
  const VertexId end = left_wall ? x.left : x.right;
  if (end == u) return end.index;
  const bool same_x = x_rank ? x_rank[end.index] == x_rank[u.index]
                             : compare_x(a.vertex(end).point, a.vertex(u).point) == Comparison::Equal;
  return same_x ? end.index : kNone;
}

Point wall_point(const Arrangement& a, std::uint32_t e, VertexId u, bool left_wall) {
  const std::uint32_t w = wall_vertex(a, e, u, left_wall);
  if (w != kNone) return a.vertex(VertexId(w)).point.approx();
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
  const detail::ThreadWork<RegionSweep::Buffers> buffers;
  RegionSweep sweep(options.merge, d, *buffers);
  sweep.reserve(ne, nv);
  std::vector<bool> face_filled(a.number_of_faces());
  for (std::size_t f = 0; f < a.number_of_faces(); ++f) face_filled[f] = is_filled(rule, a.faces()[f].winding);
  for (std::uint32_t e = 0; e < ne; ++e) {
    meter.update(nv + e);
    const bool above = face_filled[a.halfedge(HalfedgeId(2 * e)).face.index];
    const bool below = face_filled[a.halfedge(HalfedgeId(2 * e + 1)).face.index];
    sweep.add_edge(e, above != below, above);
  }
  std::vector<EdgeId> left, right;
  left.reserve(8);
  right.reserve(8);
  const auto same = [&a](std::uint32_t e1, std::uint32_t e2) { return same_support(a, e1, e2); };
  for (std::uint32_t v = 0; v < nv; ++v) {
    meter.update(nv + ne + v);
    a.incident_edges(VertexId(v), left, right);
    const EdgeId b = left.empty() ? a.below(VertexId(v)) : EdgeId();
    sweep.step(v, left, right, b.valid() ? b.index : kNone, same);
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
  if (w != kNone) return a.vertex(VertexId(w)).point;
  const Arrangement::Support& s = a.support(a.edges()[e].support);
  if (!s.is_arc()) return point_on_line_at_x(s.a(), s.b(), a.vertex(u).point);
  return point_on_circle_at_x(*s.circle(), s.upper(), a.vertex(u).point);
}

namespace {

// Corner k of a piece as an exact end: its vertex, or its wall's x on the edge.
detail::AreaEnd corner_end(const Arrangement& a, const Trapezoid& t, int k) {
  const std::uint32_t e = corner_edge(t, k).index;
  const VertexId u = corner_wall(t, k);
  const std::uint32_t w = wall_vertex(a, e, u, k == 0 || k == 3);
  if (w != kNone) return detail::AreaEnd{&a.vertex(VertexId(w)).point, nullptr, w};
  return detail::AreaEnd{&a.vertex(u).point, &a.support(a.edges()[e].support), u.index};
}

// The four sides of a piece, counterclockwise: bottom left to right, right wall up, top right to
// left, left wall down.
void trapezoid_sides(const Arrangement& a, const Trapezoid& t, const detail::AreaSideSink& sink) {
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

bool is_straight(const Arrangement& a, const Trapezoid& t) {
  return !a.support(a.edge(t.bottom).support).is_arc() && !a.support(a.edge(t.top).support).is_arc();
}

namespace {

// Corners of pieces, shared: a vertex, or where the wall of vertex u meets the first boundary edge
// below u (slot 2u) or above u (slot 2u + 1); every piece beside that wall meets that same point
// there (were the edge to change at u's x, its end would be a vertex at that x).
class Corners {
 public:
  // Its tables live in `buffers` (refilled here).
  struct Buffers {
    std::vector<std::uint32_t> slot, wall_edge, exact_slot;
    std::vector<RootPoint> exact;
    void trim() {
      for (std::vector<std::uint32_t>* v : {&slot, &wall_edge, &exact_slot}) detail::release_if_large(*v);
      detail::release_if_large(exact);
    }
  };
  Corners(const Arrangement& a, const std::uint32_t* x_rank, Triangulation& out, Buffers& buffers)
      : a_(a), x_rank_(x_rank), out_(out), nv_(static_cast<std::uint32_t>(a.number_of_vertices())), kept_(buffers) {
    swap_tables();  // (members, not references; swapped back by the destructor)
    slot_.assign(3 * a.number_of_vertices(), kNone);
    wall_edge_.assign(2 * a.number_of_vertices(), kNone);
    exact_slot_.assign(2 * a.number_of_vertices(), kNone);
    exact_.clear();
  }
  // The corner where the wall of u meets edge e (below u unless top): keys 0 .. V-1 are vertices,
  // V + 2u (+1) the wall points below (above) u.
  std::uint32_t key(std::uint32_t e, VertexId u, bool left_wall, bool top) {
    const std::uint32_t w = wall_vertex(a_, e, u, left_wall, x_rank_);
    if (w != kNone) return w;
    const std::uint32_t k = 2 * u.index + (top ? 1 : 0);
    wall_edge_[k] = e;
    return nv_ + k;
  }
  bool is_vertex(std::uint32_t key) const { return key < nv_; }
  // Its index in the output vertex array (the point as doubles, added on first use).
  std::uint32_t slot(std::uint32_t key) {
    std::uint32_t& s = slot_[key];
    if (s == kNone) {
      s = static_cast<std::uint32_t>(out_.vertices.size());
      // (Written in place: a Point pushed from registers is stored in halves and reloaded whole, a
      // store-forwarding stall per corner.)
      Point& q = out_.vertices.emplace_back();
      if (is_vertex(key)) {
        q = a_.vertex(VertexId(key)).point.approx();
      } else {
        const VertexId u((key - nv_) / 2);
        q = wall_point(a_, wall_edge_[key - nv_], u, true);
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
    return is_vertex(key) ? a_.vertex(VertexId(key)).point : exact_[exact_slot_[key - nv_]];
  }
  void make_exact(std::uint32_t key) {
    if (is_vertex(key)) return;
    std::uint32_t& i = exact_slot_[key - nv_];
    if (i != kNone) return;
    const Arrangement::Support& s = a_.support(a_.edges()[wall_edge_[key - nv_]].support);
    i = static_cast<std::uint32_t>(exact_.size());
    exact_.push_back(point_on_line_at_x(s.a(), s.b(), a_.vertex(VertexId(vertex_of(key))).point));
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
  const Arrangement& a_;
  const std::uint32_t* x_rank_;  // Decomposition::x_rank
  Triangulation& out_;
  std::uint32_t nv_;
  void swap_tables() {
    slot_.swap(kept_.slot);
    wall_edge_.swap(kept_.wall_edge);
    exact_slot_.swap(kept_.exact_slot);
    exact_.swap(kept_.exact);
  }
  Buffers& kept_;
  std::vector<std::uint32_t> slot_, wall_edge_;
  std::vector<std::uint32_t> exact_slot_;  // per wall point: its index in exact_, or kNone
  std::vector<RootPoint> exact_;           // wall points needed exactly (few)

 public:
  ~Corners() { swap_tables(); }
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
struct V {
  std::uint64_t bits;
  static V make(std::uint32_t k, bool upper) { return V{k | (std::uint64_t{upper} << 32)}; }
  std::uint32_t k() const { return static_cast<std::uint32_t>(bits); }
  bool upper() const { return (bits >> 32) != 0; }
};
// Reused buffers of monotone_triangles.
struct Scratch {
  Scratch() {  // room for typical pieces, so that the first ones do not grow the buffers
    run.reserve(16);
    lower.reserve(32);
    upper.reserve(32);
    u.reserve(64);
    st.reserve(64);
    tris.reserve(64);
  }
  std::vector<PieceCorners> run;  // the trapezoids of one piece, left to right (triangulate's)
  std::vector<std::uint32_t> lower, upper;
  std::vector<V> u, st;
  std::vector<std::array<std::uint32_t, 3>> tris;
};

// What triangulate() keeps per thread between calls (thread_work.hpp).
struct TriangulateWork {
  Scratch scratch;
  Corners::Buffers corners;
  std::vector<std::uint32_t> start, order, fill;  // the counting sort of trapezoids by piece
  void trim() {
    detail::release_if_large(scratch.run);
    for (std::vector<std::uint32_t>* v : {&scratch.lower, &scratch.upper, &start, &order, &fill})
      detail::release_if_large(*v);
    detail::release_if_large(scratch.u);
    detail::release_if_large(scratch.st);
    detail::release_if_large(scratch.tris);
    corners.trim();
  }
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
  std::vector<V>& u = sc.u;
  u.clear();
  std::size_t i = 0, j = 0;
  while (i < lower.size() || j < upper.size()) {
    if (i < lower.size() && j < upper.size() && lower[i] == upper[j]) {
      u.push_back(V::make(lower[i++], false));
      ++j;
    } else if (i == lower.size() || (j < upper.size() && corners.x_less(upper[j], lower[i]))) {
      u.push_back(V::make(upper[j++], true));
    } else {
      u.push_back(V::make(lower[i++], false));
    }
  }
  if (u.size() < 3) return true;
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
  std::vector<V>& st = sc.st;
  st.assign({u[0], u[1]});
  for (std::size_t k = 2; k + 1 < u.size() && ok; ++k) {
    if (u[k].upper() != st.back().upper()) {
      for (std::size_t s = st.size() - 1; s > 0; --s) emit(u[k].k(), st[s].k(), st[s - 1].k());
      const V prev = u[k - 1];
      st.assign({prev, u[k]});
    } else {
      V v = st.back();
      st.pop_back();
      while (!st.empty()) {
        const Orientation o = orient(st.back().k(), v.k(), u[k].k());
        if (u[k].upper() ? o != RightTurn : o != LeftTurn) break;
        // (its orientation is o, just decided: not tested again)
        if (o == LeftTurn) push_triangle(tris, st.back().k(), v.k(), u[k].k());
        else push_triangle(tris, st.back().k(), u[k].k(), v.k());
        v = st.back();
        st.pop_back();
      }
      st.push_back(v);
      st.push_back(u[k]);
    }
  }
  for (std::size_t s = st.size() - 1; s > 0 && ok; --s) emit(u.back().k(), st[s].k(), st[s - 1].k());
  if (!ok) return false;
  for (const auto& t : tris) push_triangle(out.triangles, corners.slot(t[0]), corners.slot(t[1]), corners.slot(t[2]));
  return true;
}

}  // namespace

Result<Triangulation> triangulate(const Arrangement& a, const Decomposition& d, TriangleMethod method) {
  for (std::size_t k = 0; k < d.trapezoids.size(); ++k)
    if (!is_straight(a, d.trapezoids[k]))
      return Error{Error::Kind::Unsupported,
                   "the filled region has a side on a circular arc (trapezoid " + std::to_string(k) +
                       "): triangles need straight edges (flatten the arcs)",
                   "", 0};
  Triangulation out;
  std::vector<std::uint32_t> own_rank;
  if (d.x_rank.size() != a.number_of_vertices()) own_rank = x_ranks(a);
  const detail::ThreadWork<TriangulateWork> work;
  Corners corners(a, own_rank.empty() ? d.x_rank.data() : own_rank.data(), out, work->corners);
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
  std::vector<std::uint32_t>& start = work->start;
  std::vector<std::uint32_t>& order = work->order;
  std::vector<std::uint32_t>& fill = work->fill;
  start.assign(d.monotone_pieces + 1, 0);
  order.resize(d.trapezoids.size());
  for (const Trapezoid& t : d.trapezoids) ++start[t.piece + 1];
  for (std::size_t p = 0; p < d.monotone_pieces; ++p) start[p + 1] += start[p];
  fill.assign(start.begin(), start.end() - 1);
  for (std::uint32_t k = 0; k < d.trapezoids.size(); ++k) order[fill[d.trapezoids[k].piece]++] = k;
  Scratch& scratch = work->scratch;
  std::vector<PieceCorners>& run = scratch.run;
  for (std::size_t p = 0; p < d.monotone_pieces; ++p) {
    run.clear();
    for (std::uint32_t i = start[p]; i < start[p + 1]; ++i) run.push_back(corners_of(d.trapezoids[order[i]]));
    if (!monotone_triangles(run, corners, scratch, out)) {
      ++out.fallback_pieces;
      for (const PieceCorners& c : run) trapezoid_triangles(c, corners, out);
    }
  }
  return out;
}

// The decomposition done during the arrangement's sweep (SweepVisitor::strands): each edge's
// winding numbers follow from the edge below it as it opens, so the region sweep needs no faces.
// The arrangement it fills has vertices, edges (numbered in opening order) and supports only,
// what corners and triangles are made from; it never leaves triangulate() below.
class SweepDecomposer final : public SweepVisitor {
 public:
  static Result<Triangulation> run(const std::vector<CurveRecord>& records, FillRule rule, TriangleMethod method,
                                   const DecomposeOptions& options) {
    const detail::ThreadWork<Work> work;
    Pieces& pieces = work->pieces;
    {
      ProgressMeter meter(options.progress, "pieces", records.size());
      make_pieces(records, pieces, &meter);
      meter.finish();
    }
    {
      ProgressMeter meter(options.progress, "sort", 1);
      if (pieces.pieces.size() >= 4096) sort_pieces(pieces.pieces);  // (as build_arrangement does)
      meter.finish();
    }
    // The arrangement's and the decomposition's arrays are the thread's kept ones, moved in and
    // (emptied) back out.
    Arrangement a;
    a.vertices_ = std::move(work->vertices);
    a.edges_ = std::move(work->edges);
    a.supports_ = std::move(work->supports);
    a.supports_.clear();
    a.make_supports(pieces.pieces);
    Decomposition d;
    d.rule = rule;
    d.x_rank = std::move(work->x_rank);
    d.trapezoids = std::move(work->trapezoids);
    std::optional<Result<Triangulation>> t;
    bool closed = false;
    {
      SweepDecomposer visitor(a, rule, options, d, *work, 4 * pieces.pieces.size() + 2);
      sweep(pieces.pieces, visitor, options.progress);
      closed = visitor.closed_;
    }
    if (closed) {
      ProgressMeter meter(options.progress, "triangles", 1);
      t = triangulate(a, d, method);
      if (*t) meter.finish();
    }
    work->vertices = std::move(a.vertices_);
    work->edges = std::move(a.edges_);
    work->supports = std::move(a.supports_);
    work->x_rank = std::move(d.x_rank);
    work->trapezoids = std::move(d.trapezoids);
    if (!closed)
      return Error{Error::Kind::Value,
                   "the curves do not form closed paths, so there is no filled region to decompose", "", 0};
    return std::move(*t);
  }

  bool wants_strands() const override { return true; }
  bool wants_edges() const override { return false; }

  void vertex(std::uint32_t, const RootPoint& p, std::uint32_t, std::uint32_t) override {
    // Decomposition::x_rank as the vertices arrive (x_ranks() does the same after a build).
    d_.x_rank.push_back(a_.vertices_.empty() ? 0 : d_.x_rank.back() + (same_x(a_.vertices_.back().point, p) ? 0 : 1));
    a_.vertices_.push_back(Arrangement::Vertex{p, HalfedgeId(), EdgeId()});
  }
  void edge(std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t,
            CurveRefs) override {}
  void below(std::uint32_t, std::uint32_t) override {}

  void strands(std::uint32_t v, const std::uint32_t* left, std::size_t n_left, const Opened* right,
               std::size_t n_right, std::uint32_t below) override {
    if (!closed_) return;
    int in = 0;
    for (std::size_t i = 0; i < n_left; ++i) {
      a_.edges_[left[i]].right = VertexId(v);
      in += crossing_[left[i]];
    }
    // The winding number right below the edges leaving v.
    int w = n_left > 0 ? winding_above_[left[0]] - crossing_[left[0]] : below == kNoEdge ? 0 : winding_above_[below];
    int out = 0;
    for (std::size_t i = 0; i < n_right; ++i) {
      const Opened& o = right[i];
      assert(o.edge == a_.edges_.size());
      Arrangement::Edge& e = a_.edges_.emplace_back();
      e.left = VertexId(v);
      e.support = o.piece;
      const bool filled_below = is_filled(rule_, w);
      w += o.crossing;
      const bool filled_above = is_filled(rule_, w);
      crossing_.push_back(o.crossing);
      winding_above_.push_back(w);
      regions_.add_edge(o.edge, filled_above != filled_below, filled_above);
      out += o.crossing;
    }
    if (in != out) {  // curve ends that do not pair up at v: no winding numbers from here on
      closed_ = false;
      return;
    }
    const auto same = [this](std::uint32_t e1, std::uint32_t e2) { return same_support(a_, e1, e2); };
    regions_.step(v, Arrangement::Range<std::uint32_t>{left, left + n_left},
                  Arrangement::Range<Opened>{right, right + n_right}, n_left > 0 ? kNone : below, same);
  }

 private:
  // What run() keeps per thread between calls (thread_work.hpp).
  struct Work {
    Pieces pieces;
    BigVector<Arrangement::Vertex> vertices;
    BigVector<Arrangement::Edge> edges;
    BigVector<Arrangement::Support> supports;
    std::vector<std::uint32_t> x_rank;
    std::vector<Trapezoid> trapezoids;
    std::vector<int> crossing, winding_above;
    RegionSweep::Buffers regions;
    void trim() {
      detail::release_if_large(pieces.pieces);
      detail::release_if_large(pieces.skipped_records);
      detail::release_if_large(vertices);
      detail::release_if_large(edges);
      detail::release_if_large(supports);
      detail::release_if_large(x_rank);
      detail::release_if_large(trapezoids);
      detail::release_if_large(crossing);
      detail::release_if_large(winding_above);
      regions.trim();
    }
  };

  SweepDecomposer(Arrangement& a, FillRule rule, const DecomposeOptions& o, Decomposition& d, Work& work,
                  std::size_t guess)
      : a_(a), rule_(rule), d_(d), regions_(o.merge, d, work.regions), work_(work) {
    crossing_.swap(work.crossing);
    winding_above_.swap(work.winding_above);
    a_.vertices_.clear();
    a_.edges_.clear();
    d_.x_rank.clear();
    d_.trapezoids.clear();
    crossing_.clear();
    winding_above_.clear();
    a_.vertices_.reserve(guess);
    a_.edges_.reserve(guess);
    d_.x_rank.reserve(guess);
    crossing_.reserve(guess);
    winding_above_.reserve(guess);
    regions_.reserve(guess, guess);
  }

  Arrangement& a_;
  const FillRule rule_;
  Decomposition& d_;
  RegionSweep regions_;
  Work& work_;
  std::vector<int> crossing_, winding_above_;  // per edge (opening order); the kept ones, swapped back below
  bool closed_ = true;

 public:
  ~SweepDecomposer() override {
    crossing_.swap(work_.crossing);
    winding_above_.swap(work_.winding_above);
  }
  SweepDecomposer(const SweepDecomposer&) = delete;
  SweepDecomposer& operator=(const SweepDecomposer&) = delete;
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
