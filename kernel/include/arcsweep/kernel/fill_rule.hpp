#pragma once
// The one fill rule type of the library: which winding numbers are inside a region. The SVG
// reader (approx), the arrangement, the decomposition and the render layer all use it.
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

}  // namespace arcsweep
