#pragma once
// Independent reference for the kernel tests. Shares no code with kernel/: integers scaled from
// doubles (mpz), and signs of a + b*sqrt(c) + d*sqrt(e) by MPFR interval refinement with an
// algebraic zero test. Slow on purpose; used only to check the kernel's answers.
#include <gmpxx.h>

#include <arcsweep/kernel/point.hpp>

namespace ref {

/// x * 2^1074 as an integer (exact for every finite double).
mpz_class scaled(double x);
/// Sign of the orientation determinant of three double points.
int orient(arcsweep::Point a, arcsweep::Point b, arcsweep::Point c);
/// Exact sign of a + b*sqrt(c) + d*sqrt(e), c, e >= 0.
int sign_sum(const mpq_class& a, const mpq_class& b, const mpq_class& c, const mpq_class& d = 0,
             const mpq_class& e = 0);
/// Compare (ax + bx sqrt(cx)) with (ay + by sqrt(cy)).
int compare_roots(const mpq_class& ax, const mpq_class& bx, const mpq_class& cx, const mpq_class& ay,
                  const mpq_class& by, const mpq_class& cy);

/// A point with coordinates in Q(sqrt(c)): x = ax + bx sqrt(c), y = ay + by sqrt(c).
struct RPoint {
  mpq_class ax, bx, ay, by, c;
};
/// Sign of (x - cx)^2 + (y - cy)^2 - r2 for a point of Q(sqrt(c)): outside (+), on (0), inside (-).
int power(const RPoint& p, const mpq_class& cx, const mpq_class& cy, const mpq_class& r2);
/// Sign of the orientation of (a, b, p) for double a, b and p in Q(sqrt(c)).
int orient(arcsweep::Point a, arcsweep::Point b, const RPoint& p);

}  // namespace ref
