// The sweep: see sweep.hpp for the cases it handles. process_event() is the algorithm; everything
// else is bookkeeping.
#include <arcsweep/arrangement/sweep.hpp>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <unordered_set>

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
// The input curves along a strand never change when it is split, so the pieces share one list.
using Refs = std::shared_ptr<const std::vector<CurveRef>>;

// An active curve of the status line: a piece, or a bundle of coinciding pieces.
struct Strand {
  XCurve curve;                       // left end = where it started, right end = where it ends
  Refs refs;                          // input curves running along it (shared by its splits)
  std::uint32_t left_vertex = kNone;  // set when it leaves a vertex
  std::uint32_t left_rank = 0;
  std::vector<std::uint32_t> below_of;  // vertices right above it, waiting for its edge id
  std::uint32_t piece = 0;              // the input piece whose support it lies on
  std::uint32_t pos = kNone;            // index in the status line, kNone when not in it
  bool alive = true;                    // false once closed or merged into a bundle
  std::uint32_t mark = 0;               // event number that last listed it (dedup)
};

struct XYLess {
  bool operator()(const RootPoint& a, const RootPoint& b) const { return compare_xy(a, b) == Comparison::Smaller; }
};

// Everything known about an event point before it is processed: the strands that start there,
// that end there, and that pass through it (found as intersection points). Knowing them saves the
// exact "is p on this curve" tests that the status line search would otherwise need.
struct Event {
  std::vector<std::uint32_t> starts;   // strands whose left end is this point
  std::vector<std::uint32_t> ends;     // strands whose right end is this point
  std::vector<std::uint32_t> through;  // pieces found to pass through this point (see live_)
};

