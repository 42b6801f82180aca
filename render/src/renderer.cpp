// The GPU half: framebuffers, the two shader programs, upload and the draw of one frame.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <string>

#include <arcsweep/render/render.hpp>

#include "gl.hpp"

namespace arcsweep::render {
namespace {

static_assert(sizeof(Vertex) == 64, "the vertex layout below expects 64 bytes");

// Plain: position and colour. Used for fans, covers and triangles.
const char* kPlainVertex = R"(
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
uniform vec4 u_map;
out vec4 v_color;
void main() {
  gl_Position = vec4(a_pos * u_map.xy + u_map.zw, 0.0, 1.0);
  v_color = a_color;
}
)";
const char* kPlainFragment = R"(
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

// Curved: a sample is kept when it lies inside curve 0's circle (kind 1, a circular segment's
// cover quad) or between curve 0 (below it) and curve 1 (above it) (kind 2, a pseudo-trapezoid);
// kind 0 keeps everything.
// Positions are relative to an anchor on each curve (w = p - anchor), so that the circle test
// |w|^2 - 2 w.e + k (e = centre - anchor, k = |e|^2 - r^2) stays small near the curve even for
// large radii. With per-sample shading (GLSL 4.00) the test runs at every sample, so curved
// edges are antialiased by the multisampling like straight ones.
const char* kCurvedVertex = R"(
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_kind;
layout(location = 3) in vec4 a_c0;
layout(location = 4) in float a_k0;
layout(location = 5) in vec4 a_c1;
layout(location = 6) in float a_k1;
layout(location = 7) in vec2 a_type;
uniform vec4 u_map;
out vec4 v_color;
SAMPLE out vec2 v_w0;
SAMPLE out vec2 v_w1;
flat out vec3 v_e0;
flat out vec3 v_e1;
flat out vec3 v_kind;
void main() {
  gl_Position = vec4(a_pos * u_map.xy + u_map.zw, 0.0, 1.0);
  v_color = a_color;
  v_w0 = a_pos - a_c0.xy;
  v_w1 = a_pos - a_c1.xy;
  v_e0 = vec3(a_c0.zw, a_k0);
  v_e1 = vec3(a_c1.zw, a_k1);
  v_kind = vec3(a_kind, a_type);
}
)";
const char* kCurvedFragment = R"(
in vec4 v_color;
SAMPLE in vec2 v_w0;
SAMPLE in vec2 v_w1;
flat in vec3 v_e0;
flat in vec3 v_e1;
flat in vec3 v_kind;
out vec4 o_color;
float circle(vec2 w, vec3 e) { return dot(w, w) - 2.0 * dot(w, e.xy) + e.z; }
// On or above the curve (y >= curve(x)); type 0 a line (e: its direction, left to right), 1 the
// upper half of a circle (y = cy + sqrt), 2 the lower half, 3 untested (the quad's own edge).
bool above(vec2 w, vec3 e, float type) {
  if (type > 2.5) return true;
  if (type < 0.5) return e.x * w.y - e.y * w.x >= 0.0;
  bool inside = circle(w, e) <= 0.0;
  if (type < 1.5) return w.y >= e.y && !inside;
  return w.y >= e.y || inside;
}
bool below(vec2 w, vec3 e, float type) {
  if (type > 2.5) return true;
  if (type < 0.5) return e.x * w.y - e.y * w.x <= 0.0;
  bool inside = circle(w, e) <= 0.0;
  if (type < 1.5) return w.y <= e.y || inside;
  return w.y <= e.y && !inside;
}
void main() {
  if (v_kind.x < 0.5) {
  } else if (v_kind.x < 1.5) {
    if (circle(v_w0, v_e0) > 0.0) discard;
  } else if (!above(v_w0, v_e0, v_kind.y) || !below(v_w1, v_e1, v_kind.z)) {
    discard;
  }
  o_color = v_color;
}
)";

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "a GL error";
  }
}

}  // namespace

