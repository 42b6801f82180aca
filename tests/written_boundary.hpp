#pragma once
// A region's boundary (region.hpp's cycles, a boolean result's) as it is written (region_records:
// ends and middles rounded to doubles), arranged again: whether it closes, the area it fills, and
// the faces whose winding is neither 0 nor 1. The exact boundary has none; the written one can,
// where rounding makes two of its arcs that touch at a point cross in a sliver (docs/boolean.md,
// "Written output is rounded"). For the region and boolean tests and the fuzz target.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/region.hpp>

namespace written_boundary {

struct Rearranged {
  bool closed = false;
  double area = 0;              ///< filled under nonzero
  std::size_t other_faces = 0;  ///< bounded faces of winding other than 0 and 1
  double other_area = 0;        ///< their areas' sum (of absolute values)
};

/// Written records of a boundary (region_records, snapped_records) arranged again; with `kept`, the
/// arrangement is left there for further checks.
inline Rearranged rearranged_records(const std::vector<arcsweep::CurveRecord>& records, arcsweep::Arrangement* kept = nullptr) {
  using namespace arcsweep;
  Arrangement local;
  Arrangement& again = kept ? *kept : local;
  again = build_arrangement(records).value();
  Rearranged out;
  out.closed = again.closed();
  if (!out.closed) return out;
  out.area = again.filled_area(FillRule::NonZero).value();
  for (std::uint32_t f = 1; f < again.number_of_faces(); ++f) {
    const int w = again.face(FaceId(f)).winding;
    if (w == 0 || w == 1) continue;
    ++out.other_faces;
    out.other_area += std::fabs(again.face_area(FaceId(f)));
  }
  return out;
}

inline Rearranged rearranged(const std::vector<arcsweep::RegionCycle>& boundary) {
  return rearranged_records(arcsweep::region_records(boundary));
}

}  // namespace written_boundary
