// Boolean operations and overlay (boolean.hpp): one arrangement of every operand's curves, each
// face's winding number per operand, faces selected, their boundary and exact area.
#include <arcsweep/arrangement/boolean.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <variant>

#include <arcsweep/kernel/curve_ops.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "certified_area.hpp"
#include "region_areas.hpp"
#include "sweep.hpp"

namespace arcsweep {

const char* to_string(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union: return "union";
    case BooleanOp::Intersection: return "intersection";
    case BooleanOp::Difference: return "difference";
    case BooleanOp::Xor: return "xor";
  }
  return "?";
}

int Overlay::winding_of(FaceId f, std::size_t i) const {
  const auto* first = windings_.data() + begin_[f.index];
  const auto* last = windings_.data() + begin_[f.index + 1];
  const auto* at = std::lower_bound(first, last, static_cast<std::uint32_t>(i),
                                    [](const std::pair<std::uint32_t, int>& p, std::uint32_t k) { return p.first < k; });
  return at != last && at->first == i ? at->second : 0;
}

std::vector<std::uint32_t> Overlay::covering(FaceId f) const {
  std::vector<std::uint32_t> out;
  if (f.index == 0) return out;
  for (std::uint32_t k = begin_[f.index]; k < begin_[f.index + 1]; ++k)
    if (is_filled(rules[windings_[k].first], windings_[k].second)) out.push_back(windings_[k].first);
  return out;
}

bool Overlay::covered(FaceId f) const {
  if (f.index == 0) return false;
  for (std::uint32_t k = begin_[f.index]; k < begin_[f.index + 1]; ++k)
    if (is_filled(rules[windings_[k].first], windings_[k].second)) return true;
  return false;
}

namespace {

using Windings = std::vector<std::pair<std::uint32_t, int>>;  // (operand, winding != 0), by operand

// Appends to `flat` the list at flat[first, first + count) plus sign * delta (both by operand),
// zeros dropped; returns the new list's length. (By index: appending may move `flat`.)
std::uint32_t append_sum(Windings& flat, std::uint32_t first, std::uint32_t count, const Windings& delta, int sign) {
  const std::size_t start = flat.size();
  std::uint32_t i = 0;
  std::size_t j = 0;
  while (i < count || j < delta.size()) {
    if (j == delta.size() || (i < count && flat[first + i].first < delta[j].first)) {
      const std::pair<std::uint32_t, int> x = flat[first + i++];  // (a copy: push_back may move flat)
      flat.push_back(x);
    } else if (i == count || delta[j].first < flat[first + i].first) {
      flat.push_back({delta[j].first, sign * delta[j].second});
      ++j;
    } else {
      const int v = flat[first + i].second + sign * delta[j].second;
      if (v != 0) flat.push_back({delta[j].first, v});
      ++i, ++j;
    }
  }
  return static_cast<std::uint32_t>(flat.size() - start);
}

// The crossing number of edge e per operand (winding above minus winding below), zeros dropped,
// into d (cleared first).
void crossing_by_operand(const Arrangement& a, EdgeId e, const std::vector<std::uint32_t>& operand_of, Windings& d) {
  d.clear();
  for (const CurveRef& r : a.curves(e)) d.push_back({operand_of[r.curve], r.rightward ? 1 : -1});
  if (d.size() == 1) return;  // the common case: one curve along the edge
  std::sort(d.begin(), d.end());
  std::size_t n = 0;
  for (const auto& [k, v] : d) {
    if (n > 0 && d[n - 1].first == k) d[n - 1].second += v;
    else d[n++] = {k, v};
  }
  d.resize(n);
  d.erase(std::remove_if(d.begin(), d.end(), [](const auto& p) { return p.second == 0; }), d.end());
}

// An Error naming the first operand whose curve ends do not pair up at some vertex, or none
// (operand i is regions[which[i]]).
std::optional<Error> unpaired_ends(const Arrangement& a, const std::vector<Region>& regions,
                                   const std::vector<std::uint32_t>& which, const std::vector<std::uint32_t>& operand_of) {
  // Every curve end as (operand, arrivals - departures), bucketed by vertex (a counting sort).
  const std::size_t nv = a.number_of_vertices();
  std::vector<std::uint32_t> at(nv + 1, 0);
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const std::uint32_t k = static_cast<std::uint32_t>(a.curves(EdgeId(e)).size());
    at[a.edge(EdgeId(e)).left.index + 1] += k;
    at[a.edge(EdgeId(e)).right.index + 1] += k;
  }
  for (std::size_t v = 0; v < nv; ++v) at[v + 1] += at[v];
  std::vector<std::pair<std::uint32_t, int>> ends(at[nv]);
  std::vector<std::uint32_t> fill(at.begin(), at.end() - 1);
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const Arrangement::Edge& x = a.edge(EdgeId(e));
    for (const CurveRef& r : a.curves(EdgeId(e))) {
      const int s = r.rightward ? 1 : -1;  // rightward: leaves the left end, arrives at the right
      ends[fill[x.left.index]++] = {operand_of[r.curve], -s};
      ends[fill[x.right.index]++] = {operand_of[r.curve], s};
    }
  }
  std::uint32_t worst_operand = 0, count = 0;
  VertexId first;
  for (std::uint32_t v = 0; v < nv; ++v) {
    auto* lo = ends.data() + at[v];
    auto* hi = ends.data() + at[v + 1];
    std::sort(lo, hi);  // (a few ends a vertex)
    for (auto* i = lo; i != hi;) {
      auto* j = i;
      int balance = 0;
      while (j != hi && j->first == i->first) balance += (j++)->second;
      if (balance != 0 && (count == 0 || i->first == worst_operand)) {
        if (count == 0) worst_operand = i->first, first = VertexId(v);
        ++count;
      }
      i = j;
    }
  }
  if (count == 0) return std::nullopt;
  const Point p = a.vertex(first).point.approx();
  std::ostringstream m;
  m.precision(17);
  const std::uint32_t index = which[worst_operand];
  const Region& r = regions[index];
  m << (r.name.empty() ? "operand " + std::to_string(index) : r.name) << ": its curves are not closed (" << count
    << (count == 1 ? " vertex" : " vertices") << " where its curve ends do not pair up, the first at (" << p.x << ", "
    << p.y << ")), so it bounds no region";
  return Error{Error::Kind::Value, m.str(), r.file, 0};
}

