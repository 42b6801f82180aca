#pragma once
// The second filter stage for crossings of lines (kernel-internal; tighter.cpp).
#include <optional>

#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/sign.hpp>

namespace arcsweep::detail {

/// Bounds of the crossing of the lines through a, b and c, d in long double, when long double
/// arithmetic has more precision than double right now; false otherwise (or when a guard fails).
bool tighter_crossing(Point a, Point b, Point c, Point d, RootPoint::TightBox* box);

/// The sign of (b - a) x (q - a) for every q in the box, when long double arithmetic has its
/// precision and the sign is certain at all four corners; nullopt otherwise.
std::optional<Sign> orientation_box(Point a, Point b, const RootPoint::TightBox& q);

}  // namespace arcsweep::detail
