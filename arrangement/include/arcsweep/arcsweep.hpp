#pragma once
// The whole core API in one include: input curves and the .curves format, the exact arrangement
// (faces, winding numbers, fill rules, areas), its pseudo-trapezoids and triangles, SVG reading
// and the certified approximation by arcs or segments, and the progress callback of the long
// calls. Link arcsweep::arcsweep (CMake) or `pkg-config --libs arcsweep`. The drawing layer is
// apart: <arcsweep/render/render.hpp>, arcsweep::render. docs/library.md has the guide.
#include <arcsweep/version.hpp>

#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/progress.hpp>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/arrangement/region.hpp>
#include <arcsweep/arrangement/svg.hpp>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
