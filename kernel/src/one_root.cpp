#include <arcsweep/kernel/one_root.hpp>

#include <cassert>

namespace arcsweep {

OneRoot::OneRoot(Rational a, Rational b, Rational c) : a_(std::move(a)) {
  assert(sgn(c) >= 0);
  if (sgn(b) == 0 || sgn(c) == 0) return;
  Rational root;
  if (is_square(c, &root)) {
    a_ += b * root;
    return;
  }
  b_ = std::move(b);
  c_ = std::move(c);
}

Interval OneRoot::approx() const {
  if (is_rational()) return enclose(a_);
  return enclose(a_) + enclose(b_) * sqrt(enclose(c_));
}

std::string OneRoot::to_string() const {
  if (is_rational()) return a_.get_str();
  return a_.get_str() + " + " + b_.get_str() + "*sqrt(" + c_.get_str() + ")";
}

Sign sign_one_root(const Rational& a, const Rational& b, const Rational& c) {
  const int sa = sgn(a);
  const int sb = sgn(c) == 0 ? 0 : sgn(b);
  if (sb == 0) return sign_of(sa);
  if (sa == 0 || sa == sb) return sign_of(sb);
  // a and b*sqrt(c) have opposite signs: the larger magnitude wins; compare a^2 with b^2 c.
  const int s = cmp(a * a, b * b * c);
  return sign_of(sa * s);
}

Sign sign_two_roots(const Rational& p, const Rational& q, const Rational& c1, const Rational& r,
                    const Rational& c2) {
  if (sgn(r) == 0 || sgn(c2) == 0) return sign_one_root(p, q, c1);
  if (sgn(q) == 0 || sgn(c1) == 0) return sign_one_root(p, r, c2);
  if (c1 == c2) return sign_one_root(p, q + r, c1);
  // X = p + q sqrt(c1), Y = -r sqrt(c2); the sign of X - Y.
  const int sx = to_int(sign_one_root(p, q, c1));
  const int sy = -sgn(r);
  if (sx != sy) return sign_of(sx - sy);
  if (sx == 0) return Sign::Zero;
  // Same sign s: sign(X - Y) = s * sign(X^2 - Y^2), and X^2 - Y^2 = p^2 + q^2 c1 - r^2 c2 + 2pq sqrt(c1).
  const Sign d = sign_one_root(p * p + q * q * c1 - r * r * c2, 2 * p * q, c1);
  return sign_of(sx) * d;
}

Sign sign(const OneRoot& x) { return sign_one_root(x.a(), x.b(), x.c()); }

Comparison compare(const OneRoot& x, const OneRoot& y) {
  return to_comparison(sign_two_roots(x.a() - y.a(), x.b(), x.c(), -y.b(), y.c()));
}

}  // namespace arcsweep
