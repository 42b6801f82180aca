#pragma once
// Drawing a scene of filled paths (approx::Scene, paint order) five ways, the seed study's methods:
//
//   stencil-arcs   biarcs; per path a fan of triangles from a pivot plus, per arc piece, a cover
//                  quad over its circular segment whose fragments outside the circle are discarded,
//                  counted into the stencil buffer (two-sided INCR_WRAP / DECR_WRAP for nonzero,
//                  INVERT for even-odd); then a cover quad over the path's box draws where the
//                  stencil says "filled" and resets it.
//   stencil-lines  the flattened path's fan into the stencil, then cover.
//   trapezoids     biarcs, arranged exactly and cut into pseudo-trapezoids; each drawn as one quad
//                  between its walls carrying its bottom and top curve: a straight side is the
//                  quad's own edge, an arc side's chord is moved outward over the arc and the
//                  fragment shader keeps the samples on the arc's inner side. No stencil.
//   triangles      segments, arcsweep's own triangles of the filled region. No stencil.
//   triangles-glu  the same segments triangulated by the GLU tessellator. No stencil.
//
// The work splits in two: prepare() does everything on the CPU (approximation, arrangement,
// decomposition, tessellation, vertex data), once; a Renderer uploads that once and draws frames,
// which is all that is timed.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <arcsweep/approx/svg.hpp>
#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/progress.hpp>
#include <arcsweep/render/context.hpp>
#include <arcsweep/render/image.hpp>