struct Renderer::Gpu {
  const detail::Gl& gl;
  GLuint fbo = 0, colour = 0, depth_stencil = 0;  // drawn into (multisampled when samples > 1)
  GLuint resolve_fbo = 0, resolve_colour = 0;     // samples > 1: resolved into
  GLuint plain = 0, curved = 0;
  GLint plain_map = -1, curved_map = -1;
  GLuint vao = 0, vbo = 0;
  GLuint query = 0;

  explicit Gpu(const detail::Gl& g) : gl(g) {}
  ~Gpu() {
    if (query) gl.DeleteQueries(1, &query);
    if (vbo) gl.DeleteBuffers(1, &vbo);
    if (vao) gl.DeleteVertexArrays(1, &vao);
    if (plain) gl.DeleteProgram(plain);
    if (curved) gl.DeleteProgram(curved);
    if (resolve_fbo) gl.DeleteFramebuffers(1, &resolve_fbo);
    if (resolve_colour) gl.DeleteRenderbuffers(1, &resolve_colour);
    if (fbo) gl.DeleteFramebuffers(1, &fbo);
    if (colour) gl.DeleteRenderbuffers(1, &colour);
    if (depth_stencil) gl.DeleteRenderbuffers(1, &depth_stencil);
  }

  std::optional<Error> check(const char* what) const {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) return std::nullopt;
    while (gl.GetError() != GL_NO_ERROR) {
    }
    return Error{e == GL_OUT_OF_MEMORY ? Error::Kind::Value : Error::Kind::Internal,
                 std::string(what) + ": " + gl_error_name(e), "", 0};
  }

  Result<GLuint> shader(GLenum type, const std::string& source) const {
    const GLuint s = gl.CreateShader(type);
    const char* text = source.c_str();
    gl.ShaderSource(s, 1, &text, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(s, sizeof log - 1, nullptr, log);
      gl.DeleteShader(s);
      return Error{Error::Kind::Internal, std::string("shader compilation failed: ") + log, "", 0};
    }
    return s;
  }

  Result<GLuint> program(const std::string& header, const char* vs, const char* fs) const {
    auto v = shader(GL_VERTEX_SHADER, header + vs);
    if (!v) return v.error();
    auto f = shader(GL_FRAGMENT_SHADER, header + fs);
    if (!f) {
      gl.DeleteShader(v.value());
      return f.error();
    }
    const GLuint p = gl.CreateProgram();
    gl.AttachShader(p, v.value());
    gl.AttachShader(p, f.value());
    gl.LinkProgram(p);
    gl.DeleteShader(v.value());
    gl.DeleteShader(f.value());
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(p, sizeof log - 1, nullptr, log);
      gl.DeleteProgram(p);
      return Error{Error::Kind::Internal, std::string("shader link failed: ") + log, "", 0};
    }
    return p;
  }
};

