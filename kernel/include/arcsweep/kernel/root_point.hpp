#pragma once
// RootPoint: any vertex the kernel produces. Its coordinates are
//   x = ax + bx*sqrt(c),  y = ay + by*sqrt(c)
// with rational ax, bx, ay, by, c and one shared root c (true of every intersection point of lines
// and circles with rational data, and of the leftmost/rightmost points of such circles).
// Input points (double coordinates) and rational points are special cases.
//
// Each RootPoint carries certified interval enclosures of its coordinates, which the filters use;
// the exact representation is shared (copying a RootPoint does not copy GMP numbers). A point with
// double coordinates has no exact part at all: its intervals are exact points.
//
// Constructed points (intersections) are lazy: the construction computes the enclosures in interval
// arithmetic and leaves a Recipe that computes the exact coordinates the first time a predicate's
// filter fails and asks for them. Most points of an arrangement never need GMP.
//
// Threads: the exact part's cache is published once (the first thread to finish computing it
// wins; a loser's equal result is dropped), so any point may be read from many threads. Its
// reference count is counted without atomics (the sweep copies points millions of times) until
// share() marks it, and atomically from then on: copies of a shared point may be made, used and
// destroyed on different threads at once. Every point an Arrangement holds is shared; call share()
// on a point of your own before handing it or its copies to another thread. Not synchronised:
// assignment to one RootPoint object, and forget_exact() (see there).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/one_root.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/rational.hpp>

namespace arcsweep {

namespace dw {
struct Num;  // <arcsweep/kernel/double_word.hpp>
}

namespace detail {
/// Blocks for the small objects made per constructed point (recipes, shared lines): per-thread
/// free lists in 8-byte size classes, a pointer pop or push instead of a call to malloc
/// (src/recipe_pool.cpp). A block may be freed on another thread than the one that took it.
void* small_block_allocate(std::size_t bytes);
void small_block_free(void* p, std::size_t bytes) noexcept;
}  // namespace detail

class RootPoint {
 public:
  struct Exact {
    Rational ax, bx, ay, by, c;  // c >= 0; bx == by == 0 and c == 0 when the point is rational
  };

  /// Bounds of a point in long double (a second filter stage, Recipe::tighter): x0 <= x <= x1,
  /// y0 <= y <= y1.
  struct TightBox {
    long double x0, x1, y0, y1;
  };

  /// The exact part of a point: how to compute its coordinates, and the cached result. A
  /// construction derives from it; one is allocated per point and shared by its copies.
  class Recipe {
   public:
    Recipe() = default;
    Recipe(const Recipe&) = delete;
    Recipe& operator=(const Recipe&) = delete;
    virtual ~Recipe() { delete cache_.load(std::memory_order_relaxed); }
    /// Recipes are small and one is made per constructed point: they come from per-thread free
    /// lists in 8-byte size classes (src/recipe_pool.cpp), not from malloc. Freed blocks are kept
    /// for later recipes (and a thread's are handed on when it ends), not returned to the system.
    static void* operator new(std::size_t bytes);
    static void operator delete(void* p, std::size_t bytes) noexcept;
    /// The exact coordinates, normalised; computed on first use.
    const Exact& get() const;
    bool computed() const { return cache_.load(std::memory_order_acquire) != nullptr; }
    /// A second filter stage: bounds of the point tighter than the first enclosures (computed in
    /// more precision), when the recipe can make them; false otherwise. Certified like the first.
    virtual bool tighter(TightBox* box) const {
      (void)box;
      return false;
    }
    /// The exact coordinates as unreduced integers, x = X 2^E / D and y = Y 2^E / D, for recipes
    /// that have them without a gcd (crossings of two lines); false otherwise. For consumers that
    /// need many exact points once (areas), not a canonical form.
    virtual bool fraction(mpz_class& X, mpz_class& Y, mpz_class& D, long& E) const {
      (void)X, (void)Y, (void)D, (void)E;
      return false;
    }

