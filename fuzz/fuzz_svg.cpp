// Fuzz target: the SVG document reader (read_svg: XML, attributes, transform lists, style
// declarations, colours, lengths, shapes, <use>) and the approximation of what it accepts.
// Properties checked on every input:
//  * read_svg returns (no crash, hang or sanitizer report);
//  * a rejected input's error names the file, a line within the text (0 for none) and one line
//    of text;
//  * in an accepted scene every subpath is a closed chain (pieces meet bit for bit), or a lone
//    circle; every warning names the file;
//  * for small scenes, the certified biarc approximation at a tolerance of 1e-3 of the curves'
//    extent either finishes with nothing uncertified, every bound within the tolerance and every
//    path's records in closed cycles, or stops with the work limit's Value error.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>

#include "../tests/closed_paths.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_svg: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace arcsweep;
  using namespace arcsweep::approx;
  if (size > 8192) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const long lines = 1 + static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  auto scene = read_svg(text, "t.svg");
  if (!scene) {
    const Error& e = scene.error();
    if (e.file != "t.svg") fail("error without the file name", e.to_string());
    if (e.line < 0 || e.line > lines + 1) fail("error line outside the text", e.to_string());
    if (e.message.empty() || e.message.find('\n') != std::string::npos) fail("error not one line", e.to_string());
    return 0;
  }
  for (const std::string& w : scene->warnings)
    if (w.rfind("t.svg:", 0) != 0) fail("warning without the file name", w);
  long pieces = 0;
  std::vector<Subpath> all;
  for (const FilledPath& p : scene->paths)
    for (const Subpath& s : p.subpaths) {
      if (s.curves.empty()) fail("empty subpath", "");
      pieces += static_cast<long>(s.curves.size());
      all.push_back(s);
      if (s.curves.size() == 1 && s.curves[0].kind == CurveKind::Circle) continue;
      for (std::size_t i = 0; i < s.curves.size(); ++i) {
        const PathCurve& a = s.curves[i];
        const PathCurve& b = s.curves[(i + 1) % s.curves.size()];
        if (!(a.to == b.from)) fail("subpath not closed bit for bit", std::to_string(i));
      }
    }
  if (pieces == 0 || pieces > 40) return 0;
  const double mag = extent(all);
  if (!(mag > 0) || !(mag < 1e12)) return 0;
  ApproxOptions o;
  o.tolerance = 1e-3 * mag;
  auto r = approximate_scene(scene.value(), o, false);
  if (!r) {
    if (r.error().kind != Error::Kind::Value) fail("approximation failed other than by its limits", r.error().to_string());
    return 0;
  }
  if (r->stats.uncertified != 0) fail("uncertified pieces", std::to_string(r->stats.uncertified));
  if (!(r->stats.max_bound <= o.tolerance)) fail("bound above the tolerance", std::to_string(r->stats.max_bound));
  for (const ApproxPath& p : r->paths)
    for (const auto& e : closed_paths::unbalanced(p.records))
      fail("approximated path not closed", std::to_string(e.first.x) + " " + std::to_string(e.first.y));
  return 0;
}