namespace arcsweep::render {

enum class Method { StencilArcs, StencilLines, Trapezoids, Triangles, TrianglesGlu };
constexpr std::array<Method, 5> kAllMethods = {Method::StencilArcs, Method::StencilLines, Method::Trapezoids,
                                               Method::Triangles, Method::TrianglesGlu};
const char* method_name(Method m);  ///< "stencil-arcs", ...
std::optional<Method> parse_method(std::string_view s);
/// Whether the method draws biarcs (stencil-arcs, trapezoids) rather than segments.
bool uses_arcs(Method m);

/// The map from document (user) coordinates to pixels, x' = s x + tx, y' = s y + ty (y down, as
/// in SVG), and the picture's size.
struct View {
  int width = 0, height = 0;
  double scale = 1, tx = 0, ty = 0;
};
/// The view rsvg-convert uses (docs/render.md, "Use"): with height 0, the SVG's intrinsic size
/// (width/height, else its viewBox) scaled to `width` pixels, the height ceil(height x scale), the
/// viewBox fitted into that by xMidYMid meet; with a height, the viewBox fitted into width x height
/// by xMidYMid meet (the file's preserveAspectRatio is not read). Errors: a size below 1, an SVG
/// with no size at all.
Result<View> fit_view(const approx::Scene& scene, int width, int height = 0);

/// The default approximation tolerance, in pixels: a tenth. A quarter pixel moves an antialiased
/// edge by up to a quarter of its coverage (one-sidedly for chords of convex curves), which is
/// the comparison's threshold (docs/render.md has the measurements).
constexpr double kDefaultTolerancePx = 0.1;

struct PrepareOptions {
  Method method = Method::Trapezoids;
  /// Every path under this rule instead of its own (an SVG path's own is even-odd or nonzero).
  /// Positive and negative are drawn by trapezoids, triangles and triangles-glu only.
  std::optional<FillRule> rule;
  /// Approximation tolerance in document units; 0 picks kDefaultTolerancePx pixels of the view.
  double tolerance = 0;
  /// Stencil methods: paths whose boxes do not overlap share one stencil pass (and one cover
  /// draw); false draws path by path.
  bool batch = true;
  /// Each piece (trapezoid, triangle; for the stencil methods each path) in a colour of its own,
  /// to see the decomposition.
  bool piece_colours = false;
  /// Progress (kernel/progress.hpp), stages in this order: "approx" (the approximation, by input
  /// curve) and "paths" (each path made into primitives: arranged and decomposed, triangulated or
  /// fanned, by path). Empty (the default): no reports.
  ProgressFn progress;
};

/// One vertex as the shaders read it (64 bytes).
struct Vertex {
  float x = 0, y = 0;              ///< pixels
  std::uint8_t rgba[4] = {0, 0, 0, 255};
  float kind = 0;                  ///< 0 plain, 1 circular segment (curve 0 its circle), 2 between two curves
  float curve[2][5] = {};          ///< per curve: anchor x, y (a point on it), then e x, y and k (see renderer.cpp)
  float type[2] = {0, 0};          ///< per curve: 0 line, 1 upper arc, 2 lower arc, 3 not tested
};

/// One draw call of a prepared scene.
struct DrawItem {
  enum class Pass : std::uint8_t {
    StencilPlain,   ///< fan triangles into the stencil (colour writes off)
    StencilCurved,  ///< circular-segment quads into the stencil
    Cover,          ///< cover quads where the stencil is set; resets it
    Plain,          ///< triangles drawn straight
    Curved,         ///< pseudo-trapezoid quads drawn straight
  };
  Pass pass = Pass::Plain;
  FillRule rule = FillRule::NonZero;
  std::uint32_t first = 0, count = 0;  ///< vertices
};

struct PrepareStats {
  std::size_t paths = 0;
  std::size_t triangles = 0;   ///< triangles drawn (fan triangles for the stencil methods)
  std::size_t quads = 0;       ///< quads drawn (arc cover quads, trapezoids, path covers)
  std::size_t curves = 0;      ///< arcs and segments after the approximation
  std::size_t batches = 0;     ///< stencil passes
  std::size_t gl_triangles = 0;  ///< triangles sent to GL (a quad is two)
  /// The area of everything drawn (every triangle of every pass, in square pixels) over the
  /// picture's area: how many times a frame touches each pixel on average, the fill cost.
  double coverage = 0;
  /// The part of it drawn by the curved shader (arc tests, per-sample shading).
  double curved_coverage = 0;
  double tolerance = 0;        ///< the approximation's tolerance, document units
  double approx_ms = 0, decompose_ms = 0, tessellate_ms = 0, vertices_ms = 0;
};

struct Prepared {
  Method method = Method::Trapezoids;
  View view;
  std::vector<Vertex> vertices;
  std::vector<DrawItem> items;
  PrepareStats stats;
};

/// The CPU half: approximates, decomposes or tessellates every path and builds the vertex data.
/// Errors: the approximation's (tolerance too small for the coordinates, ...), a decomposition or
/// tessellation that fails, named by path index.
Result<Prepared> prepare(const approx::Scene& scene, const View& view, const PrepareOptions& options);

/// How frames are timed: Auto is Query on hardware and Wall on a software rasterizer
/// (ContextInfo::software).
enum class Timing { Auto, Query, Wall };
const char* timing_name(Timing t);  ///< "auto", "timer-query", "wall"

struct FrameTime {
  double ms = 0;
  bool timer_query = false;  ///< GL_TIME_ELAPSED; else wall clock between two glFinish calls
};

/// The GPU half, on a current Context: an off-screen framebuffer (RGBA8 + depth24/stencil8,
/// multisampled when samples > 1, resolved into a single-sampled one), the shaders, the uploaded
/// vertex data.
class Renderer {
 public:
  /// Errors (Value): a size below 1 or beyond GL_MAX_RENDERBUFFER_SIZE, samples beyond
  /// GL_MAX_SAMPLES; (Unsupported) a framebuffer the driver refuses.
  static Result<std::unique_ptr<Renderer>> create(const Context& context, int width, int height, int samples);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads the vertex data (once); returns the milliseconds it took (to glFinish).
  Result<double> upload(const Prepared& prepared);
  /// Draws one frame: clear to white, the draw items, the multisample resolve; timed by
  /// GL_TIME_ELAPSED (Query, where the driver has it) or by the wall clock between two glFinish
  /// calls (Wall).
  Result<FrameTime> draw(Timing timing = Timing::Auto);
  /// The last frame's pixels.
  Result<Image> read();
  int samples() const { return samples_; }

 private:
  explicit Renderer(const Context& context);
  struct Gpu;
  const Context& context_;
  std::unique_ptr<Gpu> gpu_;
  int width_ = 0, height_ = 0, samples_ = 1;
  std::vector<DrawItem> items_;
};

}  // namespace arcsweep::render
