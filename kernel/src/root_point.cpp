#include <arcsweep/kernel/root_point.hpp>

#include <arcsweep/kernel/double_word.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>

namespace arcsweep {
namespace {

// The double equal to q, if there is one.
bool as_double(const Rational& q, double* out) {
  const double d = q.get_d();
  if (!std::isfinite(d) || cmp(q, Rational(d)) != 0) return false;
  *out = d;
  return true;
}

// Whether an enclosure pins its value to 2^-50 of its magnitude (a few units in the last place).
// The accuracy asked of an output's doubles, not a bound of any decision: no predicate reads it.
bool narrow(const Interval& i) {
  return std::isfinite(i.lo()) && std::isfinite(i.hi()) && i.hi() - i.lo() <= 0x1p-50 * std::max(std::fabs(i.lo()), std::fabs(i.hi()));
}

double middle(const Interval& i) { return i.is_point() ? i.lo() : i.mid(); }

// a + b sqrt(c) (c >= 0) to a unit in the last place: in 128-bit floating point, and where the two
// terms have opposite signs, as the quotient (a^2 - b^2 c) / (a - b sqrt(c)), whose exact
// numerator and denominator do not cancel.
double one_root_value(const Rational& a, const Rational& b, const Rational& c) {
  if (sgn(b) == 0 || sgn(c) == 0) return a.get_d();
  constexpr mp_bitcnt_t kBits = 128;
  mpf_class term(b, kBits), value(a, kBits);
  term *= sqrt(mpf_class(c, kBits));
  if (sgn(a) == 0 || (sgn(a) > 0) == (sgn(b) > 0)) {
    value += term;
    return value.get_d();
  }
  value -= term;
  mpf_class quotient(Rational(a * a - b * b * c), kBits);
  quotient /= value;
  return quotient.get_d();
}

}  // namespace

RootPoint::RootPoint(const Rational& x, const Rational& y) { set_from_exact(Exact{x, 0, y, 0, 0}); }

RootPoint::RootPoint(Rational ax, Rational bx, Rational ay, Rational by, Rational c) {
  assert(sgn(c) >= 0);
  set_from_exact(Exact{std::move(ax), std::move(bx), std::move(ay), std::move(by), std::move(c)});
}

void RootPoint::normalise(Exact& e) {
  if (sgn(e.c) == 0 || (sgn(e.bx) == 0 && sgn(e.by) == 0)) {
    e.bx = 0;
    e.by = 0;
    e.c = 0;
    return;
  }
  Rational root;
  if (is_square(e.c, &root)) {
    e.ax += e.bx * root;
    e.ay += e.by * root;
    e.bx = 0;
    e.by = 0;
    e.c = 0;
    return;
  }
  // Scale the root into [1, 4) by a power of four, b sqrt(c) = (b 2^k) sqrt(c / 4^k): exact, and the
  // enclosures stay finite and tight even when c is far outside the double range.
  const long bits = static_cast<long>(mpz_sizeinbase(e.c.get_num_mpz_t(), 2)) -
                    static_cast<long>(mpz_sizeinbase(e.c.get_den_mpz_t(), 2));
  const long k = (bits >= 0 ? bits : bits - 1) / 2;
  if (k > 0) {
    mpq_div_2exp(e.c.get_mpq_t(), e.c.get_mpq_t(), static_cast<mp_bitcnt_t>(2 * k));
    mpq_mul_2exp(e.bx.get_mpq_t(), e.bx.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
    mpq_mul_2exp(e.by.get_mpq_t(), e.by.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  } else if (k < 0) {
    mpq_mul_2exp(e.c.get_mpq_t(), e.c.get_mpq_t(), static_cast<mp_bitcnt_t>(-2 * k));
    mpq_div_2exp(e.bx.get_mpq_t(), e.bx.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
    mpq_div_2exp(e.by.get_mpq_t(), e.by.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  }
}

namespace {
// A long double bound rounded outward to a double.
double round_down(long double v) {
  const double d = static_cast<double>(v);
  return static_cast<long double>(d) > v ? std::nextafter(d, -HUGE_VAL) : d;
}
double round_up(long double v) {
  const double d = static_cast<double>(v);
  return static_cast<long double>(d) < v ? std::nextafter(d, HUGE_VAL) : d;
}
}  // namespace

bool RootPoint::tight_box(TightBox* box) const {
  if (!rep_) {
    *box = TightBox{x_.lo(), x_.lo(), y_.lo(), y_.lo()};
    return true;
  }
  return rep_->tighter(box);
}

bool RootPoint::tightened(Interval* x, Interval* y) const {
  TightBox b;
  if (!rep_ || !rep_->tighter(&b)) return false;
  // Both enclosures contain the point, so their intersection does.
  *x = Interval(std::max(round_down(b.x0), x_.lo()), std::min(round_up(b.x1), x_.hi()));
  *y = Interval(std::max(round_down(b.y0), y_.lo()), std::min(round_up(b.y1), y_.hi()));
  assert(x->lo() <= x->hi() && y->lo() <= y->hi());
  return x->lo() > x_.lo() || x->hi() < x_.hi() || y->lo() > y_.lo() || y->hi() < y_.hi();
}

const RootPoint::Exact& RootPoint::Recipe::get() const {
  if (const Exact* c = cache_.load(std::memory_order_acquire)) return *c;
  // Two threads may both get here: each computes, one publishes, the other drops its copy (the
  // values are equal). Cheaper than a lock on the path every exact predicate takes.
  auto e = std::make_unique<Exact>(compute());
  normalise(*e);
  const Exact* expected = nullptr;
  if (cache_.compare_exchange_strong(expected, e.get(), std::memory_order_acq_rel, std::memory_order_acquire))
    return *e.release();
  return *expected;
}

// What a shared recipe holds (the sweep's lines, an inner point) may be held by other recipes too
// and is counted without atomics. After a build, every recipe still holding such a part is one of
// an arrangement's vertices, so shared, and is deleted only here, one at a time.
void RootPoint::release_shared(const Recipe* r) noexcept {
  if (r->refs_.fetch_sub(1, std::memory_order_acq_rel) != 1) return;
  if (!r->holds_parts_) {
    delete r;
    return;
  }
  static std::recursive_mutex lock;  // recursive: deleting a recipe may release an inner shared one
  const std::lock_guard<std::recursive_mutex> hold(lock);
  delete r;
}

class RootPoint::Given final : public RootPoint::Recipe {
 public:
  explicit Given(Exact e) {
    cache_.store(new Exact(std::move(e)), std::memory_order_relaxed);
    given_ = true;
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {  // ax + bx sqrt(c) - o.x
    const Exact& e = *cache_.load(std::memory_order_acquire);
    *x = to_double_word(e.ax) - dw::exact(o.x);
    *y = to_double_word(e.ay) - dw::exact(o.y);
    if (sgn(e.c) != 0) {
      const dw::Num root = dw::sqrt(to_double_word(e.c));
      if (sgn(e.bx) != 0) *x = *x + to_double_word(e.bx) * root;
      if (sgn(e.by) != 0) *y = *y + to_double_word(e.by) * root;
    }
    return dw::ok(*x) && dw::ok(*y);
  }

 protected:
  Exact compute() const override { return *cache_.load(std::memory_order_acquire); }
};

RootPoint RootPoint::lazy(Interval x, Interval y, std::unique_ptr<const Recipe> recipe) {
  RootPoint p;
  p.x_ = x;
  p.y_ = y;
  p.rep_ = recipe.release();
  p.retain();
  return p;
}

void RootPoint::set_from_exact(Exact e) {
  normalise(e);
  if (sgn(e.c) == 0) {
    double dx, dy;
    if (as_double(e.ax, &dx) && as_double(e.ay, &dy)) {
      x_ = Interval(dx);
      y_ = Interval(dy);
      release();
      return;
    }
    x_ = enclose(e.ax);
    y_ = enclose(e.ay);
  } else {
    const Interval root = sqrt(enclose(e.c));
    x_ = enclose(e.ax) + enclose(e.bx) * root;
    y_ = enclose(e.ay) + enclose(e.by) * root;
  }
  release();
  rep_ = new Given(std::move(e));
  retain();
}

OneRoot RootPoint::x() const {
  if (!rep_) return OneRoot(Rational(x_.lo()));
  const Exact& e = rep_->get();
  return OneRoot(e.ax, e.bx, e.c);
}

OneRoot RootPoint::y() const {
  if (!rep_) return OneRoot(Rational(y_.lo()));
  const Exact& e = rep_->get();
  return OneRoot(e.ay, e.by, e.c);
}

RootPoint::Exact RootPoint::exact() const {
  if (!rep_) return Exact{Rational(x_.lo()), 0, Rational(y_.lo()), 0, 0};
  return rep_->get();
}

RootPoint::Exact RootPoint::exact_uncached() const {
  if (!rep_) return Exact{Rational(x_.lo()), 0, Rational(y_.lo()), 0, 0};
  if (const Exact* c = rep_->cache_.load(std::memory_order_acquire)) return *c;
  Exact e = rep_->compute();
  normalise(e);
  return e;
}

Point RootPoint::approx_lazy() const {
  const bool finite = std::isfinite(x_.lo()) && std::isfinite(x_.hi()) && std::isfinite(y_.lo()) && std::isfinite(y_.hi());
  if (finite) return {x_.is_point() ? x_.lo() : x_.mid(), y_.is_point() ? y_.lo() : y_.mid()};
  // Enclosures that overflowed (extreme constructions): evaluate the normalised exact form.
  const Exact& e = rep_->get();
  const double root = std::sqrt(e.c.get_d());
  return {e.ax.get_d() + e.bx.get_d() * root, e.ay.get_d() + e.by.get_d() * root};
}

Point RootPoint::approx_precise() const {
  if (!rep_) return to_point();
  if (narrow(x_) && narrow(y_)) return {middle(x_), middle(y_)};
  dw::Num wx, wy;  // (hi is hi + lo rounded to nearest)
  const auto pinned = [](const dw::Num& w) { return w.err <= 0x1p-50 * std::fabs(w.hi); };  // (as narrow: an output accuracy)
  if (rep_->double_word({0, 0}, &wx, &wy) && pinned(wx) && pinned(wy)) return {wx.hi, wy.hi};
  Interval x, y;
  if (tightened(&x, &y) && narrow(x) && narrow(y)) return {middle(x), middle(y)};
  const Exact e = exact_uncached();
  return {one_root_value(e.ax, e.bx, e.c), one_root_value(e.ay, e.by, e.c)};
}

bool RootPoint::double_word(Point o, dw::Num* x, dw::Num* y) const {
  if (rep_) return rep_->double_word(o, x, y);
  *x = dw::diff(x_.lo(), o.x);
  *y = dw::diff(y_.lo(), o.y);
  return dw::ok(*x) && dw::ok(*y);
}

std::string RootPoint::to_string() const { return "(" + x().to_string() + ", " + y().to_string() + ")"; }

}  // namespace arcsweep