    /// The coordinates minus o's as double words with certified error bounds
    /// (<arcsweep/kernel/double_word.hpp>), for recipes that have a formula on doubles; false
    /// otherwise, or when a bound is not finite. For consumers that need many points to about 100
    /// bits (areas) and fall back to the exact values where that is not enough.
    virtual bool double_word(Point o, dw::Num* x, dw::Num* y) const {
      (void)o, (void)x, (void)y;
      return false;
    }

   protected:
    virtual Exact compute() const = 0;

   private:
    friend class RootPoint;
    // Owned; null until computed. Written once by compare-and-swap (see get()).
    mutable std::atomic<const Exact*> cache_{nullptr};
    // RootPoints sharing it: plain loads and stores until shared_, atomic read-modify-writes after.
    mutable std::atomic<std::uint32_t> refs_{0};
    mutable bool shared_ = false;  // set once, by share(), before other threads see the point
    bool given_ = false;           // the cache is the value itself (nothing to recompute from)

   protected:
    /// Set by recipes that hold parts counted without atomics (lines, other points): a shared
    /// one is then deleted under a lock (RootPoint::release_shared).
    bool holds_parts_ = false;
  };
  /// A lazy point. pre: x and y enclose the coordinates recipe->get() will give.
  static RootPoint lazy(Interval x, Interval y, std::unique_ptr<const Recipe> recipe);

  RootPoint() = default;
  RootPoint(const RootPoint& o) : x_(o.x_), y_(o.y_), rep_(o.rep_) { retain(); }
  RootPoint(RootPoint&& o) noexcept : x_(o.x_), y_(o.y_), rep_(o.rep_) { o.rep_ = nullptr; }
  RootPoint& operator=(const RootPoint& o) {
    if (this != &o) {
      o.retain();
      release();
      x_ = o.x_, y_ = o.y_, rep_ = o.rep_;
    }
    return *this;
  }
  RootPoint& operator=(RootPoint&& o) noexcept {
    if (this != &o) {
      release();
      x_ = o.x_, y_ = o.y_, rep_ = o.rep_;
      o.rep_ = nullptr;
    }
    return *this;
  }
  ~RootPoint() { release(); }
  RootPoint(Point p) : x_(p.x), y_(p.y) {}  // NOLINT: input points are root points
  RootPoint(const Rational& x, const Rational& y);
  /// pre: c >= 0. Normalised: when sqrt(c) is rational the point is stored as a rational point,
  /// and a rational point whose coordinates are doubles is stored as a double point.
  RootPoint(Rational ax, Rational bx, Rational ay, Rational by, Rational c);

  const Interval& x_approx() const { return x_; }
  const Interval& y_approx() const { return y_; }
  /// True when both coordinates are doubles (then x_approx() and y_approx() are exact points).
  bool is_double() const { return !rep_; }
  /// Whether the coordinates are rational (computes the exact value of a lazy point).
  bool is_rational() const { return !rep_ || sgn(rep_->get().c) == 0; }
  /// Whether the exact value is at hand without computation (double points, or computed).
  bool has_exact() const { return !rep_ || rep_->computed(); }
  /// The double coordinates. pre: is_double().
  Point to_point() const { return {x_.lo(), y_.lo()}; }
  /// Doubles near the coordinates, for output (the middle of the enclosure; from the exact form if
  /// an enclosure overflowed). An output conversion, never used by a predicate.
  Point approx() const { return rep_ ? approx_lazy() : to_point(); }
  /// Doubles within a few units in the last place of the coordinates, for output that is read
  /// again as input (a region's written boundary): approx() where the enclosures are that narrow,
  /// else from the recipe's double words or tighter bounds, else from the exact form. (An
  /// enclosure can be wide: at the crossing of a nearly straight arc, whose centre is far away, it
  /// can span whole units.)
  Point approx_precise() const;

