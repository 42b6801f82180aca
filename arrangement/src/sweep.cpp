// The sweep: see sweep.hpp for the cases it handles. process_event() is the algorithm; everything
// else is bookkeeping.
#include "sweep.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "thread_work.hpp"

namespace arcsweep {

// The ends of an overlap in a kept XIntersection are points, not buffers (thread_work.hpp).
template <>
struct detail::KeptAsIs<RootPoint> : std::true_type {};

Subcurve::Subcurve(const Segment& s, std::uint32_t in) : curve(x_monotone_segment(s)), input(in) {}

Subcurves make_subcurves(const std::vector<CurveRecord>& records, ProgressMeter* meter) {
  Subcurves out;
  make_subcurves(records, out, meter);
  return out;
}

void make_subcurves(const std::vector<CurveRecord>& records, Subcurves& out, ProgressMeter* meter) {
  if (records.size() >= (std::size_t{1} << 31))  // CurveRef keeps a record's index in 31 bits
    throw std::length_error("arrangement: " + std::to_string(records.size()) + " records; at most 2^31 - 1 are supported");
  out.subcurves.clear();
  out.curves = out.skipped = 0;
  out.skipped_records.clear();
  out.subcurves.reserve(records.size() + records.size() / 4);
  for (std::uint32_t i = 0; i < records.size(); ++i) {
    if (meter) meter->update(i);
    const std::size_t before = out.subcurves.size();
    const auto add = [&](std::vector<XCurve> xs) {
      for (XCurve& x : xs) out.subcurves.emplace_back(std::move(x), i);
    };
    if (const auto* s = std::get_if<Segment>(&records[i])) {
      if (!s->is_degenerate()) out.subcurves.emplace_back(*s, i);  // (made in place: no copy of the curve)
    } else if (const auto* a = std::get_if<ArcRecord>(&records[i])) {
      switch (classify(*a)) {
        case ArcKind::Arc: add(make_x_monotone(make_arc(*a))); break;
        case ArcKind::Segment: add(make_x_monotone(Segment{a->source, a->target})); break;
        case ArcKind::Degenerate: break;  // counted as skipped below
      }
    } else {
      const auto& c = std::get<CircleRecord>(records[i]);
      if (c.radius != 0) add(make_x_monotone_circle(Circle(c.centre, c.radius)));
    }
    if (out.subcurves.size() == before) {
      ++out.skipped;
      out.skipped_records.push_back(i);
    } else {
      ++out.curves;
    }
  }
}

namespace {

// The subcurve ids in the xy order of end(subcurve), ties by id, into ids. When all those ends are
// doubles (segment inputs), sorted as a compact array of keys (into keys): the comparisons then
// read contiguous memory.
struct EndKey {
  double x, y;
  std::uint32_t i;
};
// xy order, ties by id.
struct EndKeyLess {
  bool operator()(const EndKey& a, const EndKey& b) const {
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.i < b.i)));
  }
};
template <class End>
void ids_by(const BigVector<Subcurve>& subcurves, End end, std::vector<std::uint32_t>& ids, std::vector<EndKey>& keys) {
  const std::uint32_t n = static_cast<std::uint32_t>(subcurves.size());
  ids.resize(n);
  const bool all_double = std::all_of(subcurves.begin(), subcurves.end(), [&](const Subcurve& p) { return end(p).is_double(); });
  if (all_double) {
    keys.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) {
      const Point p = end(subcurves[k]).to_point();
      keys[k] = {p.x, p.y, k};
    }
    std::sort(keys.begin(), keys.end(), EndKeyLess{});
    for (std::uint32_t k = 0; k < n; ++k) ids[k] = keys[k].i;
  } else {
    std::iota(ids.begin(), ids.end(), 0u);
    std::sort(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
      const RootPoint &pa = end(subcurves[a]), &pb = end(subcurves[b]);
      return xy_less(pa, pb) || (!xy_less(pb, pa) && a < b);
    });
  }
}
// Both orders of ids_by (left ends into left, right ends into right) from one sort, when the
// subcurves are closed runs of segments with double ends (a flattened path): every subcurve's target is
// the next subcurve's source, or, at the end of a run, its first subcurve's. The sources are then all
// the end points, and sorted once they give both orders: at each point in xy order, the subcurves
// whose source it is (subcurve k) and whose target it is (the subcurve before k in its run) take their
// places in the left or the right order by their direction, ties by id.
// False (nothing done) when the subcurves are not such runs.
struct ContourWork {
  std::vector<std::uint32_t> prev, left, right;  // (left, right: one point's subcurves, when several)
  std::vector<std::uint8_t> rightward;          // per subcurve: directed_right()
};
bool contour_orders(const BigVector<Subcurve>& subcurves, std::vector<std::uint32_t>& left, std::vector<std::uint32_t>& right,
                    std::vector<EndKey>& keys, ContourWork& w) {
  const std::uint32_t n = static_cast<std::uint32_t>(subcurves.size());
  w.prev.resize(n);
  w.rightward.resize(n);
  keys.resize(n);
  for (std::uint32_t k = 0, first = 0; k < n; ++k) {
    const XCurve& c = subcurves[k].curve;
    if (!c.is_segment() || !c.left().is_double() || !c.right().is_double()) return false;
    const Point p = c.source().to_point(), t = c.target().to_point();
    keys[k] = {p.x, p.y, k};
    w.rightward[k] = c.directed_right();
    if (k > first) w.prev[k] = k - 1;
    const XCurve* after = k + 1 < n ? &subcurves[k + 1].curve : nullptr;
    if (after && after->source().is_double() && after->source().to_point() == t) continue;
    if (!(Point{keys[first].x, keys[first].y} == t)) return false;  // an open run
    w.prev[first] = k;  // the run first .. k is closed
    first = k + 1;
  }
  std::sort(keys.begin(), keys.end(), EndKeyLess{});
  left.clear();
  right.clear();
  for (std::uint32_t i = 0; i < n;) {
    std::uint32_t j = i + 1;
    while (j < n && keys[j].x == keys[i].x && keys[j].y == keys[i].y) ++j;
    if (j == i + 1) {  // one source here: its subcurve k, and the subcurve p ending here
      const std::uint32_t k = keys[i].i, p = w.prev[k];
      std::vector<std::uint32_t>& k_list = w.rightward[k] ? left : right;
      std::vector<std::uint32_t>& p_list = w.rightward[p] ? right : left;
      if (&k_list != &p_list) {
        k_list.push_back(k);
        p_list.push_back(p);
      } else {
        k_list.push_back(std::min(k, p));
        k_list.push_back(std::max(k, p));
      }
    } else {
      w.left.clear();
      w.right.clear();
      for (std::uint32_t m = i; m < j; ++m) {
        const std::uint32_t k = keys[m].i, p = w.prev[k];
        (w.rightward[k] ? w.left : w.right).push_back(k);
        (w.rightward[p] ? w.right : w.left).push_back(p);
      }
      std::sort(w.left.begin(), w.left.end());
      std::sort(w.right.begin(), w.right.end());
      left.insert(left.end(), w.left.begin(), w.left.end());
      right.insert(right.end(), w.right.begin(), w.right.end());
    }
    i = j;
  }
  return true;
}
// (Function objects, not functions: ids_by's comparisons then inline them.)
struct LeftEnd {
  const RootPoint& operator()(const Subcurve& p) const { return p.curve.left(); }
};
struct RightEnd {
  const RootPoint& operator()(const Subcurve& p) const { return p.curve.right(); }
};
// The input curves along a strand never change when it is split, so the subcurves share them: one
// curve inline (the common case, no allocation), a bundle's list through a shared vector.
class Refs {
 public:
  Refs() = default;
  explicit Refs(CurveRef one) : one_(one) {}
  explicit Refs(std::vector<CurveRef> many) : many_(std::make_shared<const std::vector<CurveRef>>(std::move(many))) {}
  CurveRefs view() const { return many_ ? CurveRefs{many_->data(), many_->size()} : CurveRefs{&one_, 1}; }

