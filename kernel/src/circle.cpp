#include <arcsweep/kernel/circle.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <thread>

#include <arcsweep/kernel/double_word.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "dyadic.hpp"

namespace arcsweep {

Circle::Circle(Rational cx, Rational cy, Rational r2) {
  assert(sgn(r2) > 0);
  set_exact(std::move(cx), std::move(cy), std::move(r2));
  first_ = tight_;
}

Circle::Circle(Point centre, double radius) {
  assert(radius != 0);
  p_[0] = centre;
  radius_ = radius;
  const Interval r(radius);
  first_ = Enclosures{Interval(centre.x), Interval(centre.y), r * r};  // (r * r: a point when exact)
  if (!std::isfinite(first_.r2.hi())) {  // radius^2 overflowed: start from the exact values
    compute();
    first_ = tight_;
  }
}

Circle::Circle(const Circle& o) : first_(o.first_), through_(o.through_), radius_(o.radius_) {
  for (int i = 0; i < 3; ++i) p_[i] = o.p_[i];
  if (const Exact* e = o.known()) {
    exact_ = std::make_unique<Exact>(*e);
    tight_ = o.tight_;
    state_.store(kExact, std::memory_order_relaxed);
  }
}

// Moving from a circle other threads read is a race anyway: no synchronisation here.
Circle::Circle(Circle&& o) noexcept
    : first_(o.first_), through_(o.through_), radius_(o.radius_), exact_(std::move(o.exact_)), tight_(o.tight_) {
  for (int i = 0; i < 3; ++i) p_[i] = o.p_[i];
  state_.store(o.state_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  o.state_.store(kLazy, std::memory_order_relaxed);
}

Circle& Circle::operator=(const Circle& o) {
  if (this != &o) *this = Circle(o);
  return *this;
}

Circle& Circle::operator=(Circle&& o) noexcept {
  if (this != &o) {
    for (int i = 0; i < 3; ++i) p_[i] = o.p_[i];
    through_ = o.through_;
    radius_ = o.radius_;
    exact_ = std::move(o.exact_);
    tight_ = o.tight_;
    first_ = o.first_;
    state_.store(o.state_.load(std::memory_order_relaxed), std::memory_order_relaxed);
    o.state_.store(kLazy, std::memory_order_relaxed);
  }
  return *this;
}

Circle::~Circle() = default;

void Circle::set_exact(Rational cx, Rational cy, Rational r2) const {
  tight_ = Enclosures{enclose(cx), enclose(cy), enclose(r2)};
  exact_ = std::make_unique<Exact>(Exact{std::move(cx), std::move(cy), std::move(r2)});
  state_.store(kExact, std::memory_order_release);
}

bool Circle::double_word(Point o, dw::Num* cx, dw::Num* cy, dw::Num* r2) const {
  using dw::diff;
  if (radius_ != 0) {
    *cx = diff(p_[0].x, o.x);
    *cy = diff(p_[0].y, o.y);
    *r2 = dw::exact(radius_) * dw::exact(radius_);
  } else if (through_) {  // the circumcentre formula of through(), on double words
    const Point a = p_[0], b = p_[1], c = p_[2];
    const dw::Num vx = diff(b.x, a.x), vy = diff(b.y, a.y), wx = diff(c.x, a.x), wy = diff(c.y, a.y);
    const dw::Num d = dw::scaled(vx * wy - vy * wx, 1);
    const dw::Num v2 = vx * vx + vy * vy, w2 = wx * wx + wy * wy;
    const dw::Num ux = (wy * v2 - vy * w2) / d, uy = (vx * w2 - wx * v2) / d;
    *cx = diff(a.x, o.x) + ux;
    *cy = diff(a.y, o.y) + uy;
    *r2 = ux * ux + uy * uy;
  } else {
    return false;
  }
  return dw::ok(*cx) && dw::ok(*cy) && dw::ok(*r2);
}

bool operator==(const Circle& a, const Circle& b) {
  if (&a == &b) return true;
  const Circle::Enclosures &ea = a.enclosures(), &eb = b.enclosures();
  for (const auto& [ia, ib] : {std::pair{&ea.cx, &eb.cx}, std::pair{&ea.cy, &eb.cy}, std::pair{&ea.r2, &eb.r2}}) {
    const std::optional<Comparison> c = compare(*ia, *ib);
    if (c && *c != Comparison::Equal) return false;  // disjoint enclosures: different
  }
  return a.cx() == b.cx() && a.cy() == b.cy() && a.r2() == b.r2();
}

Circle Circle::through(Point a, Point b, Point c) {
  Circle k;
  k.p_[0] = a;
  k.p_[1] = b;
  k.p_[2] = c;
  k.through_ = true;
  // Enclosures by the circumcentre formula in interval arithmetic (every operation certified).
  const Interval ax(a.x), ay(a.y);
  const Interval vx = Interval(b.x) - ax, vy = Interval(b.y) - ay, wx = Interval(c.x) - ax, wy = Interval(c.y) - ay;
  const Interval d = Interval(2) * (vx * wy - vy * wx);
  const Interval v2 = square(vx) + square(vy), w2 = square(wx) + square(wy);
  const Interval ux = (wy * v2 - vy * w2) / d, uy = (vx * w2 - wx * v2) / d;
  k.first_ = Enclosures{ax + ux, ay + uy, square(ux) + square(uy)};
  const auto usable = [](const Interval& i) { return std::isfinite(i.lo()) && std::isfinite(i.hi()); };
  if (!usable(k.first_.cx) || !usable(k.first_.cy) || !usable(k.first_.r2) || !(k.first_.r2.hi() > 0)) {
    k.compute();  // the formula overflowed: start from the exact values
    k.first_ = k.tight_;
  }
  return k;
}

bool Circle::integer_form(mpz_class& X, mpz_class& Y, mpz_class& R, mpz_class& den) const {
  if (!through_) return false;
  // Circumcentre relative to a: u = a + (w |v|^2 - v |w|^2)^perp / (2 v x w), v = b - a, w = c - a.
  // All six coordinates are integers times 2^E (E the smallest exponent), so the formula runs on
  // integers: cx = (Ax d + Nx) / d, r2 = (Nx^2 + Ny^2) / d^2 with d = 2 (v x w), in units of 2^E.
  const double in[6] = {p_[0].x, p_[0].y, p_[1].x, p_[1].y, p_[2].x, p_[2].y};
  mpz_class m[6];
  const long E = dyadic::to_integers(in, m, 6);
  const mpz_class vx = m[2] - m[0], vy = m[3] - m[1], wx = m[4] - m[0], wy = m[5] - m[1];
  den = 2 * (vx * wy - vy * wx);
  assert(sgn(den) != 0);
  const mpz_class v2 = vx * vx + vy * vy, w2 = wx * wx + wy * wy;
  const mpz_class nx = wy * v2 - vy * w2, ny = vx * w2 - wx * v2;
  X = m[0] * den + nx;
  Y = m[1] * den + ny;
  R = nx * nx + ny * ny;
  // Fold 2^E in: into the numerators when E >= 0, into the denominator otherwise.
  if (E > 0) {
    mpz_mul_2exp(X.get_mpz_t(), X.get_mpz_t(), static_cast<mp_bitcnt_t>(E));
    mpz_mul_2exp(Y.get_mpz_t(), Y.get_mpz_t(), static_cast<mp_bitcnt_t>(E));
    mpz_mul_2exp(R.get_mpz_t(), R.get_mpz_t(), static_cast<mp_bitcnt_t>(2 * E));
  } else if (E < 0) {
    mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(-E));
  }
  return true;
}

const Circle::Exact& Circle::compute() const {
  std::uint8_t lazy = kLazy;
  if (!state_.compare_exchange_strong(lazy, kComputing, std::memory_order_acquire)) {
    while (!exact_ready()) std::this_thread::yield();  // another thread is computing them
    return *exact_;
  }
  try {
    if (radius_ != 0) {  // given by centre and radius: the doubles, and radius^2
      const Rational r(radius_);
      set_exact(Rational(p_[0].x), Rational(p_[0].y), r * r);
      return *exact_;
    }
    // Else the circle is through three points (circles made from rationals are exact from the
    // start), so the integer form is there; one gcd per value.
    mpz_class X, Y, R, den;
    const bool through = integer_form(X, Y, R, den);
    assert(through);
    (void)through;
    Rational cx, cy, r2;
    dyadic::set_quotient(cx, X, den);
    dyadic::set_quotient(cy, Y, den);
    dyadic::set_quotient(r2, R, den * den);
    set_exact(std::move(cx), std::move(cy), std::move(r2));
  } catch (...) {
    state_.store(kLazy, std::memory_order_release);  // (out of memory) let the next caller try
    throw;
  }
  return *exact_;
}

namespace {

// The leftmost or rightmost point of a circle, computed exactly on demand.
class ExtremeRecipe final : public RootPoint::Recipe {
 public:
  ExtremeRecipe(const Circle& c, int side) : c_(c), side_(side) {}
  RootPoint::Exact compute() const override { return {c_.cx(), Rational(side_), c_.cy(), Rational(0), c_.r2()}; }
  // A second filter stage (made only for circles not yet exact): cx -+ sqrt(r2) from the enclosures
  // of the exact values, a few ulps wide (the first ones are as wide as the circle's own).
  bool tighter(RootPoint::TightBox* box) const override {
    if (c_.given_by_centre()) return false;  // cx -+ |r| from the doubles: one rounding wide already
    (void)c_.cx();  // the exact values, and their enclosures
    const Interval r = sqrt(c_.r2_approx());
    const Interval x = c_.cx_approx() + (side_ < 0 ? -r : r);
    *box = RootPoint::TightBox{x.lo(), x.hi(), c_.cy_approx().lo(), c_.cy_approx().hi()};
    return true;
  }
  bool double_word(Point o, dw::Num* x, dw::Num* y) const override {
    dw::Num cx, r2;
    if (!c_.double_word(o, &cx, y, &r2)) return false;
    const dw::Num r = dw::sqrt(r2);
    *x = side_ < 0 ? cx - r : cx + r;
    return dw::ok(*x);
  }

