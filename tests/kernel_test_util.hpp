#pragma once
// Shared helpers for the kernel tests: random inputs and conversions to the reference's types.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <arcsweep/kernel/root_point.hpp>

#include "reference.hpp"

namespace testutil {

using Rng = std::mt19937_64;

/// Doubles of every kind: small integers, dyadic grid values, uniform reals, wide exponents,
/// subnormals and the extremes.
inline double any_double(Rng& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind(rng)) {
    case 0: return static_cast<double>(std::uniform_int_distribution<int>(-8, 8)(rng));
    case 1: return std::ldexp(static_cast<double>(std::uniform_int_distribution<int>(-1024, 1024)(rng)), -6);
    case 2: return std::ldexp(u(rng), std::uniform_int_distribution<int>(-1070, 1020)(rng));
    case 3: return std::ldexp(u(rng), std::uniform_int_distribution<int>(-40, 40)(rng));
    case 4: {
      std::uint64_t bits = rng();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return std::isfinite(d) ? d : 0.5;
    }
    default: return u(rng) * 100;
  }
}

/// Reals of moderate range (coordinates typical of drawings).
inline double coord(Rng& rng) { return std::uniform_real_distribution<double>(-100, 100)(rng); }

inline ref::RPoint to_ref(const arcsweep::RootPoint& p) {
  const arcsweep::RootPoint::Exact e = p.exact();
  return ref::RPoint{e.ax, e.bx, e.ay, e.by, e.c};
}

/// Exact comparison by the reference: x first, then y.
inline int ref_compare_xy(const arcsweep::RootPoint& p, const arcsweep::RootPoint& q) {
  const ref::RPoint a = to_ref(p), b = to_ref(q);
  const int cx = ref::compare_roots(a.ax, a.bx, a.c, b.ax, b.bx, b.c);
  if (cx != 0) return cx;
  return ref::compare_roots(a.ay, a.by, a.c, b.ay, b.by, b.c);
}

}  // namespace testutil
