// Fuzz target: the SVG path-data parser and the geometry and approximation behind it.
// Properties checked on every input:
//  * parse_path_data returns (no crash, hang or sanitizer report);
//  * an accepted input formats (format_path_data) to text that parses to the same commands, bit for
//    bit; a rejected one gives a one-line "path data, column N: what" with 1 <= N <= size + 1;
//  * for short accepted inputs, every subpath built from it is a closed chain with bit-identical
//    joints, and its certified biarc approximation (tolerance 1e-3 of the coordinates' size) is a
//    closed chain too, with nothing left uncertified.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <variant>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/path.hpp>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_svg_path: %s: %s\n", what, detail.c_str());
  std::abort();
}

bool same_bits(const std::vector<arcsweep::approx::PathCommand>& a, const std::vector<arcsweep::approx::PathCommand>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].letter != b[i].letter || a[i].args.size() != b[i].args.size()) return false;
    if (!a[i].args.empty() && std::memcmp(a[i].args.data(), b[i].args.data(), a[i].args.size() * sizeof(double)) != 0) return false;
  }
  return true;
}


}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace arcsweep::approx;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = parse_path_data(text);
  if (!r) {
    const std::string& m = r.error().message;
    const std::string prefix = "path data, column ";
    if (m.compare(0, prefix.size(), prefix) != 0) fail("error without a column", m);
    const long col = std::strtol(m.c_str() + prefix.size(), nullptr, 10);
    if (col < 1 || col > static_cast<long>(size) + 1) fail("column out of range", m);
    if (m.find('\n') != std::string::npos) fail("error is not one line", m);
    return 0;
  }
  const auto again = parse_path_data(format_path_data(r.value()));
  if (!again) fail("formatted commands do not parse", again.error().message);
  if (!same_bits(r.value(), again.value())) fail("round trip", format_path_data(r.value()));

  if (r->size() > 12) return 0;  // keep the approximation part fast
  const auto sub = build_subpaths(r.value(), Affine{});
  if (!sub) return 0;  // overflow: a reported error is fine
  for (const Subpath& s : sub.value()) {
    for (std::size_t i = 0; i < s.curves.size(); ++i) {
      const PathCurve& p = s.curves[i];
      if (p.to != s.curves[(i + 1) % s.curves.size()].from) fail("subpath", "not a closed chain");
    }
  }
  const double mag = extent(sub.value());
  if (!(mag > 1e-100) || mag > 1e100) return 0;
  ApproxOptions o;
  o.tolerance = 1e-3 * mag;
  ApproxStats st;
  for (const Subpath& s : sub.value()) {
    const auto recs = approximate_subpaths({s}, o, st);
    if (!recs) {
      // The one refusal allowed: the documented work limit per curve (kWorkPerCurve).
      if (recs.error().message.find("too complex, raise the tolerance") != std::string::npos) return 0;
      fail("approximation refused valid options", recs.error().message);
    }
    const auto& v = recs.value();
    for (std::size_t i = 0; i < v.size(); ++i)
      if (arcsweep::record_end(v[i]) != arcsweep::record_start(v[(i + 1) % v.size()]) && !std::holds_alternative<arcsweep::CircleRecord>(v[i]))
        fail("approximation", "output is not a closed chain");
  }
  // Every piece certified (the regression input corpus/svg_path/regress_uncertified_hairpin was a
  // hairpin whose last stretch rounds to its end point).
  if (st.uncertified != 0) fail("approximation", "uncertified pieces");
  return 0;
}