class Sweep {
 public:
  Sweep(const std::vector<Piece>& pieces, SweepVisitor& visitor) : visitor_(visitor) {
    strands_.reserve(pieces.size() * 2);
    live_.assign(pieces.size(), kNone);
    for (std::uint32_t i = 0; i < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      const std::uint32_t id =
          new_strand(p.curve, std::make_shared<const std::vector<CurveRef>>(1, CurveRef{p.input, p.curve.directed_right()}), i);
      events_[p.curve.left()].starts.push_back(id);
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
    const std::uint32_t mark = static_cast<std::uint32_t>(stats_.events);
    for (const std::uint32_t s : e.ends) strands_[s].mark = mark;  // marks the strands ending here
    const auto [lo, hi] = locate(p, e);

    std::vector<std::uint32_t> right;  // strands leaving p
    std::vector<std::uint32_t> ending(status_.begin() + static_cast<std::ptrdiff_t>(lo), status_.begin() + static_cast<std::ptrdiff_t>(hi));
    for (const std::uint32_t s : ending) {
      if (strands_[s].mark != mark) {
        // Passes through p: its part right of p goes on as a new strand.
        XCurve rest = strands_[s].curve.with_ends(p, strands_[s].curve.right());
        Refs refs = strands_[s].refs;
        const std::uint32_t piece = strands_[s].piece;
        right.push_back(new_strand(std::move(rest), std::move(refs), piece));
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

    status_.erase(status_.begin() + static_cast<std::ptrdiff_t>(lo), status_.begin() + static_cast<std::ptrdiff_t>(hi));
    status_.insert(status_.begin() + static_cast<std::ptrdiff_t>(lo), right.begin(), right.end());
    for (std::size_t i = lo; i < status_.size(); ++i) strands_[status_[i]].pos = static_cast<std::uint32_t>(i);
    stats_.max_status = std::max<std::uint64_t>(stats_.max_status, status_.size());

    // New neighbours: the strands around the block, and consecutive strands inside it (curves that
    // leave p together can meet again: an arc and a segment, or two arcs).
    const std::size_t n = right.size();
    const std::size_t first = lo > 0 ? lo - 1 : lo;
    for (std::size_t i = first; i + 1 < status_.size() && i < lo + n; ++i) find_intersections(status_[i], status_[i + 1], p);
  }

  // The strands through p are a contiguous range of the status line (every strand below p is
  // below every strand through p just left of p, and so on): two binary searches.
  std::pair<std::size_t, std::size_t> locate(const RootPoint& p, const Event& e) const {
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
    // The strands known to pass through p give the block at once; only its two neighbours are then
    // tested (an unknown curve through p, e.g. one whose interior holds an endpoint, extends it).
    std::size_t lo = status_.size(), hi = 0;
    const auto take = [&](std::uint32_t s) {
      if (s == kNone) return;
      const Strand& st = strands_[s];
      if (!st.alive || st.pos == kNone) return;
      lo = std::min<std::size_t>(lo, st.pos);
      hi = std::max<std::size_t>(hi, st.pos + 1);
    };
    for (const std::uint32_t s : e.ends) take(s);
    for (const std::uint32_t piece : e.through) take(live_[piece]);
    if (lo < hi) {
      while (lo > 0 && compare_y_at_x(p, strands_[status_[lo - 1]].curve) == Comparison::Equal) --lo;
      while (hi < status_.size() && compare_y_at_x(p, strands_[status_[hi]].curve) == Comparison::Equal) ++hi;
      return {lo, hi};
    }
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
    std::vector<CurveRef> refs;  // of the bundle
    for (auto it = first; it != last; ++it) {
      strands_[*it].alive = false;
      const Strand& s = strands_[*it];
      refs.insert(refs.end(), s.refs->begin(), s.refs->end());
      if (*it != shortest && compare_xy(s.curve.right(), end) != Comparison::Equal) {
        XCurve rest_curve = s.curve.with_ends(end, s.curve.right());
        Refs rest_refs = s.refs;
        const std::uint32_t piece = s.piece;
        const std::uint32_t rest = new_strand(std::move(rest_curve), std::move(rest_refs), piece);
        events_[end].starts.push_back(rest);
      }
    }
    const XCurve geometry = strands_[shortest].curve;
    return new_strand(geometry.with_ends(geometry.left(), end), std::make_shared<const std::vector<CurveRef>>(std::move(refs)),
                      strands_[shortest].piece);
  }

  void close_strand(std::uint32_t s, const RootPoint& p, std::uint32_t v, std::uint32_t rank) {
    Strand& st = strands_[s];
    const std::uint32_t e = edge_count_++;
    visitor_.edge(e, st.left_vertex, st.left_rank, v, rank, st.curve.with_ends(st.curve.left(), p), *st.refs);
    for (const std::uint32_t q : st.below_of) visitor_.below(q, e);
    st.below_of.clear();
    st.refs.reset();
    st.alive = false;
    st.pos = kNone;
  }

  // Intersections of two neighbours right of p become events that know both strands. When both
  // strands leave p (p is a known common point), the computed copy of p is recognised by its
  // enclosure instead of by an exact comparison: two lines meet only there, and of two points of a
  // circle with a line or a circle, p is the one whose enclosure meets p's.
  void find_intersections(std::uint32_t a, std::uint32_t b, const RootPoint& p) {
    const Strand& sa = strands_[a];
    const Strand& sb = strands_[b];
    const bool both_leave_p = sa.left_vertex == vertex_count_ - 1 && sb.left_vertex == vertex_count_ - 1 &&
                              sa.left_vertex != kNone;
    if (both_leave_p && sa.curve.is_segment() && sb.curve.is_segment()) return;
    // A pair of pieces is intersected once: every meeting point right of where they first became
    // neighbours was registered then (by piece, so it survives later splits).
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(sa.piece, sb.piece)) << 32) | std::max(sa.piece, sb.piece);
    if (sa.piece != sb.piece && !tested_.insert(key).second) return;
    ++stats_.intersection_tests;
    XIntersection x = intersect(sa.curve, sb.curve);
    assert(!x.overlap || compare_xy(x.overlap_right, p) != Comparison::Larger);
    if (both_leave_p) {
      std::size_t near = 0, which = 0;
      for (std::size_t i = 0; i < x.points.size(); ++i)
        if (boxes_meet(x.points[i].point, p)) ++near, which = i;
      if (near == 1) x.points.erase(x.points.begin() + static_cast<std::ptrdiff_t>(which));
    }
    for (const RootIntersection& r : x.points)
      if (compare_xy(r.point, p) == Comparison::Larger) {
        Event& ev = events_[r.point];
        ev.through.push_back(sa.piece);
        ev.through.push_back(sb.piece);
      }
  }

  static bool boxes_meet(const RootPoint& q, const RootPoint& p) {
    const auto meet = [](const Interval& u, const Interval& v) { return !(u.hi() < v.lo() || v.hi() < u.lo()); };
    return meet(q.x_approx(), p.x_approx()) && meet(q.y_approx(), p.y_approx());
  }

  // Every strand is registered at the event of its right end when it is made.
  // live_[piece] is the strand that now carries the piece (the geometry owner of a bundle).
  std::uint32_t new_strand(XCurve c, Refs refs, std::uint32_t piece) {
    const auto id = static_cast<std::uint32_t>(strands_.size());
    events_[c.right()].ends.push_back(id);
    strands_.push_back(Strand{std::move(c), std::move(refs), kNone, 0, {}, piece, kNone, true, 0});
    live_[piece] = id;
    return id;
  }

  SweepVisitor& visitor_;
  std::vector<Strand> strands_;
  std::map<RootPoint, Event, XYLess> events_;
  std::vector<std::uint32_t> status_;  // strand ids, bottom to top
  std::vector<std::uint32_t> live_;    // per piece: the strand carrying it now
  std::unordered_set<std::uint64_t> tested_;  // pairs of pieces already intersected
  std::uint32_t vertex_count_ = 0, edge_count_ = 0;
  SweepStats stats_;
};

}  // namespace

SweepStats sweep(const std::vector<Piece>& pieces, SweepVisitor& visitor) { return Sweep(pieces, visitor).run(); }

}  // namespace arcsweep
