#pragma once
// The two backends (context_osmesa.cpp, context_egl.cpp); each file is the only one that includes
// its window-system header, so that GL/gl.h and GL/glcorearb.h never meet.
#include <memory>

#include <arcsweep/kernel/error.hpp>
#include <arcsweep/render/context.hpp>

namespace arcsweep::render::detail {
Result<std::unique_ptr<Context>> create_osmesa();
Result<std::unique_ptr<Context>> create_egl();
}  // namespace arcsweep::render::detail