// The result's boundary and area from the faces selected: one exact sum over its boundary,
// rounded once (not a sum of rounded cycles).
BooleanResult finish(Overlay o, std::vector<char> selected) {
  BooleanResult r;
  r.overlay = std::move(o);
  r.selected = std::move(selected);
  const Arrangement& a = r.overlay.arrangement;
  std::vector<std::uint32_t> group(a.number_of_faces(), kNoIndex);
  for (std::uint32_t f = 1; f < group.size(); ++f)
    if (r.selected[f]) group[f] = 0;
  std::vector<double> area;
  r.boundary = std::move(detail::region_boundaries_and_areas(a, group, 1, &area).front());
  r.area = area.front();
  return r;
}

}  // namespace

// Overlay's private parts are written here only.
struct OverlayBuilder {
  // Windings per operand, face by face from the unbounded one (0 everywhere): across an edge, the
  // face above has the winding of the face below plus the edge's crossing number (per operand).
  // Each face's list is appended to one flat array as the face is reached.
  static void windings(Overlay& o, const std::vector<std::uint32_t>& operand_of) {
    const Arrangement& a = o.arrangement;
    const std::size_t nf = a.number_of_faces();
    std::vector<std::uint32_t> first(nf, 0), count(nf, 0);
    std::vector<char> known(nf, 0);
    Windings flat, delta;
    std::vector<std::uint32_t> queue{0};
    queue.reserve(nf);
    known[0] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const FaceId f(queue[q]);
      const auto visit = [&](HalfedgeId start) {
        HalfedgeId h = start;
        do {
          const FaceId g = a.halfedge(Arrangement::twin(h)).face;
          if (!known[g.index]) {
            // h has f on its left: left to right, f is above the edge and g below.
            crossing_by_operand(a, Arrangement::edge_of(h), operand_of, delta);
            first[g.index] = static_cast<std::uint32_t>(flat.size());
            count[g.index] = append_sum(flat, first[f.index], count[f.index], delta, Arrangement::is_left_to_right(h) ? -1 : 1);
            known[g.index] = 1;
            queue.push_back(g.index);
          }
          h = a.halfedge(h).next;
        } while (h != start);
      };
      if (a.face(f).outer.valid()) visit(a.face(f).outer);
      for (const HalfedgeId h : a.holes(f)) visit(h);
    }
    // In face order.
    o.begin_.resize(nf + 1);
    o.windings_.reserve(flat.size());
    for (std::size_t f = 0; f < nf; ++f) {
      o.begin_[f] = static_cast<std::uint32_t>(o.windings_.size());
      o.windings_.insert(o.windings_.end(), flat.begin() + first[f], flat.begin() + first[f] + count[f]);
    }
    o.begin_[nf] = static_cast<std::uint32_t>(o.windings_.size());
  }

  // The overlay of regions[k] for k in `which` (operand i of the result is regions[which[i]], named
  // by that index in errors).
  static Result<Overlay> of(const std::vector<Region>& regions, const std::vector<std::uint32_t>& which,
                            const ArrangementOptions& options) {
    std::vector<CurveRecord> all;
    std::vector<std::uint32_t> operand_of;  // per record
    for (std::uint32_t i = 0; i < which.size(); ++i) {
      const std::vector<CurveRecord>& c = regions[which[i]].curves;
      all.insert(all.end(), c.begin(), c.end());
      operand_of.insert(operand_of.end(), c.size(), i);
    }
    Result<Arrangement> built = build_arrangement(all, options);
    if (!built) return built.error();
    Overlay o;
    o.arrangement = std::move(*built);
    for (const std::uint32_t k : which) o.rules.push_back(regions[k].rule);
    if (std::optional<Error> e = unpaired_ends(o.arrangement, regions, which, operand_of)) return *e;
    windings(o, operand_of);
    return o;
  }
};

