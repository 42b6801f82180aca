#pragma once
// How often the filtered predicates had to run their exact (GMP) stage.
// Counters are per thread (no atomics on the hot path); tests and benches read and reset them.
#include <cstdint>

namespace arcsweep {

struct FilterStats {
  std::uint64_t calls = 0;  ///< predicate evaluations
  std::uint64_t exact = 0;  ///< of those, how many needed the exact stage
};

enum class Predicate : int {
  Orientation,
  CompareX,
  CompareY,
  CompareYAtX,
  CompareYNear,  ///< order of two curves just right or left of a common point
  Count
};

namespace detail {
inline thread_local FilterStats g_filter_stats[static_cast<int>(Predicate::Count)];
inline thread_local bool g_force_exact = false;
}  // namespace detail

/// Counters of the calling thread for one predicate.
inline FilterStats& filter_stats(Predicate p) { return detail::g_filter_stats[static_cast<int>(p)]; }
/// Sum over all predicates of the calling thread.
FilterStats filter_stats_total();
void reset_filter_stats();

/// For tests only: when set, every predicate skips its floating-point stage and runs the exact one.
/// Lets tests compare the filtered answer with the exact answer on the same inputs.
inline void set_force_exact(bool on) { detail::g_force_exact = on; }
inline bool force_exact() { return detail::g_force_exact; }

}  // namespace arcsweep
