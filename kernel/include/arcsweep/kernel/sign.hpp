#pragma once
// Results of exact predicates. The arrangement branches only on these values, never on coordinates.

namespace arcsweep {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };
enum class Comparison : int { Smaller = -1, Equal = 0, Larger = 1 };

constexpr Sign sign_of(int v) { return v < 0 ? Sign::Negative : (v > 0 ? Sign::Positive : Sign::Zero); }
constexpr int to_int(Sign s) { return static_cast<int>(s); }
constexpr int to_int(Comparison c) { return static_cast<int>(c); }
constexpr Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }
constexpr Sign operator*(Sign a, Sign b) { return static_cast<Sign>(static_cast<int>(a) * static_cast<int>(b)); }
constexpr Comparison opposite(Comparison c) { return static_cast<Comparison>(-static_cast<int>(c)); }
constexpr Comparison to_comparison(Sign s) { return static_cast<Comparison>(static_cast<int>(s)); }
constexpr Sign to_sign(Comparison c) { return static_cast<Sign>(static_cast<int>(c)); }

/// Orientation of three points: left turn (counterclockwise), right turn, collinear.
using Orientation = Sign;
constexpr Orientation LeftTurn = Sign::Positive;
constexpr Orientation RightTurn = Sign::Negative;
constexpr Orientation Collinear = Sign::Zero;

}  // namespace arcsweep
