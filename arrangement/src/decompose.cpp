// Pseudo-trapezoids of the filled region (decompose.hpp explains the sweep) and their triangles.
#include <arcsweep/arrangement/decompose.hpp>

#include <cassert>
#include <cmath>
#include <unordered_map>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Whether two edges lie on the same line or the same circle half (exact).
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
  return arcsweep::same_support(Point{}, Point{}, p.circle(), p.upper(), Point{}, Point{}, q.circle(), q.upper());
}

// Decomposition::x_rank: the vertices are numbered in xy order, so one exact comparison of each
// vertex's x with its predecessor's ranks them all (two double points, most vertices of flattened
// paths, compare as doubles: exact).
std::vector<std::uint32_t> x_ranks(const Arrangement& a) {
  std::vector<std::uint32_t> rank(a.number_of_vertices());
  std::uint32_t r = 0;
  for (std::size_t v = 1; v < rank.size(); ++v) {
    const RootPoint &p = a.vertices()[v - 1].point, &q = a.vertices()[v].point;
    const bool same = p.is_double() && q.is_double() ? p.to_point().x == q.to_point().x
                                                     : compare_x(p, q) == Comparison::Equal;
    r += same ? 0 : 1;
    rank[v] = r;
  }
  return rank;
}

// The sweep over the boundary edges. Status lines are doubly linked lists over edge ids with two
// sentinels, kBot = E and kTop = E + 1: one over all edges (to place vertices that have no edge to
// their left, through Arrangement::below), one over the boundary edges only. A gap is keyed by the
// boundary edge below it (kBot for the lowest).
class RegionSweep {
 public:
  RegionSweep(const Arrangement& a, FillRule rule, const DecomposeOptions& o, Decomposition& out)
      : a_(a), merge_(o.merge), out_(out) {
    const std::size_t ne = a.number_of_edges();
    bot_ = static_cast<std::uint32_t>(ne);
    top_ = bot_ + 1;
    std::vector<bool> face_filled(a.number_of_faces());
    for (std::size_t f = 0; f < a.number_of_faces(); ++f) face_filled[f] = is_filled(rule, a.faces()[f].winding);
    boundary_.resize(ne);
    filled_above_.resize(ne + 2, false);
    for (std::uint32_t e = 0; e < ne; ++e) {
      const bool above = face_filled[a.halfedge(HalfedgeId(2 * e)).face.index];
      const bool below = face_filled[a.halfedge(HalfedgeId(2 * e + 1)).face.index];
      boundary_[e] = above != below;
      filled_above_[e] = above;
      out_.boundary_edges += boundary_[e];
    }
    up_.assign(ne + 2, kNone);
    down_.assign(ne + 2, kNone);
    bup_.assign(ne + 2, kNone);
    bdown_.assign(ne + 2, kNone);
    up_[bot_] = bup_[bot_] = top_;
    down_[top_] = bdown_[top_] = bot_;
    gap_.assign(ne + 1, Gap{});
    // About one piece per vertex (walls from every vertex); the per-vertex lists are reused.
    out_.trapezoids.reserve(a.number_of_vertices());
    for (std::vector<std::uint32_t>* l : {&L_, &R_, &LB_, &RB_}) l->reserve(8);
    piece_index_.reserve(16);  // (a path of an SVG has a few; grown by copies from 1 it cost 4 each)
  }

  void run() {
    std::vector<EdgeId> left, right;
    left.reserve(8);
    right.reserve(8);
    for (std::uint32_t v = 0; v < a_.number_of_vertices(); ++v) {
      a_.incident_edges(VertexId(v), left, right);
      step(v, left, right);
    }
  }

 private:
  struct Gap {
    std::uint32_t open = kNone;  // the vertex whose wall is its left side
    std::uint32_t bottom = kNone, top = kNone;  // its curves at that wall
    std::uint32_t piece = kNone;  // its x-monotone piece (walls only at pointy vertices)
  };

  static void link(std::vector<std::uint32_t>& up, std::vector<std::uint32_t>& down, std::uint32_t below,
                   const std::vector<std::uint32_t>& chain, std::uint32_t above) {
    std::uint32_t prev = below;
    for (const std::uint32_t e : chain) {
      down[e] = prev;
      up[prev] = e;
      prev = e;
    }
    up[prev] = above;
    down[above] = prev;
  }

  std::uint32_t new_piece() {
    piece_index_.push_back(kNone);
    return static_cast<std::uint32_t>(piece_index_.size() - 1);
  }

