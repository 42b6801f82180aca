#pragma once
// Private to the kernel: doubles as integers times a common power of two, so that exact formulas
// over several doubles run on integers (mpz) and need one gcd per result, not one per rational
// operation.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <arcsweep/kernel/rational.hpp>

namespace arcsweep::dyadic {

/// v = i * 2^e with an odd integer i, |i| < 2^53, read off the bits. pre: v is finite and not
/// zero. With i odd, small integers stay small (5 is 5 * 2^0, not 5 * 2^50 * 2^-50), and so do
/// products of them.
inline void odd_split(double v, std::int64_t& i, long& e) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const auto exponent = static_cast<long>((bits >> 52) & 0x7ff);
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  if (exponent != 0) m |= std::uint64_t{1} << 52;  // normal: the hidden bit
  e = (exponent != 0 ? exponent : 1) - 1075;       // v = m * 2^e
  const int tz = __builtin_ctzll(m);
  m >>= tz;
  e += tz;
  i = (bits >> 63) ? -static_cast<std::int64_t>(m) : static_cast<std::int64_t>(m);
}

/// The n (at most 8) doubles as i[k] * 2^e[k] (odd_split; zero as 0); returns E, the smallest
/// exponent of the nonzero ones (0 when all are zero).
inline long split_all(const double* v, std::int64_t* i, long* e, std::size_t n) {
  assert(n <= 8);
  long E = 0;
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    i[k] = 0;
    e[k] = 0;
    if (v[k] == 0) continue;
    odd_split(v[k], i[k], e[k]);
    E = any ? std::min(E, e[k]) : e[k];
    any = true;
  }
  return E;
}

/// The n (at most 8) doubles as integers m[k] with v[k] = m[k] * 2^E; returns E.
inline long to_integers(const double* v, mpz_class* m, std::size_t n) {
  std::int64_t i[8];
  long e[8];
  const long E = split_all(v, i, e, n);
  for (std::size_t k = 0; k < n; ++k) {
    m[k] = static_cast<long>(i[k]);
    if (e[k] > E) mpz_mul_2exp(m[k].get_mpz_t(), m[k].get_mpz_t(), static_cast<mp_bitcnt_t>(e[k] - E));
  }
  return E;
}

/// The same when every aligned integer is below 2^31 in magnitude (grid-like coordinates): then
/// formulas of degree three in them fit in 128 bits and need no GMP until their result. Returns
/// false (and leaves m and E unspecified) otherwise.
inline bool to_small_integers(const double* v, std::int64_t* m, std::size_t n, long* E) {
  long e[8];
  *E = split_all(v, m, e, n);
  constexpr std::int64_t kLimit = std::int64_t{1} << 31;
  for (std::size_t k = 0; k < n; ++k) {
    if (m[k] == 0) continue;
    const long shift = e[k] - *E;
    if (shift >= 31 || (m[k] < 0 ? -m[k] : m[k]) >= (kLimit >> shift)) return false;
    m[k] *= std::int64_t{1} << shift;  // now below 2^31 in magnitude
  }
  return true;
}

__extension__ typedef __int128 Int128;

/// z = v, exactly.
inline void set_int128(mpz_ptr z, Int128 v) {
  const bool negative = v < 0;
  __extension__ const unsigned __int128 magnitude = negative ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
  const auto hi = static_cast<unsigned long>(magnitude >> 64), lo = static_cast<unsigned long>(magnitude);
  if (hi == 0) {
    mpz_set_ui(z, lo);
  } else {
    mpz_set_ui(z, hi);
    mpz_mul_2exp(z, z, 64);
    mpz_add_ui(z, z, lo);
  }
  if (negative) mpz_neg(z, z);
}

/// q = n / d exactly, canonical. pre: d != 0.
inline void set_quotient(mpq_class& q, Int128 n, Int128 d) {
  set_int128(mpq_numref(q.get_mpq_t()), n);
  set_int128(mpq_denref(q.get_mpq_t()), d);
  if (d < 0) {
    mpz_neg(mpq_numref(q.get_mpq_t()), mpq_numref(q.get_mpq_t()));
    mpz_neg(mpq_denref(q.get_mpq_t()), mpq_denref(q.get_mpq_t()));
  }
  mpq_canonicalize(q.get_mpq_t());
}

/// q = n / d exactly, canonical. pre: d != 0.
inline void set_quotient(mpq_class& q, const mpz_class& n, const mpz_class& d) {
  q = mpq_class(n, d);
  q.canonicalize();
}

/// Calls f(m, E, Z{}) with the n (at most 8) doubles as integers, v[k] = m[k] * 2^E: int64_t below
/// 2^31 in magnitude when they all fit (then Z is Int128, enough for formulas of degree three),
/// else mpz_class (and Z is mpz_class). So an exact formula is written once, for both.
template <class F>
decltype(auto) with_integers(const double* v, std::size_t n, F&& f) {
  std::int64_t s[8];
  long E = 0;
  if (to_small_integers(v, s, n, &E)) return f(static_cast<const std::int64_t*>(s), E, Int128{});
  mpz_class m[8];
  E = to_integers(v, m, n);
  return f(static_cast<const mpz_class*>(m), E, mpz_class{});
}

/// The sign of r - v, without making v a rational when it is an integer times a power of two
/// that fits mpq_cmp_si (every double of a grid, and most crossings recognised as doubles).
inline int compare_to_double(const mpq_class& r, double v) {
  if (v == 0) return mpq_sgn(r.get_mpq_t());
  std::int64_t i = 0;
  long e = 0;
  odd_split(v, i, e);  // v = i * 2^e
  if (e <= 0 && e > -64) return mpq_cmp_si(r.get_mpq_t(), static_cast<long>(i), 1ul << -e);
  if (e > 0 && e < 62 && (i < 0 ? -i : i) < (std::int64_t{1} << (62 - e))) return mpq_cmp_si(r.get_mpq_t(), static_cast<long>(i * (std::int64_t{1} << e)), 1);
  return mpq_cmp(r.get_mpq_t(), mpq_class(v).get_mpq_t());
}

/// q * 2^k, exactly (canonical in, canonical out).
inline void scale2(mpq_class& q, long k) {
  if (k > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  if (k < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
}

}  // namespace arcsweep::dyadic
