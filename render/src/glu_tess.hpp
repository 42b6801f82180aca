#pragma once
// The GLU tessellator as the triangulation peer (triangles-glu): one polygon per path, one contour
// per closed run of segments, forced to plain triangles by an edge-flag callback.
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/point.hpp>

namespace arcsweep::render::detail {

/// Appends three corners per triangle to `out`. pre: every record is a Segment (the Lines
/// approximation); an Error otherwise, or when GLU reports one.
std::optional<Error> glu_triangles(const std::vector<CurveRecord>& records, FillRule rule, std::vector<Point>& out);

}  // namespace arcsweep::render::detail
