#pragma once
// A headless OpenGL context: OSMesa (Mesa's llvmpipe on the CPU, the default, present on every
// machine) or EGL (a real GPU's driver, surfaceless or through a 1x1 pbuffer). A core profile of
// version 3.3 or later is asked for; every figure the render layer reports names the context's
// GL_RENDERER and GL_VERSION, so that a timing always says where it came from.
//
// One context per thread: creating a Context makes it current on the calling thread, and it stays
// the thread's current context until it is destroyed. Everything drawn through it must happen on
// that thread.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <arcsweep/kernel/error.hpp>

namespace arcsweep::render {

enum class Backend { OSMesa, Egl };
const char* backend_name(Backend b);
std::optional<Backend> parse_backend(std::string_view s);

struct ContextInfo {
  Backend backend = Backend::OSMesa;
  std::string renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string vendor;    ///< GL_VENDOR
  int major = 0, minor = 0;
  int max_samples = 1;            ///< GL_MAX_SAMPLES
  int max_renderbuffer_size = 0;  ///< GL_MAX_RENDERBUFFER_SIZE
  bool timer_query = false;       ///< GL_TIME_ELAPSED queries (core since 3.3)
  /// A software rasterizer (llvmpipe, softpipe, swrast). llvmpipe's GL_TIME_ELAPSED covers only
  /// part of a frame (docs/render.md), so frames on it are timed by the wall clock.
  bool software = false;
  bool sample_shading = false;    ///< per-sample fragment shading (GLSL 4.00 `sample` inputs)
  std::string device;             ///< EGL: how the display was found (device, surfaceless, default)
};

namespace detail {
struct Gl;
}

class Context {
 public:
  /// Creates a context and makes it current on this thread. Errors (Error::Kind::Unsupported): no
  /// such backend on this machine (no EGL device, OSMesa library missing), or no core profile of
  /// version 3.3 or later.
  static Result<std::unique_ptr<Context>> create(Backend backend);
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ContextInfo& info() const { return info_; }
  /// "llvmpipe (...) / 4.5 (Core Profile) Mesa 22.3.6 (osmesa)".
  std::string describe() const;
  const detail::Gl& gl() const { return *gl_; }

 protected:
  Context();
  /// Loads the GL entry points and reads the limits; called by the backends once current.
  std::optional<Error> finish_setup(void* (*lookup)(const char*));
  ContextInfo info_;
  std::unique_ptr<detail::Gl> gl_;
};

}  // namespace arcsweep::render