Result<std::unique_ptr<Renderer>> Renderer::create(const Context& context, int width, int height, int samples) {
  const ContextInfo& info = context.info();
  if (width < 1 || height < 1)
    return Error{Error::Kind::Value, "picture size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive", "", 0};
  if (width > info.max_renderbuffer_size || height > info.max_renderbuffer_size)
    return Error{Error::Kind::Value,
                 "picture size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds this GL's largest framebuffer, " +
                     std::to_string(info.max_renderbuffer_size) + " pixels a side",
                 "", 0};
  if (samples < 1 || samples > info.max_samples)
    return Error{Error::Kind::Value,
                 "--msaa " + std::to_string(samples) + ": this GL allows 1 to " + std::to_string(info.max_samples) + " samples", "", 0};
  std::unique_ptr<Renderer> r(new Renderer(context));
  r->gpu_ = std::make_unique<Gpu>(context.gl());
  r->width_ = width, r->height_ = height, r->samples_ = samples;
  Gpu& g = *r->gpu_;
  const detail::Gl& gl = g.gl;
  while (gl.GetError() != GL_NO_ERROR) {
  }

  const GLsizei ms = samples > 1 ? samples : 0;
  gl.GenRenderbuffers(1, &g.colour);
  gl.BindRenderbuffer(GL_RENDERBUFFER, g.colour);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, ms, GL_RGBA8, width, height);
  gl.GenRenderbuffers(1, &g.depth_stencil);
  gl.BindRenderbuffer(GL_RENDERBUFFER, g.depth_stencil);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, ms, GL_DEPTH24_STENCIL8, width, height);
  gl.GenFramebuffers(1, &g.fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.colour);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, g.depth_stencil);
  if (auto e = g.check("framebuffer storage")) return *e;
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return Error{Error::Kind::Unsupported, "the GL driver refuses a " + std::to_string(width) + "x" + std::to_string(height) +
                                               " framebuffer with " + std::to_string(samples) + " samples",
                 "", 0};
  if (samples > 1) {
    gl.GenRenderbuffers(1, &g.resolve_colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, g.resolve_colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width, height);
    gl.GenFramebuffers(1, &g.resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.resolve_colour);
    if (auto e = g.check("resolve framebuffer storage")) return *e;
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return Error{Error::Kind::Unsupported, "the GL driver refuses the resolve framebuffer", "", 0};
  }

  // GLSL 4.00 for per-sample interpolation of the curved shader's positions; 3.30 without it.
  const std::string plain_header = "#version 330 core\n";
  const std::string curved_header =
      info.sample_shading ? "#version 400 core\n#define SAMPLE sample\n" : "#version 330 core\n#define SAMPLE\n";
  auto plain = g.program(plain_header, kPlainVertex, kPlainFragment);
  if (!plain) return plain.error();
  g.plain = plain.value();
  auto curved = g.program(curved_header, kCurvedVertex, kCurvedFragment);
  if (!curved) return curved.error();
  g.curved = curved.value();
  g.plain_map = gl.GetUniformLocation(g.plain, "u_map");
  g.curved_map = gl.GetUniformLocation(g.curved, "u_map");
  // Pixels (y down) to clip space (y up).
  const float sx = 2.0f / float(width), sy = -2.0f / float(height);
  gl.UseProgram(g.plain);
  gl.Uniform4f(g.plain_map, sx, sy, -1.0f, 1.0f);
  gl.UseProgram(g.curved);
  gl.Uniform4f(g.curved_map, sx, sy, -1.0f, 1.0f);

  gl.GenVertexArrays(1, &g.vao);
  gl.BindVertexArray(g.vao);
  gl.GenBuffers(1, &g.vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
  const auto attrib = [&](GLuint loc, GLint n, GLenum type, GLboolean norm, std::size_t offset) {
    gl.VertexAttribPointer(loc, n, type, norm, sizeof(Vertex), reinterpret_cast<const void*>(offset));
    gl.EnableVertexAttribArray(loc);
  };
  attrib(0, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, x));
  attrib(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, rgba));
  attrib(2, 1, GL_FLOAT, GL_FALSE, offsetof(Vertex, kind));
  attrib(3, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, curve));
  attrib(4, 1, GL_FLOAT, GL_FALSE, offsetof(Vertex, curve) + 4 * sizeof(float));
  attrib(5, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, curve) + 5 * sizeof(float));
  attrib(6, 1, GL_FLOAT, GL_FALSE, offsetof(Vertex, curve) + 9 * sizeof(float));
  attrib(7, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, type));
  if (info.timer_query) gl.GenQueries(1, &g.query);
  if (auto e = g.check("renderer setup")) return *e;
  return r;
}

Renderer::Renderer(const Context& context) : context_(context) {}
Renderer::~Renderer() = default;

Result<double> Renderer::upload(const Prepared& prepared) {
  const detail::Gl& gl = gpu_->gl;
  const auto t0 = std::chrono::steady_clock::now();
  gl.BindBuffer(GL_ARRAY_BUFFER, gpu_->vbo);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(prepared.vertices.size() * sizeof(Vertex)), prepared.vertices.data(), GL_STATIC_DRAW);
  gl.Finish();
  if (auto e = gpu_->check("vertex upload")) return *e;
  items_ = prepared.items;
  return ms_since(t0);
}

