#include <arcsweep/kernel/stats.hpp>

namespace arcsweep {

FilterStats filter_stats_total() {
  FilterStats t;
  for (const FilterStats& s : detail::g_filter_stats) {
    t.calls += s.calls;
    t.exact += s.exact;
  }
  return t;
}

void reset_filter_stats() {
  for (FilterStats& s : detail::g_filter_stats) s = FilterStats{};
}

}  // namespace arcsweep
