#pragma once
// The second filter stage for crossings of lines (kernel-internal; tighter.cpp).
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>

namespace arcsweep::detail {

/// Bounds of the crossing of the lines through a, b and c, d in long double, when long double
/// arithmetic has more precision than double right now; false otherwise (or when a guard fails).
bool tighter_crossing(Point a, Point b, Point c, Point d, RootPoint::TightBox* box);

}  // namespace arcsweep::detail