const char* timing_name(Timing t) {
  return t == Timing::Auto ? "auto" : t == Timing::Query ? "timer-query" : "wall";
}

Result<FrameTime> Renderer::draw(Timing timing) {
  Gpu& g = *gpu_;
  const detail::Gl& gl = g.gl;
  FrameTime t;
  if (timing == Timing::Auto) timing = context_.info().software ? Timing::Wall : Timing::Query;
  t.timer_query = timing == Timing::Query && g.query != 0;
  std::chrono::steady_clock::time_point t0;
  if (t.timer_query) {
    gl.BeginQuery(GL_TIME_ELAPSED, g.query);
  } else {
    gl.Finish();
    t0 = std::chrono::steady_clock::now();
  }

  gl.BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  gl.Viewport(0, 0, width_, height_);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.StencilMask(0xff);
  gl.ClearColor(1, 1, 1, 1);
  gl.ClearStencil(0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  // Source over, the destination staying opaque.
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.BindVertexArray(g.vao);
  GLuint program = 0;
  const auto use = [&](GLuint p) {
    if (p != program) gl.UseProgram(program = p);
  };
  for (const DrawItem& item : items_) {
    switch (item.pass) {
      case DrawItem::Pass::StencilPlain:
      case DrawItem::Pass::StencilCurved:
        gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl.Enable(GL_STENCIL_TEST);
        gl.StencilFunc(GL_ALWAYS, 0, 0xff);
        if (item.rule == FillRule::EvenOdd) {
          gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
        } else {
          gl.StencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
          gl.StencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
        }
        use(item.pass == DrawItem::Pass::StencilPlain ? g.plain : g.curved);
        break;
      case DrawItem::Pass::Cover:
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.Enable(GL_STENCIL_TEST);
        gl.StencilFunc(GL_NOTEQUAL, 0, item.rule == FillRule::EvenOdd ? 0x01 : 0xff);
        gl.StencilOp(GL_ZERO, GL_ZERO, GL_ZERO);  // leaves the stencil clear for the next batch
        use(g.plain);
        break;
      case DrawItem::Pass::Plain:
      case DrawItem::Pass::Curved:
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.Disable(GL_STENCIL_TEST);
        use(item.pass == DrawItem::Pass::Plain ? g.plain : g.curved);
        break;
    }
    gl.DrawArrays(GL_TRIANGLES, GLint(item.first), GLsizei(item.count));
  }
  gl.Disable(GL_STENCIL_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (samples_ > 1) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
    gl.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

  if (t.timer_query) {
    gl.EndQuery(GL_TIME_ELAPSED);
    GLuint64 ns = 0;
    gl.GetQueryObjectui64v(g.query, GL_QUERY_RESULT, &ns);
    t.ms = double(ns) / 1e6;
  } else {
    gl.Finish();
    t.ms = ms_since(t0);
  }
  if (auto e = g.check("drawing")) return *e;
  return t;
}

Result<Image> Renderer::read() {
  Gpu& g = *gpu_;
  const detail::Gl& gl = g.gl;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? g.resolve_fbo : g.fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image;
  image.width = width_, image.height = height_;
  image.rgba.resize(std::size_t(width_) * std::size_t(height_) * 4);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (auto e = g.check("reading the picture")) return *e;
  // GL's rows run bottom to top.
  const std::size_t row = std::size_t(width_) * 4;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(image.rgba.begin() + std::ptrdiff_t(std::size_t(y) * row), image.rgba.begin() + std::ptrdiff_t(std::size_t(y + 1) * row),
                     image.rgba.begin() + std::ptrdiff_t(std::size_t(height_ - 1 - y) * row));
  return image;
}

}  // namespace arcsweep::render