  /// Whether the enclosures of the two points overlap (false proves them different; true proves
  /// nothing). Used to pick out, among a few computed points, the copy of a point already known.
  bool enclosure_meets(const RootPoint& o) const {
    const auto meet = [](const Interval& i, const Interval& j) { return !(i.hi() < j.lo() || j.hi() < i.lo()); };
    return meet(x_, o.x_) && meet(y_, o.y_);
  }
  /// True when both points share one exact representation (then they are equal). Cheap.
  bool shares_exact(const RootPoint& o) const { return rep_ && rep_ == o.rep_; }
  /// This point's enclosures narrowed by its recipe's tighter bounds (Recipe::tighter), for a
  /// predicate about to fall back to exact arithmetic; true when they are narrower than
  /// x_approx() and y_approx() (the filter is worth running again on them).
  bool tightened(Interval* x, Interval* y) const;
  /// The point's bounds in long double: its coordinates when they are doubles, else its recipe's
  /// tighter bounds (false when it has none). For comparisons closer than one double ulp.
  bool tight_box(TightBox* box) const;
  /// The shared exact representation (null for a double point): constructions recognise their own
  /// points by it.
  const Recipe* recipe() const { return rep_; }

  OneRoot x() const;
  OneRoot y() const;
  /// The exact coordinates in the shared-root form (made for double points, computed and cached for
  /// lazy ones).
  Exact exact() const;
  /// The same, without keeping the result when it was not cached (for one-off reads of many
  /// points, such as areas, that should not leave five rationals behind per point).
  Exact exact_uncached() const;
  /// Recipe::fraction of a constructed point; false for others (and for double points).
  bool exact_fraction(mpz_class& X, mpz_class& Y, mpz_class& D, long& E) const {
    return rep_ && rep_->fraction(X, Y, D, E);
  }
  /// exact() without a copy. pre: !is_double().
  const Exact& exact_ref() const { return rep_->get(); }
  /// Recipe::double_word, and for a double point its coordinates minus o's exactly.
  bool double_word(Point o, dw::Num* x, dw::Num* y) const;
  /// Makes copies of this point safe to make and destroy on several threads at once (see the top
  /// of this file). Idempotent; nothing to do for double points.
  void share() const {
    if (rep_ && !rep_->shared_) rep_->shared_ = true;
  }
  /// Drops a computed exact value that the recipe can compute again (memory: five rationals), as
  /// the arrangement does for its vertices once its sweep is done. Invalidates references from
  /// exact_ref(); values and predicates are unchanged.
  /// Not thread-safe: only while no other thread uses a copy of this point.
  void forget_exact() const {
    if (rep_ && !rep_->given_) delete rep_->cache_.exchange(nullptr, std::memory_order_acq_rel);
  }
  std::string to_string() const;

 private:
  Point approx_lazy() const;  // approx() of a constructed point
  class Given;  // a Recipe holding coordinates known at construction
  static void normalise(Exact& e);
  void set_from_exact(Exact e);
  // Shared: taking a reference is relaxed (nothing is published through the count; get()
  // publishes the cache itself); the last release must see every other copy's use of the recipe
  // before deleting it (acq_rel), as std::shared_ptr does. Not shared: one thread, plain counts.
  void retain() const {
    if (!rep_) return;
    if (rep_->shared_) rep_->refs_.fetch_add(1, std::memory_order_relaxed);
    else rep_->refs_.store(rep_->refs_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  void release() {
    if (rep_) {
      if (rep_->shared_) {
        release_shared(rep_);
      } else {
        const std::uint32_t n = rep_->refs_.load(std::memory_order_relaxed) - 1;
        rep_->refs_.store(n, std::memory_order_relaxed);
        if (n == 0) delete rep_;
      }
    }
    rep_ = nullptr;
  }
  static void release_shared(const Recipe* r) noexcept;  // out of line: see root_point.cpp

  Interval x_, y_;
  const Recipe* rep_ = nullptr;  // shared, reference-counted; null iff both coordinates are doubles
};

}  // namespace arcsweep
