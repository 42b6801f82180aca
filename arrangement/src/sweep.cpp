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

Piece::Piece(const Segment& s, std::uint32_t in) : curve(x_monotone_segment(s)), input(in) {}

Pieces make_pieces(const std::vector<CurveRecord>& records, ProgressMeter* meter) {
  Pieces out;
  make_pieces(records, out, meter);
  return out;
}

void make_pieces(const std::vector<CurveRecord>& records, Pieces& out, ProgressMeter* meter) {
  if (records.size() >= (std::size_t{1} << 31))  // CurveRef keeps a record's index in 31 bits
    throw std::length_error("arrangement: " + std::to_string(records.size()) + " records; at most 2^31 - 1 are supported");
  out.pieces.clear();
  out.curves = out.skipped = 0;
  out.skipped_records.clear();
  out.pieces.reserve(records.size() + records.size() / 4);
  for (std::uint32_t i = 0; i < records.size(); ++i) {
    if (meter) meter->update(i);
    const std::size_t before = out.pieces.size();
    const auto add = [&](std::vector<XCurve> xs) {
      for (XCurve& x : xs) out.pieces.emplace_back(std::move(x), i);
    };
    if (const auto* s = std::get_if<Segment>(&records[i])) {
      if (!s->is_degenerate()) out.pieces.emplace_back(*s, i);  // (in place: a piece is 120 bytes)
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
    if (out.pieces.size() == before) {
      ++out.skipped;
      out.skipped_records.push_back(i);
    } else {
      ++out.curves;
    }
  }
}

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// The piece ids in the xy order of end(piece), ties by id, into ids. When all those ends are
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
void ids_by(const BigVector<Piece>& pieces, End end, std::vector<std::uint32_t>& ids, std::vector<EndKey>& keys) {
  const std::uint32_t n = static_cast<std::uint32_t>(pieces.size());
  ids.resize(n);
  const bool all_double = std::all_of(pieces.begin(), pieces.end(), [&](const Piece& p) { return end(p).is_double(); });
  if (all_double) {
    keys.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) {
      const Point p = end(pieces[k]).to_point();
      keys[k] = {p.x, p.y, k};
    }
    std::sort(keys.begin(), keys.end(), EndKeyLess{});
    for (std::uint32_t k = 0; k < n; ++k) ids[k] = keys[k].i;
  } else {
    std::iota(ids.begin(), ids.end(), 0u);
    std::sort(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
      const RootPoint &pa = end(pieces[a]), &pb = end(pieces[b]);
      return xy_less(pa, pb) || (!xy_less(pb, pa) && a < b);
    });
  }
}
// Both orders of ids_by (left ends into left, right ends into right) from one sort, when the
// pieces are closed runs of segments with double ends (a flattened path): every piece's target is
// the next piece's source, or, at the end of a run, its first piece's. The sources are then all
// the end points, and sorted once they give both orders: at each point in xy order, the pieces
// whose source it is (piece k) and whose target it is (the piece before k in its run) take their
// places in the left or the right order by their direction, ties by id.
// False (nothing done) when the pieces are not such runs.
struct ContourWork {
  std::vector<std::uint32_t> prev, left, right;  // (left, right: one point's pieces, when several)
  std::vector<std::uint8_t> rightward;          // per piece: directed_right()
};
bool contour_orders(const BigVector<Piece>& pieces, std::vector<std::uint32_t>& left, std::vector<std::uint32_t>& right,
                    std::vector<EndKey>& keys, ContourWork& w) {
  const std::uint32_t n = static_cast<std::uint32_t>(pieces.size());
  w.prev.resize(n);
  w.rightward.resize(n);
  keys.resize(n);
  for (std::uint32_t k = 0, first = 0; k < n; ++k) {
    const XCurve& c = pieces[k].curve;
    if (!c.is_segment() || !c.left().is_double() || !c.right().is_double()) return false;
    const Point p = c.source().to_point(), t = c.target().to_point();
    keys[k] = {p.x, p.y, k};
    w.rightward[k] = c.directed_right();
    if (k > first) w.prev[k] = k - 1;
    const XCurve* after = k + 1 < n ? &pieces[k + 1].curve : nullptr;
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
    if (j == i + 1) {  // one source here: its piece k, and the piece p ending here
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
  const RootPoint& operator()(const Piece& p) const { return p.curve.left(); }
};
struct RightEnd {
  const RootPoint& operator()(const Piece& p) const { return p.curve.right(); }
};
// Marks of a strand at event number m: m listed as ending there (before locate), m + kEnds: ends
// there and is in the block, m + kThrough: known to pass through. Event numbers step by 4.
constexpr std::uint32_t kEnds = 1, kThrough = 2;
// The input curves along a strand never change when it is split, so the pieces share them: one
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
    if (left_ < size) {  // after the inline first chunk, chunks of 4 KiB doubling up to 256 KiB (not zeroed)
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
  Block first_[128];  // the first chunk, 2 KiB, inline: a small sweep (a path of an SVG) mallocs none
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
// (the rests of bundles) and the pieces found to pass through it (intersection points). Knowing
// them saves the exact "is p on this curve" tests that a search of the status line would otherwise
// need. (The pieces starting and ending at p the sweep reads from its two orders: Sweep::starting_,
// ending_at_.)
struct Event {
  enum Kind : std::uint32_t { Start, Through };
  struct Item {
    Kind kind;
    std::uint32_t id;  // strand (Start) or piece (Through)
  };
  // Most events list at most four items (a crossing: two pieces); those live inline.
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

class Sweep;
// The status line: strands from bottom to top, linked to their neighbours (Strand::down, up), and,
// once more than Sweep::kLinkedOnly are active, also in a balanced tree (std::set) for the
// searches. The tree's order is decided only between a strand that leaves the current event point
// and another strand (std::set compares the value being inserted with its would-be neighbours, and
// lower_bound compares a Probe), so the comparator never has to compare two curves at an arbitrary
// abscissa (the one exception: the tree's build from the links, by their order). Walks along the
// line read strand records instead of stepping through the tree.
struct Probe {
  const RootPoint* p;
};
// A node of the status line. The strand id is mutable: when a block of strands through an event is
// replaced by as many strands leaving it (a crossing), the nodes are reused in place, in order,
// without a comparison or an allocation.
struct Slot {
  mutable std::uint32_t id;
  operator std::uint32_t() const { return id; }  // NOLINT: a slot is its strand
};
struct StatusLess {
  const Sweep* sweep;
  using is_transparent = void;
  bool operator()(const Slot& a, const Slot& b) const;
  bool operator()(const Slot& a, const Probe& q) const;  // a below q.p (for lower_bound)
};
using Status = std::set<Slot, StatusLess, ArenaAllocator<Slot>>;
using StatusIter = Status::iterator;

// An active curve of the status line: a piece, or a bundle of coinciding pieces. Slots of closed
// strands are reused; `generation` tells a stale reference (in an event) from a live one.
struct Strand {
  XCurve curve;                       // left end = where it started, right end = where it ends
  Refs refs;                          // input curves running along it (shared by its splits)
  std::uint32_t left_vertex = kNone;  // set when it leaves a vertex
  std::uint32_t left_rank = 0;
  std::vector<std::uint32_t> below_of;  // vertices right above it, waiting for its edge id
  std::uint32_t piece = 0;              // the input piece whose support it lies on
  std::uint32_t opened = kNone;         // its edge's opening number (SweepVisitor::strands)
  bool in_status = false;               // in the status line (then `at` is its place there)
  std::uint32_t generation = 0;         // bumped when the slot is reused
  std::uint32_t mark = 0;               // event number that last listed it as ending there
  bool alive = false;                   // false once closed or merged into a bundle
  bool bundle = false;                  // a bundle of coinciding pieces (Sweep::bundles_ counts them)
  StatusIter at;                        // its node in the status line, when in_status
  // Its neighbours in the status line (strand ids, kNone at the ends), when in_status: the
  // sweep's walks follow these instead of stepping through the tree.
  std::uint32_t down = kNone, up = kNone;
};

// Open-addressing set of 64-bit keys (pairs of pieces whose meeting points right of the sweep are
// registered as events); key 0 is never used.
// A pair matters only while both pieces are active (live[piece] != kNone): when the table is half
// full, the others are dropped, and it doubles only if a quarter is still in use, so it holds
// about as many pairs as are active, not every pair ever tested. (A dropped pair that meets again
// is intersected again: its points are found again and their events dedupe them.)
class PairSet {
 public:
  explicit PairSet(const std::vector<std::uint32_t>* live) : live_(live) {}
  // Trades its table with v, empty afterwards (a kept table's capacity is reused).
  void swap_slots(BigVector<std::uint64_t>& v) {
    slots_.swap(v);
    slots_.clear();
    size_ = 0;
  }
  bool contains(std::uint64_t key) const {
    if (size_ == 0) return false;
    for (std::size_t i = hash(key) & (slots_.size() - 1); slots_[i] != 0; i = (i + 1) & (slots_.size() - 1))
      if (slots_[i] == key) return true;
    return false;
  }
  // pre: !contains(key)
  void insert(std::uint64_t key) {
    if ((size_ + 1) * 2 > slots_.size()) rehash();
    std::size_t i = hash(key) & (slots_.size() - 1);
    while (slots_[i] != 0) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = key;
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
    return (*live_)[static_cast<std::uint32_t>(k >> 32)] != kNone && (*live_)[static_cast<std::uint32_t>(k) - 1u] != kNone;
  }
  void rehash() {
    if (slots_.empty()) {  // the first insert: in the capacity the slots already have
      slots_.assign(16, 0);
      size_ = 0;
      return;
    }
    std::size_t kept = 0;
    for (const std::uint64_t k : slots_) kept += k != 0 && active(k);
    BigVector<std::uint64_t> old = std::move(slots_);
    std::size_t n = old.empty() ? 16 : old.size();
    if ((kept + 1) * 4 > n) n *= 2;
    slots_.assign(n, 0);
    size_ = 0;
    for (const std::uint64_t k : old)
      if (k != 0 && active(k)) insert(k);
  }
  const std::vector<std::uint32_t>* live_;
  BigVector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};

// A strand ending at the current event, and its generation then.
struct EndingAt {
  std::uint32_t strand, generation;
};

// What a sweep keeps per thread between calls (thread_work.hpp): its lists and tables.
struct SweepWork {
  std::vector<Strand> strands;
  std::vector<std::uint32_t> order, ends, free, live, ending, right, bundled, opened_left, starting;
  std::vector<EndingAt> ending_at;
  std::vector<SweepVisitor::Opened> opened_right;
  std::vector<EndKey> keys;
  ContourWork contour;
  BigVector<std::uint64_t> pairs;
  XIntersection crossing;  // (its points only: Sweep keeps its own overlap ends)
  void trim() {
    detail::release_if_large(strands);
    for (std::vector<std::uint32_t>* v : {&order, &ends, &free, &live, &ending, &right, &bundled, &opened_left, &starting})
      detail::release_if_large(*v);
    detail::release_if_large(ending_at);
    detail::release_if_large(opened_right);
    detail::release_if_large(keys);
    for (std::vector<std::uint32_t>* v : {&contour.prev, &contour.left, &contour.right}) detail::release_if_large(*v);
    detail::release_if_large(contour.rightward);
    detail::release_if_large(pairs);
    detail::release_if_large(crossing.points);
    crossing.overlap = false;
  }
};

class Sweep {
 public:
  // Pieces enter the sweep in xy order of their left ends, each when the sweep reaches it, and
  // leave it in xy order of their right ends: the event queue holds only pending intersections
  // (and the starts of bundles' rests), and strand slots only the active strands.
  Sweep(const BigVector<Piece>& pieces, SweepVisitor& visitor, const ProgressFn& progress)
      : meter_(progress, "sweep", 2 * static_cast<std::uint64_t>(pieces.size())),
        visitor_(visitor),
        pieces_(pieces),
        events_(XYLess{}, ArenaAllocator<std::pair<const RootPoint, Event>>(&arena_)),
        status_(StatusLess{this}, ArenaAllocator<Slot>(&arena_)),
        tested_(&live_),
        wants_strands_(visitor.wants_strands()),
        wants_edges_(visitor.wants_edges()) {
    // The lists are the thread's kept ones (trim() emptied them), swapped in here and back out by
    // the destructor: members, not references, so that the hot loops read them directly.
    swap_lists();
    live_.assign(pieces.size(), kNone);
    // Room for the strands of a small sweep (at most one per piece and its splits in flight),
    // so that their slots do not grow by copies; a large one grows as its status line does.
    strands_.reserve(std::min<std::size_t>(pieces.size() + 4, 256));
    for (std::vector<std::uint32_t>* v : {&free_, &ending_, &right_, &bundled_, &starting_}) v->reserve(16);
    ending_at_.reserve(16);
    if (wants_strands_) {
      opened_left_.reserve(16);
      opened_right_.reserve(16);
    }
    // (Pieces that sort_pieces() put in left-end order need no sort: one pass checks it.)
    if (!contour_orders(pieces_, order_, ends_, work_->keys, work_->contour)) {
      bool sorted = true;
      for (std::size_t i = 1; i < pieces.size() && sorted; ++i) sorted = !xy_less(pieces[i].curve.left(), pieces[i - 1].curve.left());
      if (sorted) {
        order_.resize(pieces.size());
        std::iota(order_.begin(), order_.end(), 0u);
      } else {
        ids_by(pieces_, LeftEnd{}, order_, work_->keys);
      }
      ids_by(pieces_, RightEnd{}, ends_, work_->keys);
    }
    // The sort keys are done with: all but a small input's go now, not at the end of the sweep
    // (they would add 24 bytes per piece to its peak; 64 KiB is about 2,700 pieces).
    detail::release_if_large(work_->keys, std::size_t{64} << 10);
  }

  ~Sweep() { swap_lists(); }
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  SweepStats run() {
    for (;;) {
      // The next event point: the least of the next left end, the next right end and the first
      // pending intersection (the queue holds only those, and the starts of bundles' rests).
      const RootPoint* next = nullptr;
      const auto consider = [&](const RootPoint& q) {
        if (!next || xy_less(q, *next)) next = &q;
      };
      if (next_start_ < order_.size()) consider(pieces_[order_[next_start_]].curve.left());
      if (next_end_ < ends_.size()) consider(pieces_[ends_[next_end_]].curve.right());
      if (!events_.empty()) consider(events_.begin()->first);
      if (!next) break;
      const RootPoint p = *next;
      // Everything at p (each source's next point is >= p, so "not after p" means "at p"): the
      // queued event, then the pieces starting at p (made strands now), then the strands ending.
      starting_.clear();
      ending_at_.clear();
      Event e;
      if (!events_.empty() && !xy_less(p, events_.begin()->first)) {
        auto node = events_.extract(events_.begin());  // (erase() would also find the next node)
        e = std::move(node.mapped());
      }
      for (; next_start_ < order_.size() && !xy_less(p, pieces_[order_[next_start_]].curve.left()); ++next_start_) {
        const std::uint32_t i = order_[next_start_];
        const Piece& pc = pieces_[i];
        starting_.push_back(new_strand(XCurve(pc.curve), Refs(CurveRef{pc.input, pc.curve.directed_right()}), i));
      }
      for (; next_end_ < ends_.size() && !xy_less(p, pieces_[ends_[next_end_]].curve.right()); ++next_end_) {
        const std::uint32_t s = live_[ends_[next_end_]];
        if (s != kNone) ending_at_.push_back({s, strands_[s].generation});
      }
      process_event(p, e);
      // Behind the sweep line a point is only compared again where a strand starting at it is
      // (rarely exactly); its exact value, if it needed one (degenerate inputs: equal x of
      // distinct crossings), is recomputed then. Kept, it would hold ~200 bytes per vertex.
      p.forget_exact();
      // Progress: the piece ends passed (each piece starts once and ends once), one comparison.
      meter_.update(next_start_ + next_end_);
    }
    // Every strand ends at its piece's right end; one still in the status line means predicates
    // that contradict each other (a kernel bug, never the input): an error, not a wrong picture.
    if (status_size_ != 0)
      throw std::logic_error("internal error: the sweep ended with " + std::to_string(status_size_) +
                             " strands still in the status line");
    meter_.finish();
    return stats_;
  }

 private:
  // 1. find the strands through p; 2. close them (edges) and split those that go on;
  // 3. order and bundle the strands leaving p; 4. report the vertex; 5. replace the range in the
  // status line; 6. test the new neighbours for intersections right of p.
  void process_event(const RootPoint& p, const Event& e) {
    ++stats_.events;
    const std::uint32_t mark = static_cast<std::uint32_t>(stats_.events) * 4;
    current_ = &p;
    for (const EndingAt& x : ending_at_)
      if (is_current(x.strand, x.generation)) strands_[x.strand].mark = mark;
    const Block block = locate(p, e, mark);  // the strands through p, and those around them

    std::vector<std::uint32_t>& ending = ending_;  // bottom to top
    std::vector<std::uint32_t>& right = right_;    // strands leaving p
    ending.clear();
    if (block.lo != kNone)
      for (std::uint32_t s = block.lo;; s = strands_[s].up) {
        ending.push_back(s);
        if (s == block.hi) break;
      }
    right.clear();
    for (const std::uint32_t s : ending) {
      if (strands_[s].mark != mark + kEnds) {
        // Passes through p: its part right of p goes on as a new strand. The curve moves there
        // (closing the old strand reports its edge without it).
        const std::uint32_t rest = new_slot(strands_[s].piece);  // (may move strands_)
        Strand &from = strands_[s], &to = strands_[rest];
        to.curve = std::move(from.curve);
        to.curve.set_left(p);
        to.refs = from.refs;
        right.push_back(rest);
      }
    }
    e.items.for_each([&](const Event::Item& it) {
      if (it.kind == Event::Start) right.push_back(it.id);
    });
    right.insert(right.end(), starting_.begin(), starting_.end());
    order_and_bundle(p, right);

    const std::uint32_t v = vertex_count_++;
    current_vertex_ = v;
    visitor_.vertex(v, p, static_cast<std::uint32_t>(ending.size()), static_cast<std::uint32_t>(right.size()));
    if (wants_edges_ && ending.empty() && block.below != kNone) strands_[block.below].below_of.push_back(v);
    if (wants_strands_) report_strands(v, block.below);
    for (std::uint32_t k = 0; k < right.size(); ++k) {
      strands_[right[k]].left_vertex = v;
      strands_[right[k]].left_rank = k;
    }

    // Replace the block by the strands leaving p, in order: reuse its nodes, then erase the extra
    // ones or insert the extra strands right before the strand above the block; link them.
    for (const std::uint32_t s : ending) strands_[s].in_status = false;
    if (linked_only_) {
      for (const std::uint32_t r : right) strands_[r].in_status = true;
    } else {
      std::size_t k = 0;
      for (; k < right.size() && k < ending.size(); ++k) {
        const StatusIter node = strands_[ending[k]].at;
        node->id = right[k];
        strands_[right[k]].at = node;
        strands_[right[k]].in_status = true;
      }
      for (std::size_t j = k; j < ending.size(); ++j) status_.erase(strands_[ending[j]].at);
      const StatusIter after = block.above != kNone ? strands_[block.above].at : status_.end();
      for (; k < right.size(); ++k) {
        strands_[right[k]].at = status_.insert(after, Slot{right[k]});
        strands_[right[k]].in_status = true;
      }
    }
    status_size_ = status_size_ + right.size() - ending.size();
    if (block.below == kNone) bottom_ = right.empty() ? block.above : right.front();
    std::uint32_t below = block.below;
    for (const std::uint32_t r : right) {
      strands_[r].down = below;
      if (below != kNone) strands_[below].up = r;
      below = r;
    }
    if (below != kNone) strands_[below].up = block.above;
    if (block.above != kNone) strands_[block.above].down = below;
    if (linked_only_ && status_size_ > kLinkedOnly) build_tree();
    stats_.max_status = std::max<std::uint64_t>(stats_.max_status, status_size_);
    // Closing frees the slots, so it comes after the new strands took theirs.
    for (std::uint32_t k = 0; k < ending.size(); ++k) close_strand(ending[k], v, k);

    // New neighbours: the strands around the block, and consecutive strands inside it (curves that
    // leave p together can meet again: an arc and a segment, or two arcs).
    std::uint32_t s = block.below != kNone ? block.below : right.empty() ? kNone : right.front();
    while (s != kNone && s != block.above) {
      const std::uint32_t next = strands_[s].up;
      if (next == kNone) break;
      find_intersections(s, next, p, v);
      s = next;
    }
  }

  // The status line outgrew its walks: the tree from here on, built from the links bottom to top
  // (ordered by that position while it is built, the only time two strands are compared that way).
  void build_tree() {
    building_.assign(strands_.size(), 0);
    std::uint32_t n = 0;
    for (std::uint32_t s = bottom_; s != kNone; s = strands_[s].up) building_[s] = ++n;
    const std::uint32_t v = current_vertex_;
    current_vertex_ = kBuilding;  // (StatusLess then orders by building_)
    for (std::uint32_t s = bottom_; s != kNone; s = strands_[s].up) strands_[s].at = status_.insert(status_.end(), Slot{s});
    current_vertex_ = v;
    building_.clear();
    linked_only_ = false;
  }
  static constexpr std::uint32_t kBuilding = kNone - 1;  // no vertex has this number

  void swap_lists() {
    SweepWork& w = *work_;
    order_.swap(w.order);
    ends_.swap(w.ends);
    strands_.swap(w.strands);
    free_.swap(w.free);
    live_.swap(w.live);
    ending_.swap(w.ending);
    right_.swap(w.right);
    bundled_.swap(w.bundled);
    starting_.swap(w.starting);
    ending_at_.swap(w.ending_at);
    opened_left_.swap(w.opened_left);
    opened_right_.swap(w.opened_right);
    crossing_.points.swap(w.crossing.points);  // (the rest of it is set by every use)
    tested_.swap_slots(w.pairs);
  }

  // SweepVisitor::strands for the event just reported as vertex v (ending_ and right_ in order).
  void report_strands(std::uint32_t v, std::uint32_t below) {
    opened_left_.clear();
    for (const std::uint32_t s : ending_) opened_left_.push_back(strands_[s].opened);
    opened_right_.clear();
    for (const std::uint32_t s : right_) {
      Strand& st = strands_[s];
      st.opened = opened_count_++;
      opened_right_.push_back(SweepVisitor::Opened{st.opened, crossing_number(st.refs.view()), st.piece});
    }
    const std::uint32_t b = ending_.empty() && below != kNone ? strands_[below].opened : SweepVisitor::kNoEdge;
    visitor_.strands(v, opened_left_.data(), opened_left_.size(), opened_right_.data(), opened_right_.size(), b);
  }

  bool is_current(std::uint32_t s, std::uint32_t generation) const {
    return strands_[s].alive && strands_[s].generation == generation;
  }

  // The strands through p, lo to hi (lo == kNone: none), and the strands right below and above
  // them (or, with none, below and above p); kNone where there is none.
  struct Block {
    std::uint32_t lo = kNone, hi = kNone, below = kNone, above = kNone;
  };

  // The strands through p are a contiguous block of the status line (every strand below p is
  // below every strand through p just left of p, and so on).
  Block locate(const RootPoint& p, const Event& e, std::uint32_t mark) {
#ifdef ARCSWEEP_SWEEP_DEBUG
    {
      int phase = 0;  // 0: below p, 1: through p, 2: above p
      std::size_t i = 0;
      for (std::uint32_t s = bottom_; s != kNone; s = strands_[s].up) {
        const Comparison c = compare_y_at_x(p, strands_[s].curve);
        const int ph = c == Comparison::Larger ? 0 : (c == Comparison::Equal ? 1 : 2);
        if (ph < phase) {
          std::fprintf(stderr, "status out of order at event %s, index %zu of %zu\n", p.to_string().c_str(), i, status_size_);
          std::abort();
        }
        phase = ph;
        ++i;
      }
    }
#endif
    // Strands known to pass through p (they end there, or an intersection put them there) are
    // marked; any one of them gives the block by walking to its ends; a neighbour that is not
    // marked is tested (an unknown curve through p, e.g. one whose interior holds an endpoint).
    std::uint32_t known = kNone;
    const auto take = [&](std::uint32_t s) {
      Strand& st = strands_[s];
      if (!st.alive || !st.in_status) return;
      if (st.mark == mark) st.mark = mark + kEnds;  // ends here (marked before) and is in the block
      else if (st.mark != mark + kEnds) st.mark = mark + kThrough;
      known = s;
    };
    for (const EndingAt& x : ending_at_)
      if (is_current(x.strand, x.generation)) take(x.strand);
    e.items.for_each([&](const Event::Item& it) {
      if (it.kind == Event::Through && live_[it.id] != kNone) take(live_[it.id]);
    });
    // While no bundle is in the status line every strand through p is marked when one is: the
    // strands through p are adjacent just left of p, every adjacent pair was intersected when it
    // became adjacent, and each common point right of that event was queued with both pieces
    // (which then name their strands). A bundle carries its owner's piece only, so an item of
    // another member names no strand: then (and when nothing is marked) the neighbours are tested.
    const bool all_marked = known != kNone && bundles_ == 0;
    const auto through = [&](std::uint32_t s) {
      const std::uint32_t m = strands_[s].mark;
      return m == mark + kEnds || m == mark + kThrough ||
             (!all_marked && compare_y_at_x(p, strands_[s].curve) == Comparison::Equal);
    };
    Block b;
    if (known != kNone) {
      b.lo = b.hi = known;
    } else {
      // The first strand not below p, and where p lies against it.
      std::uint32_t first = kNone, last = kNone;
      Comparison c = Comparison::Larger;
      if (linked_only_) {  // a walk up from the lowest strand
        for (first = bottom_; first != kNone; first = strands_[first].up) {
          c = compare_y_at_x(p, strands_[first].curve);
          if (c != Comparison::Larger) break;
          last = first;
        }
      } else {
        const StatusIter it = status_.lower_bound(Probe{&p});
        if (it != status_.end()) {
          first = *it;
          c = compare_y_at_x(p, strands_[first].curve);
        } else if (!status_.empty()) {
          last = *status_.rbegin();  // the highest strand (the tree keeps it)
        }
      }
      if (first == kNone) {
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
    while (strands_[b.lo].down != kNone && through(strands_[b.lo].down)) b.lo = strands_[b.lo].down;
    while (strands_[b.hi].up != kNone && through(strands_[b.hi].up)) b.hi = strands_[b.hi].up;
    b.below = strands_[b.lo].down;
    b.above = strands_[b.hi].up;
#ifdef ARCSWEEP_SWEEP_DEBUG
    // The claim behind all_marked: the unmarked neighbours do not pass through p.
    if ((b.below != kNone && compare_y_at_x(p, strands_[b.below].curve) == Comparison::Equal) ||
        (b.above != kNone && compare_y_at_x(p, strands_[b.above].curve) == Comparison::Equal)) {
      std::fprintf(stderr, "an unmarked strand through the event %s\n", p.to_string().c_str());
      std::abort();
    }
#endif
    return b;
  }

  // Sort the strands leaving p from bottom to top; strands that coincide to the right of p become
  // one bundle that ends where its shortest member ends (the others start again there).
  void order_and_bundle(const RootPoint& p, std::vector<std::uint32_t>& right) {
    if (right.size() < 2) return;
    if (right.size() == 2) {  // the common case (a path through p): one comparison, not two
      const Comparison c = compare_y_right_of(strands_[right[0]].curve, strands_[right[1]].curve, p);
      if (c == Comparison::Larger) std::swap(right[0], right[1]);
      if (c == Comparison::Equal) {
        const std::uint32_t b = bundle(std::vector<std::uint32_t>(right.begin(), right.end()));
        right.assign(1, b);
      }
      return;
    }
    const auto less = [&](std::uint32_t a, std::uint32_t b) {
      return compare_y_right_of(strands_[a].curve, strands_[b].curve, p) == Comparison::Smaller;
    };
    std::sort(right.begin(), right.end(), less);
    std::vector<std::uint32_t>& out = bundled_;
    out.clear();
    for (std::size_t i = 0; i < right.size();) {
      std::size_t j = i + 1;
      while (j < right.size() && !less(right[i], right[j])) ++j;  // equal to right[i] to the right
      if (j == i + 1) {
        out.push_back(right[i]);
      } else {
        out.push_back(bundle(std::vector<std::uint32_t>(right.begin() + static_cast<std::ptrdiff_t>(i),
                                                        right.begin() + static_cast<std::ptrdiff_t>(j))));
      }
      i = j;
    }
    right.swap(out);
  }

  std::uint32_t bundle(const std::vector<std::uint32_t>& members) {
    // The shortest member gives the bundle's extent.
    std::uint32_t shortest = members.front();
    for (const std::uint32_t m : members)
      if (compare_xy(strands_[m].curve.right(), strands_[shortest].curve.right()) == Comparison::Smaller) shortest = m;
    const RootPoint end = strands_[shortest].curve.right();
    XCurve geometry = strands_[shortest].curve.with_ends(strands_[shortest].curve.left(), end);
    const std::uint32_t owner = strands_[shortest].piece;
    std::vector<CurveRef> refs;
    std::vector<std::pair<XCurve, std::pair<Refs, std::uint32_t>>> rests;
    for (const std::uint32_t m : members) {
      Strand& s = strands_[m];
      const CurveRefs v = s.refs.view();
      refs.insert(refs.end(), v.begin(), v.end());
      if (m != shortest && compare_xy(s.curve.right(), end) != Comparison::Equal)
        rests.push_back({s.curve.with_ends(end, s.curve.right()), {s.refs, s.piece}});
      // (rest strands keep their member's right end)
      retire(m);
    }
    for (auto& r : rests) {
      const std::uint32_t rest = new_strand(std::move(r.first), std::move(r.second.first), r.second.second);
      events_[end].items.push_back({Event::Start, rest});
    }
    const std::uint32_t b = new_strand(std::move(geometry), Refs(std::move(refs)), owner);
    strands_[b].bundle = true;
    ++bundles_;
    return b;
  }

  void close_strand(std::uint32_t s, std::uint32_t v, std::uint32_t rank) {
    Strand& st = strands_[s];
    const std::uint32_t e = edge_count_++;
    if (wants_edges_) {
      visitor_.edge(e, st.left_vertex, st.left_rank, v, rank, st.piece, st.refs.view());
      for (const std::uint32_t q : st.below_of) visitor_.below(q, e);
    }
    retire(s);
  }

  // A strand leaves the sweep (closed, or merged into a bundle): its slot becomes free.
  void retire(std::uint32_t s) {
    Strand& st = strands_[s];
    if (live_[st.piece] == s) live_[st.piece] = kNone;
    if (st.bundle) --bundles_;
    st.bundle = false;
    st.alive = false;
    st.in_status = false;
    st.refs = Refs();
    st.below_of.clear();
    // (The curve stays until new_strand reuses the slot: at most as many as the status line ever
    // held, and its points are the DCEL's vertices or input ends, held there anyway.)
    free_.push_back(s);
  }

  // Intersections of two neighbours right of p become events that know both pieces. When both
  // strands leave p (p is a known common point), the computed copy of p is recognised by its
  // enclosure instead of by an exact comparison: two lines meet only there, and of two points of a
  // circle with a line or a circle, p is the one whose enclosure meets p's.
  void find_intersections(std::uint32_t a, std::uint32_t b, const RootPoint& p, std::uint32_t v) {
    const Strand& sa = strands_[a];
    const Strand& sb = strands_[b];
    const bool both_leave_p = sa.left_vertex == v && sb.left_vertex == v;
    if (both_leave_p && sa.curve.is_segment() && sb.curve.is_segment()) return;
    // A pair of pieces that meets right of p is intersected once: every such point was registered
    // the first time they were neighbours (by piece, so it survives later splits). Two segments
    // that do not are not remembered (most pairs of short segments): testing them again finds
    // nothing again, and costs less than the table's upkeep.
    std::uint64_t key = 0;
    if (sa.piece != sb.piece) {
      key = (static_cast<std::uint64_t>(std::min(sa.piece, sb.piece)) << 32) | (std::max(sa.piece, sb.piece) + 1u);
      if (tested_.contains(key)) return;
    }
    ++stats_.intersection_tests;
    XIntersection& x = crossing_;
    if (sa.curve.is_segment() && sb.curve.is_segment()) {
      // Both pieces run from a left end not after p to their input's right end (splits and
      // bundles keep it), so a crossing of the inputs right of p is on both: kept below.
      assert(sa.curve.right().is_double() && sa.curve.right().to_point() == sa.curve.line_b());
      assert(sb.curve.right().is_double() && sb.curve.right().to_point() == sb.curve.line_b());
      intersect_input_segments(sa.curve, sb.curve, &x);
    } else {
      intersect(sa.curve, sb.curve, &x);
    }
    assert(!x.overlap || compare_xy(x.overlap_right, p) != Comparison::Larger);
    if (both_leave_p) {
      std::size_t near = 0, which = 0;
      for (std::size_t i = 0; i < x.points.size(); ++i)
        if (x.points[i].point.enclosure_meets(p)) ++near, which = i;
      if (near == 1) x.points.erase(x.points.begin() + static_cast<std::ptrdiff_t>(which));
    }
    const std::uint32_t pa = sa.piece, pb = sb.piece;
    bool registered = false;
    const bool segments = sa.curve.is_segment() && sb.curve.is_segment();
    for (const RootIntersection& r : x.points)
      if (compare_xy(r.point, p) == Comparison::Larger) {
        registered = true;
        // Two segments that end at the point they meet (two sides of a path meeting at their
        // right ends): it is an event already, where both strands are listed as ending.
        if (segments && r.point.is_double() && r.point.to_point() == sa.curve.right().to_point() &&
            r.point.to_point() == sb.curve.right().to_point())
          continue;
        Event& ev = events_[r.point];
        ev.items.push_back({Event::Through, pa});
        ev.items.push_back({Event::Through, pb});
      }
    // (Arcs are remembered either way: testing them again costs more than remembering them.)
    if (key != 0 && (registered || !sa.curve.is_segment() || !sb.curve.is_segment())) tested_.insert(key);
  }

  // live_[piece] is the strand that now carries the piece (the geometry owner of a bundle). Every
  // strand ends where its piece ends (splits keep the right end, a bundle ends where its owner
  // does, rests keep their member's), so the event of a strand's end is found through its piece.
  std::uint32_t new_strand(XCurve&& c, Refs&& refs, std::uint32_t piece) {  // (one move of each into the slot)
    const std::uint32_t id = new_slot(piece);
    strands_[id].curve = std::move(c);
    strands_[id].refs = std::move(refs);
    return id;
  }

  // A strand slot for `piece`, reused or new, with its curve and curve list still to be set.
  std::uint32_t new_slot(std::uint32_t piece) {
    std::uint32_t id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
    } else {
      id = static_cast<std::uint32_t>(strands_.size());
      strands_.emplace_back();
    }
    Strand& s = strands_[id];
    ++s.generation;
    s.left_vertex = kNone;
    s.left_rank = 0;
    s.piece = piece;
    s.in_status = false;
    s.mark = 0;
    s.alive = true;
    s.down = s.up = kNone;
    live_[piece] = id;
    return id;
  }

  ProgressMeter meter_;  // first: its 0 is reported before the constructor's sorts
  const detail::ThreadWork<SweepWork> work_;  // the lists below live there
  SweepVisitor& visitor_;
  const BigVector<Piece>& pieces_;
  std::vector<std::uint32_t> order_;   // pieces in xy order of their left ends
  std::vector<std::uint32_t> ends_;    // pieces in xy order of their right ends
  std::size_t next_start_ = 0, next_end_ = 0;  // the next of each to reach
  std::vector<Strand> strands_;        // slots; free_ lists the reusable ones
  std::vector<std::uint32_t> free_;
  NodeArena arena_;                    // before the containers whose nodes it holds
  EventMap events_;
  // The status line: strands linked bottom to top (Strand::down, up) from bottom_. While it holds at
  // most kLinkedOnly strands (a path of an SVG, mostly), p's place is found by a walk up from
  // bottom_, and no tree is kept: a tree insert compares the new strand with its neighbours again,
  // and erases rebalance. Past that the tree status_ holds them too, for its searches.
  static constexpr std::size_t kLinkedOnly = 32;
  Status status_;                      // strand ids, bottom to top (once !linked_only_)
  std::size_t status_size_ = 0;        // strands in the status line
  std::uint32_t bottom_ = kNone;       // the lowest of them
  const RootPoint* current_ = nullptr; // the event being processed (for the status order)
  std::uint32_t current_vertex_ = kNone;
  std::vector<std::uint32_t> live_;    // per piece: the strand carrying it now, or kNone
  PairSet tested_;                     // pairs of pieces already intersected
  std::uint32_t vertex_count_ = 0, edge_count_ = 0;
  std::size_t bundles_ = 0;            // bundles alive (locate() tests unmarked neighbours then)
  SweepStats stats_;
  std::vector<std::uint32_t> ending_, right_, bundled_;  // process_event's lists, reused
  // At the current event: the strands of the pieces starting there (in order_'s order), and the
  // strands of the pieces ending there with their generations (a bundle may have retired one).
  std::vector<std::uint32_t> starting_;
  std::vector<EndingAt> ending_at_;
  const bool wants_strands_;
  const bool wants_edges_;                               // edge() and below() are called
  bool linked_only_ = true;                              // no tree yet (status_ empty)
  std::vector<std::uint32_t> building_;                  // build_tree()'s order, while it runs
  std::uint32_t opened_count_ = 0;                       // edges opened (SweepVisitor::strands)
  std::vector<std::uint32_t> opened_left_;               // report_strands' lists, reused
  std::vector<SweepVisitor::Opened> opened_right_;
  XIntersection crossing_;                                // find_intersections' result, reused

  friend struct StatusLess;
};

// A strand leaving the current event point p is compared with another strand leaving p by the
// order just right of p, and with any other strand by where p lies against it.
bool StatusLess::operator()(const Slot& sa, const Slot& sb) const {
  const std::uint32_t a = sa.id, b = sb.id;
  const Sweep& s = *sweep;
  const RootPoint& p = *s.current_;
  const bool a_at = s.strands_[a].left_vertex == s.current_vertex_;
  const bool b_at = s.strands_[b].left_vertex == s.current_vertex_;
  if (a_at && b_at) return compare_y_right_of(s.strands_[a].curve, s.strands_[b].curve, p) == Comparison::Smaller;
  if (a_at) return compare_y_at_x(p, s.strands_[b].curve) == Comparison::Smaller;
  if (b_at) return compare_y_at_x(p, s.strands_[a].curve) == Comparison::Larger;
  // Neither leaves the event point: only while build_tree() inserts the linked strands in order
  // (no strand leaves its vertex then), by their position.
  assert(!s.building_.empty() && "the status line only compares strands with one leaving the event point");
  return s.building_[a] < s.building_[b];
}
bool StatusLess::operator()(const Slot& a, const Probe& q) const {
  return compare_y_at_x(*q.p, sweep->strands_[a.id].curve) == Comparison::Larger;
}

}  // namespace

SweepStats sweep(const BigVector<Piece>& pieces, SweepVisitor& visitor, const ProgressFn& progress) {
  return Sweep(pieces, visitor, progress).run();
}

void sort_pieces(BigVector<Piece>& pieces) {
  std::vector<std::uint32_t> order;
  {
    std::vector<EndKey> keys;
    ids_by(pieces, LeftEnd{}, order, keys);
  }
  // Permute in place, cycle by cycle (a second array of pieces would raise the peak memory):
  // position k takes the piece order[k]; `order` marks the positions done with kNone.
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    if (order[k] == kNone || order[k] == k) continue;
    Piece held = std::move(pieces[k]);
    std::uint32_t at = k;
    while (order[at] != k) {
      const std::uint32_t from = order[at];
      pieces[at] = std::move(pieces[from]);
      order[at] = kNone;
      at = from;
    }
    pieces[at] = std::move(held);
    order[at] = kNone;
  }
}

}  // namespace arcsweep
