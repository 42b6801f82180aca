#pragma once
// Region boundaries with their regions' exact areas, for the boolean results and overlay pieces
// (boolean.cpp): one pass over the cycles gives both (certified_area.hpp, certified_cycle_areas).
#include <cstdint>
#include <vector>

#include <arcsweep/arrangement/region.hpp>

namespace arcsweep::detail {

/// region_boundaries (region.hpp), and into *areas (when given) each region's area: the exact sum
/// over its cycles rounded once.
std::vector<std::vector<RegionCycle>> region_boundaries_and_areas(const Arrangement& a, const std::vector<std::uint32_t>& group,
                                                                  std::size_t groups, std::vector<double>* areas);

}  // namespace arcsweep::detail
