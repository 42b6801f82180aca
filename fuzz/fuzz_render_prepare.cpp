// Fuzz target: the CPU half of the render layer (render::prepare) on whatever SVG the reader
// accepts, by every method, at a small picture size; no GL context is made.
// Properties checked on every input:
//  * fit_view and prepare return (no crash, hang or sanitizer report);
//  * a rejected scene's error is one line, of the kinds prepare documents (Value: the
//    approximation's limits or float range; Unsupported; Degenerate or Internal from the
//    decomposition would be a bug and abort);
//  * a prepared scene's draw items lie within its vertices, hold whole triangles, use the passes
//    of its method only, and every vertex is finite.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/render/render.hpp>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_render_prepare: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace arcsweep;
  using namespace arcsweep::render;
  if (size > 8192) return 0;
  auto scene = approx::read_svg(std::string_view(reinterpret_cast<const char*>(data), size), "t.svg");
  if (!scene) return 0;
  long pieces = 0;
  for (const approx::FilledPath& p : scene->paths)
    for (const approx::Subpath& s : p.subpaths) pieces += static_cast<long>(s.curves.size());
  if (pieces == 0 || pieces > 40) return 0;
  auto view = fit_view(scene.value(), 48);
  if (!view) {
    if (view.error().kind != Error::Kind::Value) fail("fit_view failed other than by the size", view.error().to_string());
    return 0;
  }
  for (Method m : kAllMethods) {
    PrepareOptions po;
    po.method = m;
    auto p = prepare(scene.value(), view.value(), po);
    if (!p) {
      const Error& e = p.error();
      if (e.message.empty() || e.message.find('\n') != std::string::npos) fail("error not one line", e.to_string());
      if (e.kind != Error::Kind::Value && e.kind != Error::Kind::Unsupported)
        fail(method_name(m), e.to_string());
      continue;
    }
    const bool stencil = m == Method::StencilArcs || m == Method::StencilLines;
    for (const DrawItem& item : p->items) {
      if (std::uint64_t(item.first) + item.count > p->vertices.size()) fail("draw item past the vertices", method_name(m));
      if (item.count % 3 != 0) fail("draw item of partial triangles", method_name(m));
      const bool stencil_pass = item.pass == DrawItem::Pass::StencilPlain || item.pass == DrawItem::Pass::StencilCurved ||
                                item.pass == DrawItem::Pass::Cover;
      if (stencil_pass != stencil) fail("a pass of another method", method_name(m));
    }
    for (const Vertex& v : p->vertices)
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) fail("vertex not finite", method_name(m));
  }
  return 0;
}
