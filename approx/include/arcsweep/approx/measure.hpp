#pragma once
// The independent error checker: dense sampling plus nearest-point search, sharing no code with the
// certifier (approximate.hpp). It measures what the tool reports as max_error; tests compare it with
// the tolerance. A sampled maximum is a lower bound of the true Hausdorff distance, so a measured
// value above the tolerance is a real violation, and one below is strong (not absolute) evidence.
#include <vector>

#include <arcsweep/approx/path.hpp>
#include <arcsweep/kernel/point.hpp>

namespace arcsweep::approx {

/// Euclidean distance from q to a record, computed in long double: segments by clamped projection,
/// arcs (any sweep, from the three points) by angle test + radial distance or the nearer end,
/// circles radially. A degenerate record is its point(s).
double record_distance(const CurveRecord& r, Point q);

/// Point of a curve at s in [0, 1] (from at 0, to at 1, bit for bit).
Point curve_point(const PathCurve& p, double s);

/// Two-sided Hausdorff distance between a curve and the records approximating it, measured:
///  * curve -> records: `samples` points of the curve, distance to the nearest record;
///  * records -> curve: `samples / 8` points per record (at least 16), each with a nearest-point
///    search on the curve (coarse grid, then golden-section refinement around the best grid point).
double measure_hausdorff(const PathCurve& curve, const std::vector<CurveRecord>& records, int samples = 512);

}  // namespace arcsweep::approx