  void open(std::uint32_t key, std::uint32_t top, std::uint32_t v, std::uint32_t piece) {
    gap_[key] = Gap{v, key == bot_ ? kNone : key, top, piece};
  }

  // The gap keyed `key` ends at the wall of v, under `top`.
  void close(std::uint32_t key, std::uint32_t top, std::uint32_t v) {
    const Gap& g = gap_[key];
    if (key == bot_ || !filled_above_[key]) return;
    assert(top != top_ && g.open != kNone);
    if (out_.x_rank[g.open] == out_.x_rank[v]) return;  // a wall of length zero in x
    Trapezoid t;
    t.left = VertexId(g.open);
    t.right = VertexId(v);
    t.bottom = EdgeId(g.bottom);
    t.top = EdgeId(g.top);
    t.bottom_end = EdgeId(key);
    t.top_end = EdgeId(top);
    if (piece_index_[g.piece] == kNone) piece_index_[g.piece] = static_cast<std::uint32_t>(out_.monotone_pieces++);
    t.piece = piece_index_[g.piece];
    out_.trapezoids.push_back(t);
  }

  void step(std::uint32_t v, const std::vector<EdgeId>& left, const std::vector<EdgeId>& right) {
    // The full status line.
    L_.clear();
    R_.clear();
    for (const EdgeId e : left) L_.push_back(e.index);
    for (const EdgeId e : right) R_.push_back(e.index);
    std::uint32_t below, above;
    if (!L_.empty()) {
      below = down_[L_.front()];
      above = up_[L_.back()];
#ifndef NDEBUG
      for (std::size_t i = 0; i + 1 < L_.size(); ++i) assert(up_[L_[i]] == L_[i + 1]);
#endif
    } else {
      const EdgeId b = a_.below(VertexId(v));
      below = b.valid() ? b.index : bot_;
      above = up_[below];
    }
    link(up_, down_, below, R_, above);

    // The boundary status line.
    LB_.clear();
    RB_.clear();
    for (const std::uint32_t e : L_)
      if (boundary_[e]) LB_.push_back(e);
    for (const std::uint32_t e : R_)
      if (boundary_[e]) RB_.push_back(e);
    if (LB_.empty() && RB_.empty()) return;
    ++out_.walls;
    std::uint32_t bbelow;
    if (!LB_.empty()) {
      bbelow = bdown_[LB_.front()];
    } else {
      bbelow = below;
      while (bbelow != bot_ && !boundary_[bbelow]) {
        bbelow = down_[bbelow];
        ++out_.locate_steps;
      }
    }
    const std::uint32_t babove = LB_.empty() ? bup_[bbelow] : bup_[LB_.back()];

    if (LB_.empty()) {  // v splits the gap it lies in
      close(bbelow, babove, v);
      link(bup_, bdown_, bbelow, RB_, babove);
      open(bbelow, RB_.front(), v, new_piece());
      for (std::size_t i = 0; i + 1 < RB_.size(); ++i) open(RB_[i], RB_[i + 1], v, new_piece());
      open(RB_.back(), babove, v, new_piece());
      return;
    }
    if (RB_.empty()) {  // the gaps around v's left edges end; one gap goes on
      close(bbelow, LB_.front(), v);
      for (std::size_t i = 0; i + 1 < LB_.size(); ++i) close(LB_[i], LB_[i + 1], v);
      close(LB_.back(), babove, v);
      link(bup_, bdown_, bbelow, RB_, babove);
      open(bbelow, babove, v, new_piece());
      return;
    }
    // Edges on both sides. The lowest and highest gaps go on through v when their curve at v goes
    // on along the same support. Either way they stay in their x-monotone pieces: the two curves
    // beside each of those walls lie on opposite sides of v, so v is not pointy towards them.
    const bool lower_on = merge_ && same_support(a_, LB_.front(), RB_.front());
    const bool upper_on = merge_ && same_support(a_, LB_.back(), RB_.back());
    std::uint32_t lower_piece = kNone, upper_piece = kNone;
    if (!lower_on) {
      close(bbelow, LB_.front(), v);
      lower_piece = gap_[bbelow].piece;
    }
    for (std::size_t i = 0; i + 1 < LB_.size(); ++i) close(LB_[i], LB_[i + 1], v);
    const Gap upper_gap = gap_[LB_.back()];
    if (!upper_on) {
      close(LB_.back(), babove, v);
      upper_piece = upper_gap.piece;
    }
    link(bup_, bdown_, bbelow, RB_, babove);
    if (!lower_on) open(bbelow, RB_.front(), v, lower_piece);
    for (std::size_t i = 0; i + 1 < RB_.size(); ++i) open(RB_[i], RB_[i + 1], v, new_piece());
    if (upper_on) {
      gap_[RB_.back()] = upper_gap;
    } else {
      open(RB_.back(), babove, v, upper_piece);
    }
  }

