// Number types: certified intervals, one-root numbers, their exact signs and comparisons.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/one_root.hpp>
#include <arcsweep/kernel/rational.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "kernel_test_util.hpp"
#include "reference.hpp"

using namespace arcsweep;
using testutil::any_double;

namespace {
bool contains(const Interval& i, const mpq_class& q) {
  if (std::isnan(i.lo()) || std::isnan(i.hi())) return true;  // "undecided" is always safe
  const bool lo_ok = std::isinf(i.lo()) ? i.lo() < 0 : mpq_class(i.lo()) <= q;
  const bool hi_ok = std::isinf(i.hi()) ? i.hi() > 0 : q <= mpq_class(i.hi());
  return lo_ok && hi_ok;
}
}  // namespace

TEST_CASE("interval operations enclose the exact result", "[kernel][interval]") {
  testutil::Rng rng(1);
  for (int i = 0; i < 20000; ++i) {
    const double a = any_double(rng), b = any_double(rng);
    const mpq_class qa(a), qb(b);
    INFO("a = " << a << ", b = " << b);
    CHECK(contains(Interval(a) + Interval(b), qa + qb));
    CHECK(contains(Interval(a) - Interval(b), qa - qb));
    CHECK(contains(Interval(a) * Interval(b), qa * qb));
    CHECK(contains(square(Interval(a)), qa * qa));
    if (b != 0) CHECK(contains(Interval(a) / Interval(b), qa / qb));
    // Wider operands: [min, max] of a and b.
    const Interval w(std::min(a, b), std::max(a, b));
    CHECK(contains(w * w, qa * qb));
    CHECK(contains(square(w), qa * qa));
    CHECK(contains(square(w), qb * qb));
    if (a >= 0) {
      const Interval r = sqrt(Interval(a));
      // lo^2 <= a <= hi^2, exactly.
      CHECK(mpq_class(r.lo()) * mpq_class(r.lo()) <= qa);
      CHECK(qa <= mpq_class(r.hi()) * mpq_class(r.hi()));
    }
    // A sum that is exact stays a point; one that is not is widened around the exact value.
    const Interval s = Interval(a) + Interval(b);
    if (s.is_point()) CHECK(mpq_class(s.lo()) == qa + qb);
    // An exact zero factor gives exactly zero; NaN stays undecided.
    CHECK((Interval(0.0) * w).is_point());
    CHECK((w * Interval(0.0)).lo() == 0);
    CHECK((Interval(0.0) * Interval(a)).hi() == 0);
  }
  CHECK(std::isnan((Interval(0.0) * Interval::nan()).lo()));
  CHECK(std::isnan((Interval::nan() * Interval(0.0, 0.0)).hi()));
}

TEST_CASE("products and quotients of wide intervals of every sign enclose those of their members", "[kernel][interval]") {
  // The product's extremes are among the four corner products; enclosing those four exactly (and
  // not being undecided when no factor holds zero) is the whole contract. Signs: both positive,
  // both negative, mixed, one or both straddling zero, touching zero.
  testutil::Rng rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int one_signed = 0;
  for (int i = 0; i < 40000; ++i) {
    const int kind = i % 5;
    const auto pick = [&](int k) {
      double u = std::ldexp(unit(rng), static_cast<int>(unit(rng) * 60)), v = std::ldexp(unit(rng), static_cast<int>(unit(rng) * 60));
      if (k == 0) u = std::fabs(u), v = std::fabs(v);            // positive
      if (k == 1) u = -std::fabs(u), v = -std::fabs(v);          // negative
      if (k == 2) u = -std::fabs(u), v = std::fabs(v);           // straddles zero
      if (k == 3) u = 0, v = std::fabs(v);                       // touches zero
      if (k == 4) u = any_double(rng), v = any_double(rng);      // anything
      return Interval(std::min(u, v), std::max(u, v));
    };
    const Interval a = pick(kind), b = pick((i / 5) % 5);
    const Interval p = a * b;
    const bool divisor = b.lo() > 0 || b.hi() < 0;  // (else the quotient is undecided)
    const Interval q = divisor ? a / b : Interval::nan();
    for (const double x : {a.lo(), a.hi()})
      for (const double y : {b.lo(), b.hi()}) {
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        INFO("a = [" << a.lo() << ", " << a.hi() << "], b = [" << b.lo() << ", " << b.hi() << "]");
        CHECK(contains(p, mpq_class(x) * mpq_class(y)));
        if (divisor) CHECK(contains(q, mpq_class(x) / mpq_class(y)));  // the quotient's extremes are corners too
      }
    if (divisor && std::isfinite(a.lo()) && std::isfinite(a.hi()) && std::isfinite(b.lo()) && std::isfinite(b.hi()))
      CHECK_FALSE(std::isnan(q.lo()));
    const bool signed_a = a.lo() > 0 || a.hi() < 0, signed_b = b.lo() > 0 || b.hi() < 0;
    if (signed_a && signed_b && std::isfinite(a.lo()) && std::isfinite(a.hi()) && std::isfinite(b.lo()) && std::isfinite(b.hi())) {
      CHECK_FALSE(std::isnan(p.lo()));
      CHECK(p.lo() <= p.hi());
      ++one_signed;
    }
  }
  CHECK(one_signed > 8000);
}

