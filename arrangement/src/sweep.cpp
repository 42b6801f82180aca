// The sweep: see sweep.hpp for the cases it handles. process_event() is the algorithm; everything
// else is bookkeeping.
#include <arcsweep/arrangement/sweep.hpp>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <map>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep {

Pieces make_pieces(const std::vector<CurveRecord>& records) {
  Pieces out;
  for (std::uint32_t i = 0; i < records.size(); ++i) {
    const std::size_t before = out.pieces.size();
    const auto add = [&](std::vector<XCurve> xs) {
      for (XCurve& x : xs) out.pieces.push_back(Piece{std::move(x), i});
    };
    if (const auto* s = std::get_if<Segment>(&records[i])) {
      if (!s->is_degenerate()) add(make_x_monotone(*s));
    } else if (const auto* a = std::get_if<ArcRecord>(&records[i])) {
      switch (classify(*a)) {
        case ArcKind::Arc: add(make_x_monotone(make_arc(*a))); break;
        case ArcKind::Segment: add(make_x_monotone(Segment{a->source, a->target})); break;
        case ArcKind::Degenerate:
        case ArcKind::MidOnEnd: break;  // the reader rejects MidOnEnd; counted as skipped here
      }
    } else {
      const auto& c = std::get<CircleRecord>(records[i]);
      if (c.radius != 0) add(make_x_monotone_circle(Circle(c.centre, c.radius)));
    }
    if (out.pieces.size() == before) {
      ++out.skipped;
      out.skipped_records.push_back(i);
    } else {
      ++out.curves;
    }
  }
  return out;
}

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// An active curve of the status line: a piece, or a bundle of coinciding pieces.
struct Strand {
  XCurve curve;                       // left end = where it started, right end = where it ends
  std::vector<CurveRef> refs;         // input curves running along it
  std::uint32_t left_vertex = kNone;  // set when it leaves a vertex
  std::uint32_t left_rank = 0;
  std::vector<std::uint32_t> below_of;  // vertices right above it, waiting for its edge id
};

struct XYLess {
  bool operator()(const RootPoint& a, const RootPoint& b) const { return compare_xy(a, b) == Comparison::Smaller; }
};

struct Event {
  std::vector<std::uint32_t> starts;  // strands whose left end is this point
};

class Sweep {
 public:
  Sweep(const std::vector<Piece>& pieces, SweepVisitor& visitor) : visitor_(visitor) {
    strands_.reserve(pieces.size() * 2);
    for (const Piece& p : pieces) {
      const std::uint32_t id = new_strand(p.curve, {CurveRef{p.input, p.curve.directed_right()}});
      events_[p.curve.left()].starts.push_back(id);
      events_.emplace(p.curve.right(), Event{});
    }
  }

  SweepStats run() {
    while (!events_.empty()) {
      auto it = events_.begin();
      const RootPoint p = it->first;
      Event e = std::move(it->second);
      events_.erase(it);
      process_event(p, e);
    }
    assert(status_.empty());
    return stats_;
  }

 private:
  // 1. find the strands through p; 2. close them (edges) and split those that go on;
  // 3. order and bundle the strands leaving p; 4. report the vertex; 5. replace the range in the
  // status line; 6. test the new neighbours for intersections right of p.
  void process_event(const RootPoint& p, Event& e) {
    ++stats_.events;
    const auto [lo, hi] = locate(p);

    std::vector<std::uint32_t> right;  // strands leaving p
    std::vector<std::uint32_t> ending(status_.begin() + lo, status_.begin() + hi);
    for (const std::uint32_t s : ending) {
      if (compare_xy(strands_[s].curve.right(), p) != Comparison::Equal) {
        // Passes through p: its part right of p goes on as a new strand.
        XCurve rest = strands_[s].curve.with_ends(p, strands_[s].curve.right());
        std::vector<CurveRef> refs = strands_[s].refs;
        right.push_back(new_strand(std::move(rest), std::move(refs)));
      }
    }
    right.insert(right.end(), e.starts.begin(), e.starts.end());
    order_and_bundle(p, right);

    const std::uint32_t v = vertex_count_++;
    visitor_.vertex(v, p, static_cast<std::uint32_t>(ending.size()), static_cast<std::uint32_t>(right.size()));
    for (std::uint32_t k = 0; k < ending.size(); ++k) close_strand(ending[k], p, v, k);
    if (ending.empty() && lo > 0) strands_[status_[lo - 1]].below_of.push_back(v);
    for (std::uint32_t k = 0; k < right.size(); ++k) {
      strands_[right[k]].left_vertex = v;
      strands_[right[k]].left_rank = k;
    }

    status_.erase(status_.begin() + lo, status_.begin() + hi);
    status_.insert(status_.begin() + lo, right.begin(), right.end());
    stats_.max_status = std::max<std::uint64_t>(stats_.max_status, status_.size());

    // New neighbours: the strands around the block, and consecutive strands inside it (curves that
    // leave p together can meet again: an arc and a segment, or two arcs).
    const std::size_t n = right.size();
    const std::size_t first = lo > 0 ? lo - 1 : lo;
    for (std::size_t i = first; i + 1 < status_.size() && i < lo + n; ++i) find_intersections(status_[i], status_[i + 1], p);
  }