  const Arrangement& a_;
  const bool merge_;
  Decomposition& out_;
  std::uint32_t bot_ = 0, top_ = 0;
  std::vector<bool> boundary_, filled_above_;
  std::vector<std::uint32_t> up_, down_, bup_, bdown_;
  std::vector<Gap> gap_;
  std::vector<std::uint32_t> piece_index_;  // piece id -> index among the emitted ones
  std::vector<std::uint32_t> L_, R_, LB_, RB_;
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
std::uint32_t wall_vertex(const Arrangement& a, std::uint32_t e, VertexId u, bool left_wall,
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
  d.x_rank = x_ranks(a);
  RegionSweep sweep(a, rule, options, d);
  sweep.run();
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

double area(const Arrangement& a, const Trapezoid& t) {
  const std::array<Point, 4> c = corners(a, t);
  const Arrangement::Support& b = a.support(a.edge(t.bottom).support);
  const Arrangement::Support& u = a.support(a.edge(t.top).support);
  const Point o = c[0];
  return area_term(c[0], c[1], b.circle(), b.upper(), true, o) + area_term(c[1], c[2], nullptr, false, true, o) +
         area_term(c[2], c[3], u.circle(), u.upper(), false, o) + area_term(c[3], c[0], nullptr, false, true, o);
}

double total_area(const Arrangement& a, const Decomposition& d) {
  double sum = 0;
  for (const Trapezoid& t : d.trapezoids) sum += area(a, t);
  return sum;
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
  Corners(const Arrangement& a, const std::uint32_t* x_rank, Triangulation& out)
      : a_(a), x_rank_(x_rank), out_(out), nv_(static_cast<std::uint32_t>(a.number_of_vertices())),
        slot_(3 * a.number_of_vertices(), kNone), wall_edge_(2 * a.number_of_vertices(), kNone) {}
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
  // The exact point: the vertex itself, or (made on first use) the point of the edge's line at the
  // wall's x.
  const RootPoint& exact(std::uint32_t key) {
    if (is_vertex(key)) return a_.vertex(VertexId(key)).point;
    auto it = exact_.find(key);
    if (it == exact_.end()) {
      const Arrangement::Support& s = a_.support(a_.edges()[wall_edge_[key - nv_]].support);
      it = exact_.emplace(key, point_on_line_at_x(s.a(), s.b(), a_.vertex(VertexId(vertex_of(key))).point)).first;
    }
    return it->second;
  }

 private:
  std::uint32_t vertex_of(std::uint32_t key) const { return key < nv_ ? key : (key - nv_) / 2; }
  const Arrangement& a_;
  const std::uint32_t* x_rank_;  // Decomposition::x_rank
  Triangulation& out_;
  std::uint32_t nv_;
  std::vector<std::uint32_t> slot_, wall_edge_;
  std::unordered_map<std::uint32_t, RootPoint> exact_;  // wall points needed exactly (few)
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
        emit(st.back().k(), v.k(), u[k].k());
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

std::optional<Triangulation> triangulate(const Arrangement& a, const Decomposition& d, TriangleMethod method) {
  for (const Trapezoid& t : d.trapezoids)
    if (!is_straight(a, t)) return std::nullopt;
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
  std::vector<std::uint32_t> start(d.monotone_pieces + 1, 0), order(d.trapezoids.size());
  for (const Trapezoid& t : d.trapezoids) ++start[t.piece + 1];
  for (std::size_t p = 0; p < d.monotone_pieces; ++p) start[p + 1] += start[p];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t k = 0; k < d.trapezoids.size(); ++k) order[fill[d.trapezoids[k].piece]++] = k;
  }
  Scratch scratch;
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

double total_area(const Triangulation& t) {
  double sum = 0;
  for (const auto& tri : t.triangles) {
    const Point p = t.vertices[tri[0]], q = t.vertices[tri[1]], r = t.vertices[tri[2]];
    sum += 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  return sum;
}

}  // namespace arcsweep