TEST_CASE("enclose() brackets rationals", "[kernel][interval]") {
  testutil::Rng rng(2);
  for (int i = 0; i < 5000; ++i) {
    const mpq_class q = mpq_class(any_double(rng)) / mpq_class(any_double(rng) == 0 ? 3.0 : 7.0);
    CHECK(contains(enclose(q), q));
    const mpq_class big = q * q * q * q;  // may exceed the double range
    CHECK(contains(enclose(big), big));
  }
}

TEST_CASE("one-root signs agree with the reference", "[kernel][oneroot]") {
  testutil::Rng rng(3);
  std::uniform_int_distribution<int> small(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    mpq_class a, b, c;
    switch (i % 4) {
      case 0:  // small integers: many exact zeros (c square) and ties
        a = small(rng), b = small(rng), c = std::abs(small(rng));
        break;
      case 1: {  // a is the double nearest to -b sqrt(c): the sign is decided far below 1 ulp
        b = small(rng);
        c = std::abs(small(rng)) + 2;
        a = mpq_class(-b.get_d() * std::sqrt(c.get_d()));
        break;
      }
      case 2:  // a exactly -b sqrt(c) with c a square times a constant: zero after normalisation
        b = small(rng), a = -b * 3 * 5, c = 225;
        break;
      default:
        a = mpq_class(any_double(rng)), b = mpq_class(any_double(rng)), c = abs(mpq_class(any_double(rng)));
    }
    INFO(a.get_str() << " + " << b.get_str() << " sqrt(" << c.get_str() << ")");
    const int expected = ref::sign_sum(a, b, c);
    CHECK(to_int(sign_one_root(a, b, c)) == expected);
    CHECK(to_int(sign(OneRoot(a, b, c))) == expected);
  }
}

TEST_CASE("sums of two roots: exact zeros and near-zeros", "[kernel][oneroot]") {
  // sqrt(8) - 2 sqrt(2) = 0; sqrt(18) - sqrt(2) - sqrt(8) = 0; sqrt(50) = 5 sqrt(2).
  CHECK(sign_two_roots(0, 1, 8, -2, 2) == Sign::Zero);
  CHECK(sign_two_roots(0, 1, 18, -3, 2) == Sign::Zero);
  CHECK(sign_two_roots(0, 1, 50, -5, 2) == Sign::Zero);
  CHECK(sign_two_roots(mpq_class(1, 1000000), 1, 8, -2, 2) == Sign::Positive);
  // sqrt(2) + sqrt(3) vs sqrt(5 + 2 sqrt(6)) cannot be written here; instead compare near-equal
  // radicands: sqrt(2) - sqrt(2 + 2^-60) < 0.
  CHECK(sign_two_roots(0, 1, 2, -1, mpq_class(2) + mpq_class(1, 1) / (mpq_class(1) << 60)) == Sign::Negative);
  testutil::Rng rng(4);
  std::uniform_int_distribution<int> small(-9, 9);
  for (int i = 0; i < 20000; ++i) {
    const int k = small(rng);
    mpq_class p = small(rng), q = small(rng), c1 = std::abs(small(rng)), r = small(rng), c2 = std::abs(small(rng));
    if (i % 3 == 0) c2 = c1 * k * k;  // same field: zeros happen
    if (i % 5 == 0) p = mpq_class(-(q.get_d() * std::sqrt(c1.get_d()) + r.get_d() * std::sqrt(c2.get_d())));
    INFO(p.get_str() << " + " << q.get_str() << " sqrt(" << c1.get_str() << ") + " << r.get_str() << " sqrt(" << c2.get_str() << ")");
    CHECK(to_int(sign_two_roots(p, q, c1, r, c2)) == ref::sign_sum(p, q, c1, r, c2));
  }
}

TEST_CASE("one-root comparison is antisymmetric and transitive", "[kernel][oneroot]") {
  testutil::Rng rng(5);
  std::uniform_int_distribution<int> small(-6, 6);
  std::vector<OneRoot> v;
  for (int i = 0; i < 60; ++i) v.emplace_back(mpq_class(small(rng), 3), mpq_class(small(rng), 2), mpq_class(std::abs(small(rng))));
  for (const OneRoot& x : v)
    for (const OneRoot& y : v) {
      CHECK(compare(x, y) == opposite(compare(y, x)));
      CHECK(to_int(compare(x, y)) == ref::compare_roots(x.a(), x.b(), x.c(), y.a(), y.b(), y.c()));
    }
  std::sort(v.begin(), v.end(), [](const OneRoot& x, const OneRoot& y) { return compare(x, y) == Comparison::Smaller; });
  for (std::size_t i = 0; i + 2 < v.size(); ++i) {
    CHECK(compare(v[i], v[i + 1]) != Comparison::Larger);
    CHECK(compare(v[i], v[i + 2]) != Comparison::Larger);
  }
}

TEST_CASE("normalisation folds rational roots", "[kernel][oneroot]") {
  const OneRoot x(1, 2, mpq_class(9, 4));  // 1 + 2 * 3/2 = 4
  CHECK(x.is_rational());
  CHECK(x.a() == 4);
  const OneRoot y(1, 2, 2);
  CHECK_FALSE(y.is_rational());
  // lo <= 1 + 2 sqrt(2) <= hi, decided by the reference.
  CHECK(ref::sign_sum(mpq_class(y.approx().lo()) - 1, -2, 2) <= 0);
  CHECK(ref::sign_sum(mpq_class(y.approx().hi()) - 1, -2, 2) >= 0);
}