 private:
  CurveRef one_{};
  std::shared_ptr<const std::vector<CurveRef>> many_;
};

// Fixed-size blocks for the nodes of the event queue and the status line, from chunks owned by
// one sweep: a node costs a pointer pop instead of a malloc, and all of them go at once.
class NodeArena {
 public:
  NodeArena() = default;
  NodeArena(const NodeArena&) = delete;
  NodeArena& operator=(const NodeArena&) = delete;
  void* get(std::size_t bytes) {
    const std::size_t c = (bytes + kGrain - 1) / kGrain;
    if (c >= kClasses) return ::operator new(bytes);
    if (Free* f = free_[c]) {
      free_[c] = f->next;
      return f;
    }
    const std::size_t size = c * kGrain;
    if (left_ < size) {  // after the inline first chunk, chunks doubling in size up to kMaxChunk (not zeroed)
      const std::size_t bytes = std::min<std::size_t>(kMaxChunk, std::size_t{4096} << std::min<std::size_t>(chunks_.size(), 6));
      chunks_.emplace_back(new Block[bytes / sizeof(Block)]);
      cur_ = reinterpret_cast<char*>(chunks_.back().get());
      left_ = bytes;
    }
    void* p = cur_;
    cur_ += size;
    left_ -= size;
    return p;
  }
  void put(void* p, std::size_t bytes) {
    const std::size_t c = (bytes + kGrain - 1) / kGrain;
    if (c >= kClasses) {
      ::operator delete(p);
      return;
    }
    auto* f = static_cast<Free*>(p);
    f->next = free_[c];
    free_[c] = f;
  }

 private:
  struct Free {
    Free* next;
  };
  struct alignas(16) Block {
    char bytes[16];
  };
  static constexpr std::size_t kGrain = 16, kClasses = 32, kMaxChunk = 1 << 18;
  Free* free_[kClasses] = {};
  Block first_[128];  // the first chunk, inline: a small sweep (a path of an SVG) mallocs none
  std::vector<std::unique_ptr<Block[]>> chunks_;
  char* cur_ = reinterpret_cast<char*>(first_);
  std::size_t left_ = sizeof(first_);
};

