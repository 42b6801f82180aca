#include <arcsweep/kernel/root_point.hpp>

#include <cassert>
#include <cmath>

namespace arcsweep {
namespace {

// The double equal to q, if there is one.
bool as_double(const Rational& q, double* out) {
  const double d = q.get_d();
  if (!std::isfinite(d) || cmp(q, Rational(d)) != 0) return false;
  *out = d;
  return true;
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
  }
}

const RootPoint::Exact& RootPoint::Recipe::get() const {
  if (!cache_) {
    Exact e = compute();
    normalise(e);
    cache_ = std::make_unique<Exact>(std::move(e));
  }
  return *cache_;
}

class RootPoint::Given final : public RootPoint::Recipe {
 public:
  explicit Given(Exact e) { cache_ = std::make_unique<Exact>(std::move(e)); }

 protected:
  Exact compute() const override { return *cache_; }
};

RootPoint RootPoint::lazy(Interval x, Interval y, std::shared_ptr<const Recipe> recipe) {
  RootPoint p;
  p.x_ = x;
  p.y_ = y;
  p.rep_ = std::move(recipe);
  return p;
}

void RootPoint::set_from_exact(Exact e) {
  normalise(e);
  if (sgn(e.c) == 0) {
    double dx, dy;
    if (as_double(e.ax, &dx) && as_double(e.ay, &dy)) {
      x_ = Interval(dx);
      y_ = Interval(dy);
      rep_.reset();
      return;
    }
    x_ = enclose(e.ax);
    y_ = enclose(e.ay);
  } else {
    const Interval root = sqrt(enclose(e.c));
    x_ = enclose(e.ax) + enclose(e.bx) * root;
    y_ = enclose(e.ay) + enclose(e.by) * root;
  }
  rep_ = std::make_shared<const Given>(std::move(e));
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

std::string RootPoint::to_string() const { return "(" + x().to_string() + ", " + y().to_string() + ")"; }

}  // namespace arcsweep
