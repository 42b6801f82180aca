// What the backends share: loading the GL entry points and reading the context's limits.
#include <arcsweep/render/context.hpp>

#include <cstdio>
#include <string>

#include "backends.hpp"
#include "gl.hpp"

namespace arcsweep::render {

namespace detail {
const char* load_gl(Gl& gl, ProcLookup lookup) {
#define ARCSWEEP_GL_LOAD(type, name)                                   \
  gl.name = reinterpret_cast<type>(lookup("gl" #name));                \
  if (!gl.name) return "gl" #name;
  ARCSWEEP_GL_FUNCTIONS(ARCSWEEP_GL_LOAD)
#undef ARCSWEEP_GL_LOAD
  return nullptr;
}
}  // namespace detail

const char* backend_name(Backend b) { return b == Backend::Egl ? "egl" : "osmesa"; }

std::optional<Backend> parse_backend(std::string_view s) {
  if (s == "osmesa") return Backend::OSMesa;
  if (s == "egl") return Backend::Egl;
  return std::nullopt;
}

Context::Context() : gl_(std::make_unique<detail::Gl>()) {}
Context::~Context() = default;

std::string Context::describe() const {
  std::string s = info_.renderer + " / " + info_.version + " (" + backend_name(info_.backend);
  if (!info_.device.empty()) s += ", " + info_.device;
  return s + ")";
}

std::optional<Error> Context::finish_setup(void* (*lookup)(const char*)) {
  if (const char* missing = detail::load_gl(*gl_, lookup))
    return Error{Error::Kind::Unsupported, std::string("the GL context lacks ") + missing, "", 0};
  const detail::Gl& gl = *gl_;
  const auto str = [&](GLenum e) {
    const GLubyte* s = gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  info_.renderer = str(GL_RENDERER);
  info_.version = str(GL_VERSION);
  info_.vendor = str(GL_VENDOR);
  gl.GetIntegerv(GL_MAJOR_VERSION, &info_.major);
  gl.GetIntegerv(GL_MINOR_VERSION, &info_.minor);
  if (info_.major * 10 + info_.minor < 33)
    return Error{Error::Kind::Unsupported, "OpenGL 3.3 core or later is needed; the context is " + info_.version, "", 0};
  gl.GetIntegerv(GL_MAX_SAMPLES, &info_.max_samples);
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer_size);
  if (info_.max_samples < 1) info_.max_samples = 1;
  info_.timer_query = true;  // core in 3.3
  info_.sample_shading = info_.major >= 4;
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
    if (info_.renderer.find(name) != std::string::npos) info_.software = true;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  return std::nullopt;
}

Result<std::unique_ptr<Context>> Context::create(Backend backend) {
  return backend == Backend::Egl ? detail::create_egl() : detail::create_osmesa();
}

}  // namespace arcsweep::render