Result<Overlay> overlay(const std::vector<Region>& regions, const ArrangementOptions& options) {
  std::vector<std::uint32_t> all(regions.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return OverlayBuilder::of(regions, all, options);
}

Result<BooleanResult> combine(const std::vector<Region>& regions, const std::function<bool(const std::vector<bool>&)>& keep,
                              const ArrangementOptions& options) {
  Result<Overlay> o = overlay(regions, options);
  if (!o) return o.error();
  const std::size_t nf = o->arrangement.number_of_faces();
  std::vector<char> selected(nf, 0);
  std::vector<bool> in(regions.size());
  for (std::uint32_t f = 1; f < nf; ++f) {
    for (std::size_t i = 0; i < regions.size(); ++i) in[i] = o->inside(FaceId(f), i);
    selected[f] = keep(in) ? 1 : 0;
  }
  return finish(std::move(*o), std::move(selected));
}

Result<BooleanResult> boolean(const Region& a, const Region& b, BooleanOp op, const ArrangementOptions& options) {
  return combine({a, b}, [op](const std::vector<bool>& in) { return holds(op, in[0], in[1]); }, options);
}

// ---- unite: one sweep, or divide and conquer -----------------------------------------------------
//
// One sweep over every region's curves finds every crossing, also those deep inside the union,
// where many regions overlap. There, uniting halves and then uniting their results is faster: each
// step sweeps only the boundaries of the two halves' unions, so crossings inside a half's union are
// never looked for again. The halves' boundaries keep their exact vertices and supports, so the
// result is the same exact region. Where regions barely overlap (a map's parcels), a half's
// boundary is most of its curves, swept again at every step: one sweep is faster. The halves are
// runs of regions in the Morton order of their boxes' centres, close together, so that a half's
// union has a short boundary.

namespace {

// Regions a leaf of the division unites in one sweep (fewer: the sweeps' fixed costs dominate).
constexpr std::size_t kLeafRegions = 8;
// Picks a strategy, not a bound: the mean depth of the regions' boxes (the sum of their areas over
// the area of the box around them all) from which dividing pays. A polygon map's boxes lie less than
// one deep (data/us-counties.curves: 0.84), bench_boolean's overlapping shapes 5 to 7.
constexpr double kDeepOverlap = 3;

struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(Point p) { x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y); }
  bool empty() const { return !(x0 <= x1); }
  double area() const { return empty() ? 0 : (x1 - x0) * (y1 - y0); }
};