  // The strands through p are a contiguous range of the status line (every strand below p is
  // below every strand through p just left of p, and so on): two binary searches.
  std::pair<std::size_t, std::size_t> locate(const RootPoint& p) const {
#ifdef ARCSWEEP_SWEEP_DEBUG
    {
      int phase = 0;  // 0: below p, 1: through p, 2: above p
      for (std::size_t i = 0; i < status_.size(); ++i) {
        const Comparison c = compare_y_at_x(p, strands_[status_[i]].curve);
        const int ph = c == Comparison::Larger ? 0 : (c == Comparison::Equal ? 1 : 2);
        if (ph < phase) {
          std::fprintf(stderr, "status out of order at event %s, index %zu of %zu\n", p.to_string().c_str(), i, status_.size());
          for (std::size_t j = 0; j < status_.size(); ++j) {
            const XCurve& x = strands_[status_[j]].curve;
            std::fprintf(stderr, "  %zu: %s %s -> %s  cmp %d\n", j, x.is_arc() ? (x.is_upper() ? "upper" : "lower") : "seg",
                         x.left().to_string().c_str(), x.right().to_string().c_str(), to_int(compare_y_at_x(p, x)));
          }
          std::abort();
        }
        phase = ph;
      }
    }
#endif
    const auto below = [&](std::uint32_t s) { return compare_y_at_x(p, strands_[s].curve) == Comparison::Larger; };
    const auto above = [&](std::uint32_t s) { return compare_y_at_x(p, strands_[s].curve) == Comparison::Smaller; };
    const auto first_not_below = std::partition_point(status_.begin(), status_.end(), below);
    const auto first_above = std::partition_point(first_not_below, status_.end(), [&](std::uint32_t s) { return !above(s); });
    return {static_cast<std::size_t>(first_not_below - status_.begin()), static_cast<std::size_t>(first_above - status_.begin())};
  }

  // Sort the strands leaving p from bottom to top; strands that coincide to the right of p become
  // one bundle that ends where its shortest member ends (the others start again there).
  void order_and_bundle(const RootPoint& p, std::vector<std::uint32_t>& right) {
    if (right.size() < 2) return;
    const auto less = [&](std::uint32_t a, std::uint32_t b) {
      return compare_y_right_of(strands_[a].curve, strands_[b].curve, p) == Comparison::Smaller;
    };
    std::sort(right.begin(), right.end(), less);
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < right.size();) {
      std::size_t j = i + 1;
      while (j < right.size() && !less(right[i], right[j])) ++j;  // equal to right[i] to the right
      if (j == i + 1) {
        out.push_back(right[i]);
      } else {
        out.push_back(bundle(right.begin() + static_cast<std::ptrdiff_t>(i), right.begin() + static_cast<std::ptrdiff_t>(j)));
      }
      i = j;
    }
    right = std::move(out);
  }

  std::uint32_t bundle(std::vector<std::uint32_t>::const_iterator first, std::vector<std::uint32_t>::const_iterator last) {
    // The shortest member gives the bundle's extent.
    std::uint32_t shortest = *first;
    for (auto it = first + 1; it != last; ++it)
      if (compare_xy(strands_[*it].curve.right(), strands_[shortest].curve.right()) == Comparison::Smaller) shortest = *it;
    const RootPoint end = strands_[shortest].curve.right();
    std::vector<CurveRef> refs;
    for (auto it = first; it != last; ++it) {
      const Strand& s = strands_[*it];
      refs.insert(refs.end(), s.refs.begin(), s.refs.end());
      if (compare_xy(s.curve.right(), end) != Comparison::Equal) {
        const std::uint32_t rest = new_strand(s.curve.with_ends(end, s.curve.right()), s.refs);
        events_[end].starts.push_back(rest);
      }
    }
    const XCurve geometry = strands_[shortest].curve;
    return new_strand(geometry.with_ends(geometry.left(), end), std::move(refs));
  }

  void close_strand(std::uint32_t s, const RootPoint& p, std::uint32_t v, std::uint32_t rank) {
    Strand& st = strands_[s];
    const std::uint32_t e = edge_count_++;
    visitor_.edge(e, st.left_vertex, st.left_rank, v, rank, st.curve.with_ends(st.curve.left(), p), st.refs);
    for (const std::uint32_t q : st.below_of) visitor_.below(q, e);
    st.below_of.clear();
    st.refs.clear();
    st.refs.shrink_to_fit();
  }

  void find_intersections(std::uint32_t a, std::uint32_t b, const RootPoint& p) {
    ++stats_.intersection_tests;
    const XIntersection x = intersect(strands_[a].curve, strands_[b].curve);
    assert(!x.overlap || compare_xy(x.overlap_right, p) != Comparison::Larger);
    for (const RootIntersection& r : x.points)
      if (compare_xy(r.point, p) == Comparison::Larger) events_.emplace(r.point, Event{});
  }

  std::uint32_t new_strand(XCurve c, std::vector<CurveRef> refs) {
    strands_.push_back(Strand{std::move(c), std::move(refs), kNone, 0, {}});
    return static_cast<std::uint32_t>(strands_.size() - 1);
  }

  SweepVisitor& visitor_;
  std::vector<Strand> strands_;
  std::map<RootPoint, Event, XYLess> events_;
  std::vector<std::uint32_t> status_;  // strand ids, bottom to top
  std::uint32_t vertex_count_ = 0, edge_count_ = 0;
  SweepStats stats_;
};

}  // namespace

SweepStats sweep(const std::vector<Piece>& pieces, SweepVisitor& visitor) { return Sweep(pieces, visitor).run(); }

}  // namespace arcsweep