template <class T>
struct ArenaAllocator {
  using value_type = T;
  NodeArena* arena;
  explicit ArenaAllocator(NodeArena* a) : arena(a) {}
  template <class U>
  ArenaAllocator(const ArenaAllocator<U>& o) : arena(o.arena) {}  // NOLINT: rebinding
  T* allocate(std::size_t n) { return static_cast<T*>(arena->get(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { arena->put(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const ArenaAllocator<U>& o) const { return arena == o.arena; }
  template <class U>
  bool operator!=(const ArenaAllocator<U>& o) const { return arena != o.arena; }
};

// The event order (kernel's xy_less: double points as doubles, others by the predicate).
struct XYLess {
  bool operator()(const RootPoint& a, const RootPoint& b) const { return xy_less(a, b); }
};

// What the queue knows about an event point before it is processed: the strands that start there
// (the rests of bundles) and the subcurves found to pass through it (intersection points). Knowing
// them saves the exact "is p on this curve" tests that a search of the status line would otherwise
// need. (The subcurves starting and ending at p come from the queue's two sorted lists.)
struct Event {
  enum Kind : std::uint32_t { Start, Through };
  struct Item {
    Kind kind;
    std::uint32_t id;  // strand (Start) or subcurve (Through)
  };
  // Most events list at most four items (a crossing: two subcurves); those live inline.
  class Items {
   public:
    void push_back(const Item& it) {
      if (n_ < kInline) inline_[n_] = it;
      else more_.push_back(it);
      ++n_;
    }
    std::size_t size() const { return n_; }
    const Item& operator[](std::size_t i) const { return i < kInline ? inline_[i] : more_[i - kInline]; }
    template <class F>
    void for_each(F f) const {
      for (std::size_t i = 0; i < n_; ++i) f((*this)[i]);
    }

   private:
    static constexpr std::size_t kInline = 4;
    Item inline_[kInline];
    std::vector<Item> more_;
    std::size_t n_ = 0;
  };
  Items items;
};

using EventMap = std::map<RootPoint, Event, XYLess, ArenaAllocator<std::pair<const RootPoint, Event>>>;

// Open-addressing set of 64-bit keys (pairs of subcurves whose meeting points right of the sweep are
// registered as events); key 0 is never used.
// A pair matters only while both subcurves are active (live[subcurve] != kNoIndex): when the table is half
// full, the others are dropped, and it doubles only if a quarter is still in use, so it holds
// about as many pairs as are active, not every pair ever tested. (A dropped pair that meets again
// is intersected again: its points are found again and their events dedupe them.)
class PairSet {
 public:
  explicit PairSet(const std::vector<std::uint32_t>* live) : live_(live) {}
  bool contains(std::uint64_t key) const {
    if (size_ == 0) return false;
    for (std::size_t i = hash(key) & (b_->slots.size() - 1); b_->slots[i] != 0; i = (i + 1) & (b_->slots.size() - 1))
      if (b_->slots[i] == key) return true;
    return false;
  }
  // pre: !contains(key)
  void insert(std::uint64_t key) {
    if ((size_ + 1) * 2 > b_->slots.size()) rehash();
    std::size_t i = hash(key) & (b_->slots.size() - 1);
    while (b_->slots[i] != 0) i = (i + 1) & (b_->slots.size() - 1);
    b_->slots[i] = key;
    ++size_;
  }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  bool active(std::uint64_t k) const {
    return (*live_)[static_cast<std::uint32_t>(k >> 32)] != kNoIndex && (*live_)[static_cast<std::uint32_t>(k) - 1u] != kNoIndex;
  }
  void rehash() {
    if (b_->slots.empty()) {  // the first insert: in the capacity the slots already have
      b_->slots.assign(16, 0);
      size_ = 0;
      return;
    }
    std::size_t kept = 0;
    for (const std::uint64_t k : b_->slots) kept += k != 0 && active(k);
    BigVector<std::uint64_t> old = std::move(b_->slots);
    std::size_t n = old.empty() ? 16 : old.size();
    if ((kept + 1) * 4 > n) n *= 2;
    b_->slots.assign(n, 0);
    size_ = 0;
    for (const std::uint64_t k : old)
      if (k != 0 && active(k)) insert(k);
  }
  struct Buffers {
    BigVector<std::uint64_t> slots;
  };
  const std::vector<std::uint32_t>* live_;
  detail::Kept<Buffers> b_;
  std::size_t size_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The strands: the records of the curves the sweep line crosses.

struct Probe {
  const RootPoint* p;
};
// A node of the status tree. The strand id is mutable: when a block of strands through an event is
// replaced by as many strands leaving it (a crossing), the nodes are reused in place, in order,
// without a comparison or an allocation.
struct Slot {
  mutable std::uint32_t id;
  operator std::uint32_t() const { return id; }  // NOLINT: a slot is its strand
};
class StatusLine;
struct StatusLess {
  const StatusLine* line;
  using is_transparent = void;
  bool operator()(const Slot& a, const Slot& b) const;
  bool operator()(const Slot& a, const Probe& q) const;  // a below q.p (for lower_bound)
};

using StatusTree = std::set<Slot, StatusLess, ArenaAllocator<Slot>>;
using StatusIter = StatusTree::iterator;

// An active curve of the status line: a subcurve, or a bundle of coinciding subcurves. Slots of
// closed strands are reused; `generation` tells a stale reference (in an event) from a live one.
struct Strand {
  XCurve curve;                       // left end = where it started, right end = where it ends
  Refs refs;                          // input curves running along it (shared by its splits)
  VertexId left_vertex;               // set when it leaves a vertex
  std::uint32_t left_rank = 0;        // its place among the strands leaving left_vertex
  EdgeId edge;                        // its edge (opening order), set with left_vertex
  std::uint32_t subcurve = 0;         // the input subcurve whose support it lies on
  std::uint32_t generation = 0;       // bumped when the slot is reused
  std::uint32_t seen = 0;             // the last event known to lie on it (Sweep::mark_known) ...
  bool ends_there = false;            // ... and whether it ends there
  bool in_status = false;             // in the status line (then `at` is its place in the tree)
  bool alive = false;                 // false once closed or merged into a bundle
  bool bundle = false;                // a bundle of coinciding subcurves (Strands::bundles counts them)
  StatusIter at;                      // its node in the status tree, once the tree is kept
  // Its neighbours in the status line (strand ids, kNoIndex at the ends), when in_status: walks along
  // the line follow these instead of stepping through the tree.
  std::uint32_t down = kNoIndex, up = kNoIndex;
};

// A strand ending at the current event, and its generation then.
struct EndingAt {
  std::uint32_t strand, generation;
};

// The strand slots, and per subcurve the strand that now carries it.
class Strands {
 public:
  explicit Strands(std::size_t subcurves) {
    b_->live.assign(subcurves, kNoIndex);
    // Room for the strands of a small sweep (at most one per subcurve and its splits in flight),
    // so that their slots do not grow by copies; a large one grows as its status line does.
    b_->slots.reserve(std::min<std::size_t>(subcurves + 4, 256));
  }
  Strand& operator[](std::uint32_t s) { return b_->slots[s]; }
  const Strand& operator[](std::uint32_t s) const { return b_->slots[s]; }
  std::size_t slots() const { return b_->slots.size(); }

  // A slot for `subcurve`, reused or new, with its curve and curve list still to be set. It then
  // carries the subcurve (carrying()): every strand ends where its subcurve ends (splits keep the
  // right end, a bundle ends where its owner does, rests keep their member's), so the event of a
  // strand's end is found through its subcurve.
  std::uint32_t open(std::uint32_t subcurve) {
    std::uint32_t id;
    if (!b_->free.empty()) {
      id = b_->free.back();
      b_->free.pop_back();
    } else {
      id = static_cast<std::uint32_t>(b_->slots.size());
      b_->slots.emplace_back();
    }
    Strand& s = b_->slots[id];
    ++s.generation;
    s.left_vertex = VertexId();
    s.left_rank = 0;
    s.edge = EdgeId();
    s.subcurve = subcurve;
    s.in_status = false;
    s.seen = 0;
    s.ends_there = false;
    s.alive = true;
    s.down = s.up = kNoIndex;
    b_->live[subcurve] = id;
    return id;
  }
  std::uint32_t open(XCurve&& c, Refs&& refs, std::uint32_t subcurve) {  // (one move of each into the slot)
    const std::uint32_t id = open(subcurve);
    b_->slots[id].curve = std::move(c);
    b_->slots[id].refs = std::move(refs);
    return id;
  }
  void mark_bundle(std::uint32_t s) {
    b_->slots[s].bundle = true;
    ++bundles_;
  }

  // A strand leaves the sweep (closed, or merged into a bundle): its slot becomes free.
  void retire(std::uint32_t s) {
    Strand& st = b_->slots[s];
    if (b_->live[st.subcurve] == s) b_->live[st.subcurve] = kNoIndex;
    if (st.bundle) --bundles_;
    st.bundle = false;
    st.alive = false;
    st.in_status = false;
    st.refs = Refs();
    // (The curve stays until open() reuses the slot: at most as many as the status line ever
    // held, and its points are the DCEL's vertices or input ends, held there anyway.)
    b_->free.push_back(s);
  }

  bool is_current(std::uint32_t s, std::uint32_t generation) const {
    return b_->slots[s].alive && b_->slots[s].generation == generation;
  }
  // The strand carrying the subcurve now (the geometry owner of a bundle), or kNoIndex.
  std::uint32_t carrying(std::uint32_t subcurve) const { return b_->live[subcurve]; }
  const std::vector<std::uint32_t>& carrying() const { return b_->live; }
  // Bundles alive (the status line's marks are then incomplete: Sweep::through).
  std::size_t bundles() const { return bundles_; }

 private:
  struct Buffers {
    std::vector<Strand> slots;
    std::vector<std::uint32_t> free, live;
  };
  detail::Kept<Buffers> b_;
  std::size_t bundles_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The status line: strands from bottom to top, linked to their neighbours (Strand::down, up), and,
// once more than kLinkedOnly are active, also in a balanced tree (std::set) for the searches.
// The tree's order is decided only between a strand that leaves the current event point and
// another strand (std::set compares the value being inserted with its would-be neighbours, and
// lower_bound compares a Probe), so the comparator never has to compare two curves at an arbitrary
// abscissa; the one exception is the tree's build from the links, ordered by their positions then.
// Walks along the line read strand records instead of stepping through the tree.

// The strands through an event point p, lo to hi (lo == kNoIndex: none), and the strands right below
// and above them (or, with none, below and above p); kNoIndex where there is none.
struct Block {
  std::uint32_t lo = kNoIndex, hi = kNoIndex, below = kNoIndex, above = kNoIndex;
};

class StatusLine {
 public:
  StatusLine(std::size_t subcurves, NodeArena& arena)
      : strands_(subcurves), tree_(StatusLess{this}, ArenaAllocator<Slot>(&arena)) {}

  // The strand records (the line holds ids into them).
  Strands& strands() { return strands_; }
  const Strands& strands() const { return strands_; }

  std::size_t size() const { return size_; }
  std::uint32_t bottom() const { return bottom_; }

  // The event being processed: the point p, and the vertex number of p once it has one (strands
  // leaving p are those whose left vertex it is; they are ordered right of p).
  void set_event(const RootPoint* p) { point_ = p; }
  void set_vertex(VertexId v) { vertex_ = v; }

  // The strands through p are a contiguous block of the status line (every strand below p is
  // below every strand through p just left of p, and so on). From `known`, a strand through p,
  // the block is walked out while through(s) holds; with none known, p is searched for.
  template <class Through>
  Block locate(const RootPoint& p, std::uint32_t known, const Through& through) const {
    Block b;
    if (known != kNoIndex) {
      b.lo = b.hi = known;
    } else {
      // The first strand not below p, and where p lies against it.
      std::uint32_t first = kNoIndex, last = kNoIndex;
      Comparison c = Comparison::Larger;
      if (linked_only_) {  // a walk up from the lowest strand
        for (first = bottom_; first != kNoIndex; first = strands_[first].up) {
          c = compare_y_at_x(p, strands_[first].curve);
          if (c != Comparison::Larger) break;
          last = first;
        }
      } else {
        const StatusIter it = tree_.lower_bound(Probe{&p});
        if (it != tree_.end()) {
          first = *it;
          c = compare_y_at_x(p, strands_[first].curve);
        } else if (!tree_.empty()) {
          last = *tree_.rbegin();  // the highest strand (the tree keeps it)
        }
      }
      if (first == kNoIndex) {
        b.below = last;
        return b;
      }
      if (c != Comparison::Equal) {
        b.above = first;
        b.below = strands_[first].down;
        return b;
      }
      b.lo = b.hi = first;
    }
    while (strands_[b.lo].down != kNoIndex && through(strands_[b.lo].down)) b.lo = strands_[b.lo].down;
    while (strands_[b.hi].up != kNoIndex && through(strands_[b.hi].up)) b.hi = strands_[b.hi].up;
    b.below = strands_[b.lo].down;
    b.above = strands_[b.hi].up;
    return b;
  }

  // Replaces the block by the strands leaving p (`leaving`, bottom to top; `block_strands` are the
  // block's, lo to hi): reuses its nodes, then erases the extra ones or inserts the extra strands
  // right before the strand above the block; links them.
  void replace(const Block& block, const std::vector<std::uint32_t>& block_strands,
               const std::vector<std::uint32_t>& leaving) {
    for (const std::uint32_t s : block_strands) strands_[s].in_status = false;
    if (linked_only_) {
      for (const std::uint32_t r : leaving) strands_[r].in_status = true;
    } else {
      std::size_t k = 0;
      for (; k < leaving.size() && k < block_strands.size(); ++k) {
        const StatusIter node = strands_[block_strands[k]].at;
        node->id = leaving[k];
        strands_[leaving[k]].at = node;
        strands_[leaving[k]].in_status = true;
      }
      for (std::size_t j = k; j < block_strands.size(); ++j) tree_.erase(strands_[block_strands[j]].at);
      const StatusIter after = block.above != kNoIndex ? strands_[block.above].at : tree_.end();
      for (; k < leaving.size(); ++k) {
        strands_[leaving[k]].at = tree_.insert(after, Slot{leaving[k]});
        strands_[leaving[k]].in_status = true;
      }
    }
    size_ = size_ + leaving.size() - block_strands.size();
    if (block.below == kNoIndex) bottom_ = leaving.empty() ? block.above : leaving.front();
    std::uint32_t below = block.below;
    for (const std::uint32_t r : leaving) {
      strands_[r].down = below;
      if (below != kNoIndex) strands_[below].up = r;
      below = r;
    }
    if (below != kNoIndex) strands_[below].up = block.above;
    if (block.above != kNoIndex) strands_[block.above].down = below;
    if (linked_only_ && size_ > kLinkedOnly) build_tree();
  }

  // Checked builds (ARCSWEEP_SWEEP_CHECKS): the strands are in order at p (those below p, then
  // those through it, then those above), and the block found has no neighbour through p.
  void check_order(const RootPoint& p) const {
    int phase = 0;  // 0: below p, 1: through p, 2: above p
    std::size_t i = 0;
    for (std::uint32_t s = bottom_; s != kNoIndex; s = strands_[s].up, ++i) {
      const Comparison c = compare_y_at_x(p, strands_[s].curve);
      const int ph = c == Comparison::Larger ? 0 : (c == Comparison::Equal ? 1 : 2);
      if (ph < phase) fail("status out of order at event " + p.to_string() + ", index " + std::to_string(i));
      phase = ph;
    }
  }
  void check_block(const RootPoint& p, const Block& b) const {
    if ((b.below != kNoIndex && compare_y_at_x(p, strands_[b.below].curve) == Comparison::Equal) ||
        (b.above != kNoIndex && compare_y_at_x(p, strands_[b.above].curve) == Comparison::Equal))
      fail("an unmarked strand through the event " + p.to_string());
  }

 private:
  // While the line holds at most kLinkedOnly strands (a path of an SVG, mostly), p's place is
  // found by a walk up from the bottom and no tree is kept: a tree insert compares the new strand
  // with its neighbours again, and erases rebalance. (A value that picks a data structure.)
  static constexpr std::size_t kLinkedOnly = 32;

  [[noreturn]] static void fail(const std::string& what) {
    std::fprintf(stderr, "arcsweep sweep check: %s\n", what.c_str());
    std::abort();
  }

  // The line outgrew its walks: the tree from here on, built from the links bottom to top.
  void build_tree() {
    b_->position.assign(strands_.slots(), 0);
    std::uint32_t n = 0;
    for (std::uint32_t s = bottom_; s != kNoIndex; s = strands_[s].up) b_->position[s] = ++n;
    building_ = true;
    for (std::uint32_t s = bottom_; s != kNoIndex; s = strands_[s].up) strands_[s].at = tree_.insert(tree_.end(), Slot{s});
    building_ = false;
    linked_only_ = false;
  }

  struct Buffers {
    std::vector<std::uint32_t> position;  // build_tree()'s order, while it runs
  };

  Strands strands_;
  StatusTree tree_;                    // strand ids, bottom to top (once !linked_only_)
  detail::Kept<Buffers> b_;
  std::size_t size_ = 0;               // strands in the line
  std::uint32_t bottom_ = kNoIndex;       // the lowest of them
  const RootPoint* point_ = nullptr;   // the event being processed (for the order)
  VertexId vertex_;                    // its vertex, once numbered
  bool linked_only_ = true;            // no tree yet (tree_ empty)
  bool building_ = false;              // build_tree() is inserting in the order of b_->position

  friend struct StatusLess;
};

// A strand leaving the current event point p is compared with another strand leaving p by the
// order just right of p, and with any other strand by where p lies against it.
bool StatusLess::operator()(const Slot& sa, const Slot& sb) const {
  const StatusLine& l = *line;
  const std::uint32_t a = sa.id, b = sb.id;
  if (l.building_) return l.b_->position[a] < l.b_->position[b];
  const RootPoint& p = *l.point_;
  const bool a_at = l.strands_[a].left_vertex == l.vertex_;
  const bool b_at = l.strands_[b].left_vertex == l.vertex_;
  if (a_at && b_at) return compare_y_right_of(l.strands_[a].curve, l.strands_[b].curve, p) == Comparison::Smaller;
  if (a_at) return compare_y_at_x(p, l.strands_[b].curve) == Comparison::Smaller;
  assert(b_at && "the status line only compares strands with one leaving the event point");
  return compare_y_at_x(p, l.strands_[a].curve) == Comparison::Larger;
}
bool StatusLess::operator()(const Slot& a, const Probe& q) const {
  return compare_y_at_x(*q.p, line->strands_[a.id].curve) == Comparison::Larger;
}

// ---------------------------------------------------------------------------------------------
// The event queue. Subcurves enter the sweep in xy order of their left ends, each when the sweep
// reaches it, and leave it in xy order of their right ends: those are two sorted lists, and the
// queue proper (a map) holds only the pending intersections and the starts of bundles' rests.

class EventQueue {
 public:
  EventQueue(const BigVector<Subcurve>& subcurves, NodeArena& arena)
      : subcurves_(subcurves), events_(XYLess{}, ArenaAllocator<std::pair<const RootPoint, Event>>(&arena)) {
    // (Subcurves that sort_subcurves() put in left-end order need no sort: one pass checks it.)
    if (!contour_orders(subcurves_, b_->order, b_->ends, b_->keys, b_->contour)) {
      bool sorted = true;
      for (std::size_t i = 1; i < subcurves.size() && sorted; ++i)
        sorted = !xy_less(subcurves[i].curve.left(), subcurves[i - 1].curve.left());
      if (sorted) {
        b_->order.resize(subcurves.size());
        std::iota(b_->order.begin(), b_->order.end(), 0u);
      } else {
        ids_by(subcurves_, LeftEnd{}, b_->order, b_->keys);
      }
      ids_by(subcurves_, RightEnd{}, b_->ends, b_->keys);
    }
    // The sort keys are done with: all but a small input's go now, not at the end of the sweep
    // (they would add to its peak memory).
    detail::release_if_large(b_->keys, std::size_t{64} << 10);
  }

  // The next event point: the least of the next left end, the next right end and the first
  // pending point; null when there is none.
  const RootPoint* next() const {
    const RootPoint* next = nullptr;
    const auto consider = [&](const RootPoint& q) {
      if (!next || xy_less(q, *next)) next = &q;
    };
    if (next_start_ < b_->order.size()) consider(subcurves_[b_->order[next_start_]].curve.left());
    if (next_end_ < b_->ends.size()) consider(subcurves_[b_->ends[next_end_]].curve.right());
    if (!events_.empty()) consider(events_.begin()->first);
    return next;
  }

  // Everything at p, the point next() gave (each source's next point is >= p, so "not after p"
  // means "at p"): the queued event, then the subcurves starting at p (start(i), in the order of
  // their left ends), then those ending at p (end(i)).
  template <class Start, class End>
  Event take(const RootPoint& p, const Start& start, const End& end) {
    Event e;
    if (!events_.empty() && !xy_less(p, events_.begin()->first)) {
      auto node = events_.extract(events_.begin());  // (erase() would also find the next node)
      e = std::move(node.mapped());
    }
    for (; next_start_ < b_->order.size() && !xy_less(p, subcurves_[b_->order[next_start_]].curve.left()); ++next_start_)
      start(b_->order[next_start_]);
    for (; next_end_ < b_->ends.size() && !xy_less(p, subcurves_[b_->ends[next_end_]].curve.right()); ++next_end_)
      end(b_->ends[next_end_]);
    return e;
  }

  // A point right of the sweep where subcurves a and b meet.
  void add_crossing(const RootPoint& q, std::uint32_t a, std::uint32_t b) {
    Event& ev = events_[q];
    ev.items.push_back({Event::Through, a});
    ev.items.push_back({Event::Through, b});
  }
  // A strand (the rest of a bundle's member) that starts at q.
  void add_start(const RootPoint& q, std::uint32_t strand) { events_[q].items.push_back({Event::Start, strand}); }

  // The subcurves' ends passed (each subcurve starts once and ends once).
  std::uint64_t passed() const { return next_start_ + next_end_; }

 private:
  struct Buffers {
    std::vector<std::uint32_t> order;  // subcurves in xy order of their left ends
    std::vector<std::uint32_t> ends;   // subcurves in xy order of their right ends
    std::vector<EndKey> keys;          // the sorts' keys
    ContourWork contour;
  };
  const BigVector<Subcurve>& subcurves_;
  detail::Kept<Buffers> b_;
  std::size_t next_start_ = 0, next_end_ = 0;  // the next of each list to reach
  EventMap events_;
};

// ---------------------------------------------------------------------------------------------
// The sweep: one event point at a time through process_event()'s steps.

class Sweep {
 public:
  Sweep(const BigVector<Subcurve>& subcurves, SweepVisitor& visitor, const ProgressFn& progress)
      : meter_(progress, "sweep", 2 * static_cast<std::uint64_t>(subcurves.size())),
        visitor_(visitor),
        subcurves_(subcurves),
        queue_(subcurves, arena_),
        status_(subcurves.size(), arena_),
        tested_(&strands().carrying()) {
    for (std::vector<std::uint32_t>* v : {&b_->starting, &b_->block, &b_->leaving, &b_->bundled}) v->reserve(16);
    b_->ending_at.reserve(16);
    b_->arriving_edges.reserve(16);
    b_->leaving_edges.reserve(16);
  }
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  SweepStats run() {
    while (const RootPoint* next = queue_.next()) {
      const RootPoint p = *next;
      // The subcurves starting at p become strands now; those ending at p are looked up with
      // their strands' generations (a bundle may retire one before its end).
      b_->starting.clear();
      b_->ending_at.clear();
      const Event e = queue_.take(
          p,
          [&](std::uint32_t i) {
            const Subcurve& c = subcurves_[i];
            b_->starting.push_back(strands().open(XCurve(c.curve), Refs(CurveRef{c.input, c.curve.directed_right()}), i));
          },
          [&](std::uint32_t i) {
            const std::uint32_t s = strands().carrying(i);
            if (s != kNoIndex) b_->ending_at.push_back({s, strands()[s].generation});
          });
      process_event(p, e);
      // Behind the sweep line a point is only compared again where a strand starting at it is
      // (rarely exactly); its exact value, if it needed one (degenerate inputs: equal x of
      // distinct crossings), is recomputed then. Kept, it would hold a few hundred bytes per
      // vertex.
      p.forget_exact();
      meter_.update(queue_.passed());
    }
    // Every strand ends at its subcurve's right end; one still in the status line means
    // predicates that contradict each other (a kernel bug, never the input): an error, not a
    // wrong picture.
    if (status_.size() != 0)
      throw std::logic_error("internal error: the sweep ended with " + std::to_string(status_.size()) +
                             " strands still in the status line");
    meter_.finish();
    return stats_;
  }

 private:
  Strands& strands() { return status_.strands(); }
  const Strands& strands() const { return status_.strands(); }

  // One event point p: first what is there (no change to the status line), then the changes.
  void process_event(const RootPoint& p, const Event& e) {
    const std::uint32_t known = mark_known(p, e);
#ifdef ARCSWEEP_SWEEP_DEBUG
    status_.check_order(p);
#endif
    const bool all_marked = known != kNoIndex && strands().bundles() == 0;
    const Block block = status_.locate(p, known, [&](std::uint32_t s) { return through(s, p, all_marked); });
#ifdef ARCSWEEP_SWEEP_DEBUG
    status_.check_block(p, block);
#endif
    list_block(block);
    continue_through(p);
    add_starting(e);
    order_and_bundle(p, b_->leaving);
    const VertexId v = open_vertex();
    report(v, p, block);
    status_.replace(block, b_->block, b_->leaving);
    stats_.max_status = std::max<std::uint64_t>(stats_.max_status, status_.size());
    for (const std::uint32_t s : b_->block) strands().retire(s);  // (after the new strands took their slots)
    intersect_new_neighbours(block, p, v);
  }

  // Numbers the event, and marks the strands known to lie on p: those ending there, and those an
  // intersection put there. Returns one of them (the last), or kNoIndex.
  std::uint32_t mark_known(const RootPoint& p, const Event& e) {
    ++stats_.events;
    event_ = static_cast<std::uint32_t>(stats_.events);
    status_.set_event(&p);
    std::uint32_t known = kNoIndex;
    const auto mark = [&](std::uint32_t s, bool ends) {
      Strand& st = strands()[s];
      if (!st.alive || !st.in_status) return;
      if (st.seen != event_) {
        st.seen = event_;
        st.ends_there = ends;
      }
      known = s;
    };
    for (const EndingAt& x : b_->ending_at)
      if (strands().is_current(x.strand, x.generation)) mark(x.strand, true);
    e.items.for_each([&](const Event::Item& it) {
      if (it.kind == Event::Through && strands().carrying(it.id) != kNoIndex) mark(strands().carrying(it.id), false);
    });
    return known;
  }

  // Whether strand s passes through p. While no bundle is in the status line every strand through
  // p is marked when one is: the strands through p are adjacent just left of p, every adjacent
  // pair was intersected when it became adjacent, and each common point right of that event was
  // queued with both subcurves (which then name their strands). A bundle carries its owner's
  // subcurve only, so an item of another member names no strand: then (and when nothing is
  // marked) the neighbours are tested.
  bool through(std::uint32_t s, const RootPoint& p, bool all_marked) const {
    return strands()[s].seen == event_ ||
           (!all_marked && compare_y_at_x(p, strands()[s].curve) == Comparison::Equal);
  }

  // The block's strands, lo to hi, into b_->block.
  void list_block(const Block& block) {
    std::vector<std::uint32_t>& out = b_->block;
    out.clear();
    if (block.lo != kNoIndex)
      for (std::uint32_t s = block.lo;; s = strands()[s].up) {
        out.push_back(s);
        if (s == block.hi) break;
      }
  }

  // The strands through p that do not end there go on right of p as new strands (their edges end
  // at p): into b_->leaving. The curve moves there (the old strand's edge is reported without it).
  void continue_through(const RootPoint& p) {
    std::vector<std::uint32_t>& leaving = b_->leaving;
    leaving.clear();
    for (const std::uint32_t s : b_->block) {
      if (strands()[s].seen == event_ && strands()[s].ends_there) continue;
      const std::uint32_t rest = strands().open(strands()[s].subcurve);  // (may move the slots)
      Strand &from = strands()[s], &to = strands()[rest];
      to.curve = std::move(from.curve);
      to.curve.set_left(p);
      to.refs = from.refs;
      leaving.push_back(rest);
    }
  }

  // The strands starting at p join b_->leaving: bundles' rests (the event's items), then new
  // subcurves.
  void add_starting(const Event& e) {
    e.items.for_each([&](const Event::Item& it) {
      if (it.kind == Event::Start) b_->leaving.push_back(it.id);
    });
    b_->leaving.insert(b_->leaving.end(), b_->starting.begin(), b_->starting.end());
  }

  // Sort the strands leaving p from bottom to top; strands that coincide to the right of p become
  // one bundle that ends where its shortest member ends (the others start again there).
  void order_and_bundle(const RootPoint& p, std::vector<std::uint32_t>& leaving) {
    if (leaving.size() < 2) return;
    if (leaving.size() == 2) {  // the common case (a path through p): one comparison, not two
      const Comparison c = compare_y_right_of(strands()[leaving[0]].curve, strands()[leaving[1]].curve, p);
      if (c == Comparison::Larger) std::swap(leaving[0], leaving[1]);
      if (c == Comparison::Equal) {
        const std::uint32_t b = bundle(std::vector<std::uint32_t>(leaving.begin(), leaving.end()));
        leaving.assign(1, b);
      }
      return;
    }
    const auto less = [&](std::uint32_t a, std::uint32_t b) {
      return compare_y_right_of(strands()[a].curve, strands()[b].curve, p) == Comparison::Smaller;
    };
    std::sort(leaving.begin(), leaving.end(), less);
    std::vector<std::uint32_t>& out = b_->bundled;
    out.clear();
    for (std::size_t i = 0; i < leaving.size();) {
      std::size_t j = i + 1;
      while (j < leaving.size() && !less(leaving[i], leaving[j])) ++j;  // equal to leaving[i] to the right
      if (j == i + 1) {
        out.push_back(leaving[i]);
      } else {
        out.push_back(bundle(std::vector<std::uint32_t>(leaving.begin() + static_cast<std::ptrdiff_t>(i),
                                                        leaving.begin() + static_cast<std::ptrdiff_t>(j))));
      }
      i = j;
    }
    leaving.swap(out);
  }

  std::uint32_t bundle(const std::vector<std::uint32_t>& members) {
    // The shortest member gives the bundle's extent.
    std::uint32_t shortest = members.front();
    for (const std::uint32_t m : members)
      if (compare_xy(strands()[m].curve.right(), strands()[shortest].curve.right()) == Comparison::Smaller) shortest = m;
    const RootPoint end = strands()[shortest].curve.right();
    XCurve geometry = strands()[shortest].curve.with_ends(strands()[shortest].curve.left(), end);
    const std::uint32_t owner = strands()[shortest].subcurve;
    std::vector<CurveRef> refs;
    struct Rest {
      XCurve curve;
      Refs refs;
      std::uint32_t subcurve;
    };
    std::vector<Rest> rests;
    for (const std::uint32_t m : members) {
      Strand& s = strands()[m];
      const CurveRefs v = s.refs.view();
      refs.insert(refs.end(), v.begin(), v.end());
      if (m != shortest && compare_xy(s.curve.right(), end) != Comparison::Equal)
        rests.push_back({s.curve.with_ends(end, s.curve.right()), s.refs, s.subcurve});
      // (rest strands keep their member's right end)
      strands().retire(m);
    }
    for (Rest& r : rests) queue_.add_start(end, strands().open(std::move(r.curve), std::move(r.refs), r.subcurve));
    const std::uint32_t b = strands().open(std::move(geometry), Refs(std::move(refs)), owner);
    strands().mark_bundle(b);
    return b;
  }

  // p becomes vertex v: the strands leaving it open their edges (numbered in this order).
  VertexId open_vertex() {
    const VertexId v(vertex_count_++);
    status_.set_vertex(v);
    const std::vector<std::uint32_t>& leaving = b_->leaving;
    for (std::uint32_t k = 0; k < leaving.size(); ++k) {
      Strand& st = strands()[leaving[k]];
      st.left_vertex = v;
      st.left_rank = k;
      st.edge = EdgeId(edge_count_++);
    }
    return v;
  }

  // The visitor's view of vertex v: the edges of the block's strands end here, those of the
  // leaving strands start here.
  void report(VertexId v, const RootPoint& p, const Block& block) {
    const auto edge = [&](std::uint32_t s) {
      const Strand& st = strands()[s];
      return SweepEdge{st.edge, st.left_vertex, st.left_rank, st.subcurve, st.refs.view()};
    };
    std::vector<SweepEdge>& arriving = b_->arriving_edges;
    std::vector<SweepEdge>& leaving = b_->leaving_edges;
    arriving.clear();
    leaving.clear();
    for (const std::uint32_t s : b_->block) arriving.push_back(edge(s));
    for (const std::uint32_t s : b_->leaving) leaving.push_back(edge(s));
    const EdgeId below = b_->block.empty() && block.below != kNoIndex ? strands()[block.below].edge : EdgeId();
    visitor_.event(SweepEvent{v, p, {arriving.data(), arriving.size()}, {leaving.data(), leaving.size()}, below});
  }

  // New neighbours: the strands around the block, and consecutive strands inside it (curves that
  // leave p together can meet again: an arc and a segment, or two arcs).
  void intersect_new_neighbours(const Block& block, const RootPoint& p, VertexId v) {
    std::uint32_t s = block.below != kNoIndex ? block.below : b_->leaving.empty() ? kNoIndex : b_->leaving.front();
    while (s != kNoIndex && s != block.above) {
      const std::uint32_t next = strands()[s].up;
      if (next == kNoIndex) break;
      intersect_neighbours(s, next, p, v);
      s = next;
    }
  }

  // Intersections of two neighbours right of p become events that know both subcurves. When both
  // strands leave p (p is a known common point), the computed copy of p is recognised by its
  // enclosure instead of by an exact comparison: two lines meet only there, and of two points of a
  // circle with a line or a circle, p is the one whose enclosure meets p's.
  // Whether a segment piece ends where its input segment does (always, for build_arrangement's).
  static bool ends_as_input(const XCurve& c) { return c.right().is_double() && c.right().to_point() == c.line_b(); }

  void intersect_neighbours(std::uint32_t a, std::uint32_t b, const RootPoint& p, VertexId v) {
    const Strand& sa = strands()[a];
    const Strand& sb = strands()[b];
    const bool both_leave_p = sa.left_vertex == v && sb.left_vertex == v;
    const bool segments = sa.curve.is_segment() && sb.curve.is_segment();
    if (both_leave_p && segments) return;
    const std::uint32_t group = subcurves_[sa.subcurve].group;
    if (group != 0 && group == subcurves_[sb.subcurve].group) return;  // (edges of one arrangement)
    // A pair of subcurves that meets right of p is intersected once: every such point was
    // registered the first time they were neighbours (by subcurve, so it survives later splits).
    // Two segments that do not are not remembered (most pairs of short segments): testing them
    // again finds nothing again, and costs less than the table's upkeep.
    std::uint64_t key = 0;
    if (sa.subcurve != sb.subcurve) {
      key = (static_cast<std::uint64_t>(std::min(sa.subcurve, sb.subcurve)) << 32) | (std::max(sa.subcurve, sb.subcurve) + 1u);
      if (tested_.contains(key)) return;
    }
    ++stats_.intersection_tests;
    XIntersection& x = b_->crossing;
    if (segments && ends_as_input(sa.curve) && ends_as_input(sb.curve)) {
      // Both strands run from a left end not after p to their input's right end (splits and
      // bundles keep it), so a crossing of the inputs right of p is on both: kept below.
      intersect_input_segments(sa.curve, sb.curve, &x);
    } else {  // (arcs; and pieces of segments given as such, build_arrangement_from's edges of other arrangements)
      intersect(sa.curve, sb.curve, &x);
    }
    assert(!x.overlap || compare_xy(x.overlap_right, p) != Comparison::Larger);
    if (both_leave_p) {
      std::size_t near = 0, which = 0;
      for (std::size_t i = 0; i < x.points.size(); ++i)
        if (x.points[i].point.enclosure_meets(p)) ++near, which = i;
      if (near == 1) x.points.erase(x.points.begin() + static_cast<std::ptrdiff_t>(which));
    }
    bool registered = false;
    for (const RootIntersection& r : x.points)
      if (compare_xy(r.point, p) == Comparison::Larger) {
        registered = true;
        // Two segments that end at the point they meet (two sides of a path meeting at their
        // right ends): it is an event already, where both strands are listed as ending.
        if (segments && r.point.is_double() && r.point.to_point() == sa.curve.right().to_point() &&
            r.point.to_point() == sb.curve.right().to_point())
          continue;
        queue_.add_crossing(r.point, sa.subcurve, sb.subcurve);
      }
    // (Arcs are remembered either way: testing them again costs more than remembering them.)
    if (key != 0 && (registered || !segments)) tested_.insert(key);
  }

  // What the sweep's steps keep between events, and the thread between sweeps.
  struct Buffers {
    std::vector<std::uint32_t> starting;  // the strands of the subcurves starting at the event
    std::vector<EndingAt> ending_at;      // the strands of those ending there, with their generations
    std::vector<std::uint32_t> block;     // the strands through the event, bottom to top
    std::vector<std::uint32_t> leaving;   // the strands leaving it, bottom to top
    std::vector<std::uint32_t> bundled;   // order_and_bundle's output
    std::vector<SweepEdge> arriving_edges, leaving_edges;  // report()'s
    XIntersection crossing;               // intersect_neighbours' result
    BigVector<std::uint64_t> pairs;       // tested_'s table
  };

  ProgressMeter meter_;  // first: its 0 is reported before the queue's sorts
  SweepVisitor& visitor_;
  const BigVector<Subcurve>& subcurves_;
  detail::Kept<Buffers> b_;
  NodeArena arena_;      // before the containers whose nodes it holds
  EventQueue queue_;
  StatusLine status_;
  PairSet tested_;       // pairs of subcurves already intersected
  std::uint32_t event_ = 0;  // the event being processed (numbered from 1)
  std::uint32_t vertex_count_ = 0, edge_count_ = 0;
  SweepStats stats_;
};

}  // namespace

SweepStats sweep(const BigVector<Subcurve>& subcurves, SweepVisitor& visitor, const ProgressFn& progress) {
  return Sweep(subcurves, visitor, progress).run();
}

void sort_subcurves(BigVector<Subcurve>& subcurves) {
  std::vector<std::uint32_t> order;
  {
    std::vector<EndKey> keys;
    ids_by(subcurves, LeftEnd{}, order, keys);
  }
  // Permute in place, cycle by cycle (a second array of subcurves would raise the peak memory):
  // position k takes the subcurve order[k]; `order` marks the positions done with kNoIndex.
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    if (order[k] == kNoIndex || order[k] == k) continue;
    Subcurve held = std::move(subcurves[k]);
    std::uint32_t at = k;
    while (order[at] != k) {
      const std::uint32_t from = order[at];
      subcurves[at] = std::move(subcurves[from]);
      order[at] = kNoIndex;
      at = from;
    }
    subcurves[at] = std::move(held);
    order[at] = kNoIndex;
  }
}

}  // namespace arcsweep