 private:
  Circle c_;
  int side_;
};

}  // namespace

// A circle given by centre and radius has its extremes at cx -+ |radius|, a sum of two doubles:
// their enclosure is one rounding wide, and they stay lazy (most are never needed exactly), where
// a point made from the exact rationals would pay its square root's enclosure in GMP up front.
RootPoint Circle::extreme(int side) const {
  if (radius_ != 0) {
    const Interval r(std::fabs(radius_));
    return RootPoint::lazy(Interval(p_[0].x) + (side < 0 ? -r : r), Interval(p_[0].y),
                           std::make_unique<const ExtremeRecipe>(*this, side));
  }
  if (const Exact* e = known()) return RootPoint(e->cx, Rational(side), e->cy, Rational(0), e->r2);
  const Interval r = sqrt(first_.r2);
  return RootPoint::lazy(first_.cx + (side < 0 ? -r : r), first_.cy, std::make_unique<const ExtremeRecipe>(*this, side));
}
RootPoint Circle::leftmost() const { return extreme(-1); }
RootPoint Circle::rightmost() const { return extreme(1); }

ArcKind classify(const ArcRecord& a) {
  if (a.source == a.target) return ArcKind::Degenerate;
  // A mid point on an end: three collinear points with distinct ends, so the segment.
  if (a.mid == a.source || a.mid == a.target) return ArcKind::Segment;
  if (orientation(a.source, a.mid, a.target) == Collinear) return ArcKind::Segment;
  return ArcKind::Arc;
}

CircularArc make_arc(const ArcRecord& a) {
  assert(classify(a) == ArcKind::Arc);
  return CircularArc{Circle::through(a.source, a.mid, a.target), a.source, a.mid, a.target,
                     orientation(a.source, a.mid, a.target) == LeftTurn};
}

}  // namespace arcsweep
