// The OSMesa backend: Mesa's off-screen context (llvmpipe on the CPU). It draws into a small
// client buffer that nothing reads; the render layer draws into its own framebuffer objects.
#include <GL/osmesa.h>

#include <vector>

#include "backends.hpp"

namespace arcsweep::render::detail {
namespace {

void* osmesa_lookup(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OSMesaBackend final : public Context {
 public:
  ~OSMesaBackend() override {
    if (ctx_) {
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(ctx_);
    }
  }
  std::optional<Error> init() {
    info_.backend = Backend::OSMesa;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) return Error{Error::Kind::Unsupported, "OSMesa could not create an OpenGL 3.3 core context", "", 0};
    buffer_.assign(4 * 4 * 4, 0);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4))
      return Error{Error::Kind::Unsupported, "OSMesa could not make its context current", "", 0};
    return finish_setup(osmesa_lookup);
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

Result<std::unique_ptr<Context>> create_osmesa() {
  auto c = std::make_unique<OSMesaBackend>();
  if (auto e = c->init()) return *e;
  return std::unique_ptr<Context>(std::move(c));
}

}  // namespace arcsweep::render::detail
