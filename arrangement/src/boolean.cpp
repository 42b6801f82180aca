// Boolean operations and overlay (boolean.hpp): one arrangement of every operand's curves, each
// face's winding number per operand, faces selected, their boundary and exact area.
#include <arcsweep/arrangement/boolean.hpp>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "certified_area.hpp"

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

namespace {

using Windings = std::vector<std::pair<std::uint32_t, int>>;  // (operand, winding != 0), by operand

// w + sign * delta (both by operand), zeros dropped.
Windings add(const Windings& w, const Windings& delta, int sign) {
  Windings out;
  out.reserve(w.size() + delta.size());
  std::size_t i = 0, j = 0;
  while (i < w.size() || j < delta.size()) {
    if (j == delta.size() || (i < w.size() && w[i].first < delta[j].first)) {
      out.push_back(w[i++]);
    } else if (i == w.size() || delta[j].first < w[i].first) {
      out.push_back({delta[j].first, sign * delta[j].second});
      ++j;
    } else {
      const int v = w[i].second + sign * delta[j].second;
      if (v != 0) out.push_back({w[i].first, v});
      ++i, ++j;
    }
  }
  return out;
}

// The crossing number of edge e per operand (winding above minus winding below), zeros dropped.
Windings crossing_by_operand(const Arrangement& a, EdgeId e, const std::vector<std::uint32_t>& operand_of) {
  Windings d;
  for (const CurveRef& r : a.curves(e)) d.push_back({operand_of[r.curve], r.rightward ? 1 : -1});
  std::sort(d.begin(), d.end());
  Windings out;
  for (const auto& [k, v] : d) {
    if (!out.empty() && out.back().first == k) out.back().second += v;
    else out.push_back({k, v});
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& p) { return p.second == 0; }), out.end());
  return out;
}

// An Error naming the first operand whose curve ends do not pair up at some vertex, or none.
std::optional<Error> unpaired_ends(const Arrangement& a, const std::vector<std::uint32_t>& operand_of) {
  // (vertex, operand, arrivals - departures) for every curve end, summed by vertex and operand.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> ends;
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const Arrangement::Edge& x = a.edge(EdgeId(e));
    for (const CurveRef& r : a.curves(EdgeId(e))) {
      const int s = r.rightward ? 1 : -1;  // rightward: leaves the left end, arrives at the right
      ends.emplace_back(x.left.index, operand_of[r.curve], -s);
      ends.emplace_back(x.right.index, operand_of[r.curve], s);
    }
  }
  std::sort(ends.begin(), ends.end());
  std::uint32_t worst_operand = 0, count = 0;
  VertexId first;
  for (std::size_t i = 0; i < ends.size();) {
    std::size_t j = i;
    int balance = 0;
    while (j < ends.size() && std::get<0>(ends[j]) == std::get<0>(ends[i]) && std::get<1>(ends[j]) == std::get<1>(ends[i]))
      balance += std::get<2>(ends[j++]);
    if (balance != 0 && (count == 0 || std::get<1>(ends[i]) == worst_operand)) {
      if (count == 0) worst_operand = std::get<1>(ends[i]), first = VertexId(std::get<0>(ends[i]));
      ++count;
    }
    i = j;
  }
  if (count == 0) return std::nullopt;
  const Point p = a.vertex(first).point.approx();
  std::ostringstream m;
  m.precision(17);
  m << "operand " << worst_operand << ": its curves are not closed (" << count
    << (count == 1 ? " vertex" : " vertices") << " where its curve ends do not pair up, the first at (" << p.x << ", "
    << p.y << ")), so it bounds no region";
  return Error{Error::Kind::Value, m.str(), "", 0};
}

// The result's boundary and area from the faces selected.
BooleanResult finish(Overlay o, std::vector<char> selected) {
  BooleanResult r;
  r.overlay = std::move(o);
  r.selected = std::move(selected);
  const Arrangement& a = r.overlay.arrangement;
  r.boundary = region_boundary(a, [&](FaceId f) { return r.selected[f.index] != 0; });
  // One exact sum over the region's boundary, rounded once (not a sum of rounded cycles).
  detail::VertexWords words(a);
  r.area = detail::certified_area(
      [&](const detail::AreaSideSink& sink) {
        for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
          const bool above = r.selected[a.halfedge(HalfedgeId(2 * e)).face.index] != 0;
          const bool below = r.selected[a.halfedge(HalfedgeId(2 * e + 1)).face.index] != 0;
          if (above == below) continue;
          detail::AreaSide side = detail::halfedge_side(a, HalfedgeId(2 * e));  // the face above on its left
          side.weight[0] = above ? 1 : -1;
          sink(side);
        }
      },
      &words);
  return r;
}

}  // namespace

Result<Overlay> overlay(const std::vector<Region>& regions, const ArrangementOptions& options) {
  std::vector<CurveRecord> all;
  std::vector<std::uint32_t> operand_of;  // per record
  for (std::uint32_t i = 0; i < regions.size(); ++i) {
    all.insert(all.end(), regions[i].curves.begin(), regions[i].curves.end());
    operand_of.insert(operand_of.end(), regions[i].curves.size(), i);
  }
  Result<Arrangement> built = build_arrangement(all, options);
  if (!built) return built.error();
  Overlay o;
  o.arrangement = std::move(*built);
  for (const Region& r : regions) o.rules.push_back(r.rule);
  const Arrangement& a = o.arrangement;
  if (std::optional<Error> e = unpaired_ends(a, operand_of)) return *e;
  // Windings per operand, face by face from the unbounded one (0 everywhere): across an edge, the
  // face above has the winding of the face below plus the edge's crossing number (per operand).
  const std::size_t nf = a.number_of_faces();
  std::vector<Windings> w(nf);
  std::vector<char> known(nf, 0);
  std::vector<std::uint32_t> queue{0};
  known[0] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const FaceId f(queue[q]);
    const auto visit = [&](HalfedgeId start) {
      HalfedgeId h = start;
      do {
        const FaceId g = a.halfedge(Arrangement::twin(h)).face;
        if (!known[g.index]) {
          // h has f on its left: left to right, f is above the edge and g below.
          const Windings d = crossing_by_operand(a, Arrangement::edge_of(h), operand_of);
          w[g.index] = add(w[f.index], d, Arrangement::is_left_to_right(h) ? -1 : 1);
          known[g.index] = 1;
          queue.push_back(g.index);
        }
        h = a.halfedge(h).next;
      } while (h != start);
    };
    if (a.face(f).outer.valid()) visit(a.face(f).outer);
    for (const HalfedgeId h : a.holes(f)) visit(h);
  }
  o.begin_.resize(nf + 1);
  for (std::size_t f = 0; f < nf; ++f) {
    o.begin_[f] = static_cast<std::uint32_t>(o.windings_.size());
    o.windings_.insert(o.windings_.end(), w[f].begin(), w[f].end());
  }
  o.begin_[nf] = static_cast<std::uint32_t>(o.windings_.size());
  return o;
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

Result<BooleanResult> unite(const std::vector<Region>& regions, const ArrangementOptions& options) {
  Result<Overlay> o = overlay(regions, options);
  if (!o) return o.error();
  const std::size_t nf = o->arrangement.number_of_faces();
  std::vector<char> selected(nf, 0);
  for (std::uint32_t f = 1; f < nf; ++f) selected[f] = o->covering(FaceId(f)).empty() ? 0 : 1;
  return finish(std::move(*o), std::move(selected));
}

}  // namespace arcsweep
