// The EGL backend, for machines with a real GPU: a display from the first EGL device that gives
// one (EGL_EXT_platform_device), else Mesa's surfaceless platform, else the default display; a
// core 3.3+ context made current without a surface where EGL_KHR_surfaceless_context allows, else
// with a 1x1 pbuffer. Where no display initialises, creation fails with a clear error (the caller
// reports it; tests skip).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>
#include <vector>

#include "backends.hpp"

namespace arcsweep::render::detail {
namespace {

void* egl_lookup(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(std::string(" ") + name + " ") != std::string::npos;
}

class EglBackend final : public Context {
 public:
  ~EglBackend() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
      eglTerminate(display_);
    }
  }

  std::optional<Error> init() {
    info_.backend = Backend::Egl;
    if (!open_display())
      return Error{Error::Kind::Unsupported, "EGL: no EGL device or display could be initialised on this machine", "", 0};
    if (!eglBindAPI(EGL_OPENGL_API)) return Error{Error::Kind::Unsupported, "EGL: the display has no desktop OpenGL", "", 0};
    const bool surfaceless = has_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &n) || n < 1)
      return Error{Error::Kind::Unsupported, "EGL: no OpenGL-capable config on " + info_.device, "", 0};
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT)
      return Error{Error::Kind::Unsupported, "EGL: could not create an OpenGL 3.3 core context on " + info_.device, "", 0};
    if (!surfaceless) {
      const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config, pbuffer_attribs);
      if (surface_ == EGL_NO_SURFACE) return Error{Error::Kind::Unsupported, "EGL: could not create a pbuffer", "", 0};
    }
    if (!eglMakeCurrent(display_, surface_, surface_, context_))
      return Error{Error::Kind::Unsupported, "EGL: could not make the context current", "", 0};
    return finish_setup(egl_lookup);
  }

 private:
  bool try_display(EGLDisplay d, const char* how) {
    if (d == EGL_NO_DISPLAY) return false;
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return false;
    display_ = d;
    info_.device = how;
    return true;
  }

  bool open_display() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display && has_extension(client, "EGL_EXT_platform_device")) {
      auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      EGLint count = 0;
      if (query_devices && query_devices(0, nullptr, &count) && count > 0) {
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
        query_devices(count, devices.data(), &count);
        for (EGLint i = 0; i < count; ++i)
          if (try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr),
                          "EGL device"))
            return true;
      }
    }
    if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless") &&
        try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "EGL surfaceless"))
      return true;
    return try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display");
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

}  // namespace

Result<std::unique_ptr<Context>> create_egl() {
  auto c = std::make_unique<EglBackend>();
  if (auto e = c->init()) return *e;
  return std::unique_ptr<Context>(std::move(c));
}

}  // namespace arcsweep::render::detail