// The regions in the order the division takes them (Morton order of their boxes' centres), or
// empty when one sweep is the better way (shallow overlap, few regions, coordinates not finite:
// build_arrangement refuses those).
std::vector<std::uint32_t> division_order(const std::vector<Region>& regions) {
  if (regions.size() <= kLeafRegions) return {};
  std::vector<Box> box(regions.size());
  Box all;
  double depth = 0;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    for (const CurveRecord& r : regions[i].curves) {
      if (const auto* c = std::get_if<CircleRecord>(&r)) {
        box[i].add({c->centre.x - c->radius, c->centre.y - c->radius});
        box[i].add({c->centre.x + c->radius, c->centre.y + c->radius});
      } else {
        box[i].add(record_start(r));
        box[i].add(record_end(r));
        if (const auto* a = std::get_if<ArcRecord>(&r)) box[i].add(a->mid);  // (a box of its three points will do)
      }
    }
    if (box[i].empty()) continue;
    if (!std::isfinite(box[i].x0) || !std::isfinite(box[i].y0) || !std::isfinite(box[i].x1) || !std::isfinite(box[i].y1))
      return {};
    all.add({box[i].x0, box[i].y0});
    all.add({box[i].x1, box[i].y1});
    depth += box[i].area();
  }
  if (all.empty() || !(depth >= kDeepOverlap * all.area())) return {};
  const auto cell = [](double v, double lo, double hi) {  // 16 bits
    return hi > lo ? static_cast<std::uint32_t>(std::min(65535.0, (v - lo) / (hi - lo) * 65536)) : 0u;
  };
  std::vector<std::uint32_t> key(regions.size(), 0);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (box[i].empty()) continue;
    const std::uint32_t x = cell((box[i].x0 + box[i].x1) / 2, all.x0, all.x1), y = cell((box[i].y0 + box[i].y1) / 2, all.y0, all.y1);
    for (int b = 0; b < 16; ++b) key[i] |= ((x >> b) & 1u) << (2 * b) | ((y >> b) & 1u) << (2 * b + 1);
  }
  std::vector<std::uint32_t> order(regions.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

struct Union {
  Overlay overlay;
  std::vector<char> selected;  // per face
};

std::vector<char> covered_faces(const Overlay& o) {
  std::vector<char> selected(o.arrangement.number_of_faces(), 0);
  for (std::uint32_t f = 1; f < selected.size(); ++f) selected[f] = o.covered(FaceId(f)) ? 1 : 0;
  return selected;
}

// The boundary of u's selected faces as subcurves running with the region on their left (curves
// numbered on from input.curves), of operand `operand`.
void boundary_subcurves(const Union& u, std::uint32_t operand, Subcurves& input, std::vector<std::uint32_t>& operand_of) {
  const Arrangement& a = u.overlay.arrangement;
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const bool above = u.selected[a.halfedge(HalfedgeId(2 * e)).face.index] != 0;
    const bool below = u.selected[a.halfedge(HalfedgeId(2 * e + 1)).face.index] != 0;
    if (above == below) continue;
    XCurve c = a.curve(EdgeId(e));  // left to right: the face above on its left
    Subcurve& s = input.subcurves.emplace_back(above ? std::move(c) : c.reversed(), input.curves++);
    s.group = operand + 1;  // (edges of one arrangement never cross)
    operand_of.push_back(operand);
  }
}

// The union of regions[order[lo .. hi)].
Result<Union> unite_range(const std::vector<Region>& regions, const std::vector<std::uint32_t>& order, std::size_t lo,
                          std::size_t hi, const ArrangementOptions& options) {
  if (hi - lo <= kLeafRegions) {
    Result<Overlay> o = OverlayBuilder::of(regions, std::vector<std::uint32_t>(order.begin() + lo, order.begin() + hi), options);
    if (!o) return o.error();
    std::vector<char> selected = covered_faces(*o);
    return Union{std::move(*o), std::move(selected)};
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  Subcurves input;
  std::vector<std::uint32_t> operand_of;
  for (const auto& [from, to, k] : {std::tuple{lo, mid, 0u}, std::tuple{mid, hi, 1u}}) {
    Result<Union> half = unite_range(regions, order, from, to, options);
    if (!half) return half.error();
    boundary_subcurves(*half, k, input, operand_of);
  }
  Result<Arrangement> built = build_arrangement_from(std::move(input), options);
  if (!built) return built.error();
  Union u;
  u.overlay.arrangement = std::move(*built);
  u.overlay.rules = {FillRule::NonZero, FillRule::NonZero};  // (each half's boundary winds once about it)
  OverlayBuilder::windings(u.overlay, operand_of);
  u.selected = covered_faces(u.overlay);
  return u;
}

}  // namespace

Result<BooleanResult> unite(const std::vector<Region>& regions, const ArrangementOptions& options) {
  const std::vector<std::uint32_t> order = division_order(regions);
  if (order.empty()) {
    Result<Overlay> o = overlay(regions, options);
    if (!o) return o.error();
    std::vector<char> selected = covered_faces(*o);
    return finish(std::move(*o), std::move(selected));
  }
  Result<Union> u = unite_range(regions, order, 0, order.size(), options);
  if (!u) return u.error();
  return finish(std::move(u->overlay), std::move(u->selected));
}

