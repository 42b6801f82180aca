// GLU's tessellator (Debian libglu1-mesa), the peer of arcsweep's own triangles.
#include "glu_tess.hpp"

#include <GL/glu.h>

#include <array>
#include <memory>
#include <variant>

#ifndef CALLBACK
#define CALLBACK
#endif

namespace arcsweep::render::detail {
namespace {

struct State {
  std::vector<Point>* out = nullptr;
  std::vector<std::unique_ptr<std::array<GLdouble, 3>>> combined;
  GLenum error = 0;
};

void CALLBACK on_begin(GLenum, void*) {}
void CALLBACK on_edge_flag(GLboolean, void*) {}  // its presence makes GLU emit GL_TRIANGLES only
void CALLBACK on_vertex(void* v, void* user) {
  const auto* p = static_cast<const GLdouble*>(v);
  static_cast<State*>(user)->out->push_back({p[0], p[1]});
}
void CALLBACK on_end(void*) {}
void CALLBACK on_combine(GLdouble c[3], void*[4], GLfloat[4], void** out, void* user) {
  auto* s = static_cast<State*>(user);
  s->combined.push_back(std::make_unique<std::array<GLdouble, 3>>(std::array<GLdouble, 3>{c[0], c[1], c[2]}));
  *out = s->combined.back()->data();
}
void CALLBACK on_error(GLenum e, void* user) { static_cast<State*>(user)->error = e; }

GLdouble winding(FillRule r) {
  switch (r) {
    case FillRule::EvenOdd: return GLU_TESS_WINDING_ODD;
    case FillRule::NonZero: return GLU_TESS_WINDING_NONZERO;
    case FillRule::Positive: return GLU_TESS_WINDING_POSITIVE;
    case FillRule::Negative: return GLU_TESS_WINDING_NEGATIVE;
  }
  return GLU_TESS_WINDING_NONZERO;
}

}  // namespace

std::optional<Error> glu_triangles(const std::vector<CurveRecord>& records, FillRule rule, std::vector<Point>& out) {
  std::vector<std::array<GLdouble, 3>> coords;
  coords.reserve(records.size());
  for (const CurveRecord& r : records) {
    const auto* s = std::get_if<Segment>(&r);
    if (!s) return Error{Error::Kind::Internal, "triangles-glu: a curve that is not a segment", "", 0};
    coords.push_back({s->source.x, s->source.y, 0});
  }
  State state;
  state.out = &out;
  GLUtesselator* tess = gluNewTess();
  if (!tess) return Error{Error::Kind::Internal, "gluNewTess failed", "", 0};
  gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(on_begin));
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(on_edge_flag));
  gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(on_vertex));
  gluTessCallback(tess, GLU_TESS_END_DATA, reinterpret_cast<_GLUfuncptr>(on_end));
  gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(on_combine));
  gluTessCallback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(on_error));
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, winding(rule));
  gluTessNormal(tess, 0, 0, 1);
  gluTessBeginPolygon(tess, &state);
  bool open = false;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& s = std::get<Segment>(records[i]);
    if (!open || (i > 0 && std::get<Segment>(records[i - 1]).target != s.source)) {
      if (open) gluTessEndContour(tess);
      gluTessBeginContour(tess);
      open = true;
    }
    gluTessVertex(tess, coords[i].data(), coords[i].data());
  }
  if (open) gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  gluDeleteTess(tess);
  if (state.error)
    return Error{Error::Kind::Internal, std::string("GLU tessellator: ") + reinterpret_cast<const char*>(gluErrorString(state.error)), "", 0};
  if (out.size() % 3 != 0) return Error{Error::Kind::Internal, "GLU tessellator: a partial triangle", "", 0};
  return std::nullopt;
}

}  // namespace arcsweep::render::detail
