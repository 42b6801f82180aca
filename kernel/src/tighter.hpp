#pragma once
// The long double filter stage (kernel-internal; tighter.cpp): the second stage for crossings of
// lines, and the orientation of two double points and such a crossing. The one place where the
// kernel's answers depend on the platform's long double: where it is no wider than double
// (kLongDoubleWider, at compile time) or does not run at its declared precision right now
// (long_double_stage_available(), at run time), every function here declines and the exact stage
// decides instead, with the same answer.
#include <limits>
#include <optional>

#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/root_point.hpp>
#include <arcsweep/kernel/sign.hpp>

namespace arcsweep::detail {

/// Whether long double has more precision than double on this platform (x87: 64 bits). 60 picks a
/// stage, not a bound: below it the stage would gain too little over double to be worth running.
inline constexpr bool kLongDoubleWider = std::numeric_limits<long double>::digits >= 60;

/// The switch of the whole stage: kLongDoubleWider, and long double arithmetic running at its
/// declared precision right now (the x87 precision control can round it to double; valgrind
/// emulates it in double). Checked on every use: the bounds assume the declared precision.
bool long_double_stage_available();

/// Bounds of the crossing of the lines through a, b and c, d in long double, when the stage is
/// available; false otherwise (or when a guard fails).
bool tighter_crossing(Point a, Point b, Point c, Point d, RootPoint::TightBox* box);

/// The sign of (b - a) x (q - a) for every q in the box, when the stage is available and the sign
/// is certain at all four corners; nullopt otherwise.
std::optional<Sign> orientation_box(Point a, Point b, const RootPoint::TightBox& q);

}  // namespace arcsweep::detail
