#include <arcsweep/kernel/stats.hpp>

namespace arcsweep {
namespace {
thread_local FilterStats g_stats[static_cast<int>(Predicate::Count)];
thread_local bool g_force_exact = false;
}  // namespace

FilterStats& filter_stats(Predicate p) { return g_stats[static_cast<int>(p)]; }

FilterStats filter_stats_total() {
  FilterStats t;
  for (const FilterStats& s : g_stats) {
    t.calls += s.calls;
    t.exact += s.exact;
  }
  return t;
}

void reset_filter_stats() {
  for (FilterStats& s : g_stats) s = FilterStats{};
}

void set_force_exact(bool on) { g_force_exact = on; }
bool force_exact() { return g_force_exact; }

}  // namespace arcsweep
