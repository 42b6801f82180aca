#pragma once
// The one fill rule type of the library: which winding numbers are inside a region. The SVG
// reader (approx), the arrangement, the decomposition and the render layer all use it.
#include <optional>
#include <string_view>

namespace arcsweep {

enum class FillRule { EvenOdd, NonZero, Positive, Negative };

/// Whether a face of winding number w is filled under the rule.
constexpr bool is_filled(FillRule r, int w) {
  switch (r) {
    case FillRule::EvenOdd: return (w % 2) != 0;
    case FillRule::NonZero: return w != 0;
    case FillRule::Positive: return w > 0;
    case FillRule::Negative: return w < 0;
  }
  return false;
}

/// "evenodd", "nonzero", "positive", "negative".
constexpr const char* to_string(FillRule r) {
  switch (r) {
    case FillRule::EvenOdd: return "evenodd";
    case FillRule::NonZero: return "nonzero";
    case FillRule::Positive: return "positive";
    case FillRule::Negative: return "negative";
  }
  return "?";
}

/// The rule named by to_string's names; nullopt for any other text.
inline std::optional<FillRule> parse_fill_rule(std::string_view s) {
  for (FillRule r : {FillRule::EvenOdd, FillRule::NonZero, FillRule::Positive, FillRule::Negative})
    if (s == to_string(r)) return r;
  return std::nullopt;
}

}  // namespace arcsweep