std::vector<OverlayPiece> overlay_pieces(const Overlay& o) {
  const Arrangement& a = o.arrangement;
  const std::size_t nf = a.number_of_faces();
  // Faces grouped by their covering sets (a map from the set to its piece's number).
  std::map<std::vector<std::uint32_t>, std::uint32_t> piece_of;
  std::vector<std::uint32_t> group(nf, kNoIndex);
  std::vector<OverlayPiece> pieces;
  for (std::uint32_t f = 1; f < nf; ++f) {
    std::vector<std::uint32_t> covering = o.covering(FaceId(f));
    if (covering.empty()) continue;
    const auto [at, added] = piece_of.emplace(covering, static_cast<std::uint32_t>(pieces.size()));
    if (added) pieces.push_back(OverlayPiece{std::move(covering), {}, 0});
    group[f] = at->second;
  }
  // Each piece's area: one exact sum over its boundary, rounded once (as a boolean result's).
  std::vector<double> area;
  std::vector<std::vector<RegionCycle>> boundaries = detail::region_boundaries_and_areas(a, group, pieces.size(), &area);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    pieces[k].boundary = std::move(boundaries[k]);
    pieces[k].area = area[k];
  }
  return pieces;
}

const char* to_string(Containment c) {
  switch (c) {
    case Containment::Outside: return "outside";
    case Containment::Inside: return "inside";
    case Containment::Boundary: return "boundary";
  }
  return "?";
}

namespace {

// Where p lies against the faces `in` selects, from a vertical ray up from p: far above p nothing
// is selected, and crossing edge e downwards changes the selection by in(above e) - in(below e),
// so in(p) is minus the sum over the edges the ray crosses. An edge is crossed when p.x is in its
// half-open x-range [left.x, right.x) and p lies below it: the ray then counts what lies just right
// of p's vertical line, which is p's own face when p is on no edge (vertical edges, with an empty
// half-open range, are never crossed). An edge through p between two faces of the same selection
// is passed over (p's side does not change); one between a selected and an unselected face makes
// p a boundary point. Every test is an exact predicate.
template <class In>
Containment locate_in(const Arrangement& a, Point p, const In& in) {
  const RootPoint q(p);
  int sum = 0;
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const bool above = in(a.halfedge(HalfedgeId(2 * e)).face);
    const bool below = in(a.halfedge(HalfedgeId(2 * e + 1)).face);
    const XCurve c = a.curve(EdgeId(e));
    const Comparison to_right = compare_x(q, c.right());
    if (compare_x(q, c.left()) == Comparison::Smaller || to_right == Comparison::Larger) continue;
    const Comparison side = compare_y_at_x(q, c);  // (vertical edges: Equal within their y-range)
    if (side == Comparison::Equal) {
      if (above != below) return Containment::Boundary;
      continue;
    }
    if (side == Comparison::Smaller && to_right == Comparison::Smaller) sum += (above ? 1 : 0) - (below ? 1 : 0);
  }
  return -sum == 1 ? Containment::Inside : Containment::Outside;
}

std::optional<Error> not_finite(Point p) {
  if (std::isfinite(p.x) && std::isfinite(p.y)) return std::nullopt;
  std::ostringstream m;
  m.precision(17);
  m << "the point (" << p.x << ", " << p.y << ") is not finite";
  return Error{Error::Kind::Value, m.str(), "", 0};
}

}  // namespace

Result<Containment> containment(const Overlay& o, std::size_t i, Point p) {
  if (auto e = not_finite(p)) return *e;
  if (i >= o.operands())
    return Error{Error::Kind::Value,
                 "operand " + std::to_string(i) + " of an overlay of " + std::to_string(o.operands()), "", 0};
  return locate_in(o.arrangement, p, [&](FaceId f) { return o.inside(f, i); });
}

Result<Containment> containment(const BooleanResult& r, Point p) {
  if (auto e = not_finite(p)) return *e;
  return locate_in(r.overlay.arrangement, p, [&](FaceId f) { return r.selected[f.index] != 0; });
}

Result<Containment> containment(const Region& r, Point p, const ArrangementOptions& options) {
  if (auto e = not_finite(p)) return *e;
  Result<Overlay> o = overlay({r}, options);
  if (!o) return o.error();
  return containment(*o, 0, p);
}

}  // namespace arcsweep
