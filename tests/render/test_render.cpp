// The render layer: contexts, views, the five methods against each other, against geometry worked
// out by hand and against rsvg-convert (the reference rasterizer), bad input, PNG files.
#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <arcsweep/approx/svg.hpp>
#include <arcsweep/render/context.hpp>
#include <arcsweep/render/image.hpp>
#include <arcsweep/render/reference.hpp>
#include <arcsweep/render/render.hpp>

using namespace arcsweep;
using namespace arcsweep::render;

namespace {

const std::string kData = std::string(ARCSWEEP_SOURCE_DIR) + "/data/";
const std::string kShapes = std::string(ARCSWEEP_SOURCE_DIR) + "/tests/render/data/";

// One OSMesa context for the whole run (made current on the test thread).
const Context& context() {
  static std::unique_ptr<Context> c = [] {
    auto r = Context::create(Backend::OSMesa);
    if (!r) FAIL("no OSMesa context: " << r.error().to_string());
    return std::move(r.value());
  }();
  return *c;
}

approx::Scene load(const std::string& path) {
  auto s = approx::read_svg_file(path);
  if (!s) FAIL(s.error().to_string());
  return std::move(s.value());
}

struct Drawn {
  Image image;
  PrepareStats stats;
};

Drawn draw(const approx::Scene& scene, int width, const PrepareOptions& po, int samples = 4) {
  auto view = fit_view(scene, width);
  REQUIRE(view.ok());
  auto prepared = prepare(scene, view.value(), po);
  if (!prepared) FAIL(method_name(po.method) << ": " << prepared.error().to_string());
  auto renderer = Renderer::create(context(), view->width, view->height, samples);
  if (!renderer) FAIL(renderer.error().to_string());
  REQUIRE(renderer.value()->upload(prepared.value()).ok());
  auto frame = renderer.value()->draw();
  if (!frame) FAIL(frame.error().to_string());
  auto image = renderer.value()->read();
  REQUIRE(image.ok());
  return {std::move(image.value()), prepared->stats};
}

Drawn draw(const std::string& path, Method m, int width, std::optional<FillRule> rule = std::nullopt) {
  PrepareOptions po;
  po.method = m;
  po.rule = rule;
  return draw(load(path), width, po);
}

bool is_colour(const Image& im, int x, int y, int r, int g, int b) {
  const std::uint8_t* p = im.pixel(x, y);
  return std::abs(p[0] - r) <= 8 && std::abs(p[1] - g) <= 8 && std::abs(p[2] - b) <= 8;
}

double share(const Image& a, const Image& b) {
  auto d = compare(a, b);
  REQUIRE(d.ok());
  return d->share();
}

// Every method within 0.5 % of rsvg-convert, and of each other.
void check_against_reference(const std::string& path, int width) {
  INFO(path << " at " << width << " pixels");
  auto reference = reference_picture(path, width);
  if (!reference) FAIL("reference picture: " << reference.error().to_string());
  std::vector<Image> pictures;
  for (Method m : kAllMethods) {
    Drawn d = draw(path, m, width);
    INFO(method_name(m));
    REQUIRE(d.image.width == reference->width);
    REQUIRE(d.image.height == reference->height);
    const double s = share(d.image, reference.value());
    UNSCOPED_INFO(method_name(m) << ": " << 100 * s << " % of the pixels differ from rsvg-convert");
    CHECK(s <= 0.005);
    pictures.push_back(std::move(d.image));
  }
  for (std::size_t i = 0; i < pictures.size(); ++i)
    for (std::size_t j = i + 1; j < pictures.size(); ++j) {
      INFO(method_name(kAllMethods[i]) << " against " << method_name(kAllMethods[j]));
      CHECK(share(pictures[i], pictures[j]) <= 0.005);
    }
}

}  // namespace

TEST_CASE("an OSMesa context is a core profile of 3.3 or later and names itself", "[render]") {
  const ContextInfo& info = context().info();
  CHECK(info.backend == Backend::OSMesa);
  CHECK(!info.renderer.empty());
  CHECK(!info.version.empty());
  CHECK(info.major * 10 + info.minor >= 33);
  CHECK(info.max_samples >= 1);
  CHECK(info.max_renderbuffer_size >= 1024);
  CHECK(context().describe().find(info.renderer) != std::string::npos);
}

TEST_CASE("the EGL backend draws what OSMesa draws, or says why there is none", "[render]") {
  // EGL needs its own thread: a thread has one current context, and OSMesa's is current here.
  std::string why;
  Image egl_picture;
  std::thread t([&] {
    auto c = Context::create(Backend::Egl);
    if (!c) {
      why = c.error().to_string();
      return;
    }
    const approx::Scene scene = load(kShapes + "hole.svg");
    auto view = fit_view(scene, 128).value();
    PrepareOptions po;
    auto prepared = prepare(scene, view, po).value();
    auto r = Renderer::create(*c.value(), view.width, view.height, std::min(4, c.value()->info().max_samples));
    if (!r) {
      why = r.error().to_string();
      return;
    }
    r.value()->upload(prepared);
    r.value()->draw();
    egl_picture = r.value()->read().value();
  });
  t.join();
  if (egl_picture.width == 0) {
    WARN("EGL backend skipped: " << why);
    CHECK(why.find("EGL") != std::string::npos);
    return;
  }
  PrepareOptions po;
  const Drawn d = draw(load(kShapes + "hole.svg"), 128, po);
  CHECK(share(d.image, egl_picture) <= 0.005);
}

TEST_CASE("the view is rsvg-convert's: width given, height from the aspect, viewBox fitted", "[render]") {
  approx::Scene s;
  s.has_viewbox = true;
  s.viewbox[0] = 10, s.viewbox[1] = 20, s.viewbox[2] = 300, s.viewbox[3] = 150;
  View v = fit_view(s, 100).value();
  CHECK(v.width == 100);
  CHECK(v.height == 50);
  CHECK(v.scale == Approx(1.0 / 3));
  CHECK(v.tx == Approx(-10.0 / 3));
  CHECK(v.ty == Approx(-20.0 / 3));
  // 301 / 3 = 100.33 rows: rounded up.
  s.viewbox[3] = 301;
  CHECK(fit_view(s, 300).value().height == 301);
  CHECK(fit_view(s, 900).value().height == 903);
  // width and height in mm with a viewBox: the aspect comes from width and height.
  s.width = 400, s.height = 200, s.viewbox[2] = 100, s.viewbox[3] = 100, s.viewbox[0] = s.viewbox[1] = 0;
  v = fit_view(s, 200).value();
  CHECK(v.height == 100);
  CHECK(v.scale == Approx(1.0));  // the 100x100 viewBox met in 200x100: scale 1, centred in x
  CHECK(v.tx == Approx(50));
  CHECK(v.ty == Approx(0));
  // WxH: fitted, centred.
  v = fit_view(s, 200, 300).value();
  CHECK(v.height == 300);
  CHECK(v.scale == Approx(2));
  CHECK(v.ty == Approx(50));
  CHECK_FALSE(fit_view(s, 0).ok());
  approx::Scene none;
  CHECK_FALSE(fit_view(none, 100).ok());
}

TEST_CASE("every method fills by the rule: even-odd leaves a winding-2 disk empty, nonzero fills it", "[render]") {
  for (const char* file : {"nested_squares.svg", "nested_circles.svg"}) {
    for (Method m : kAllMethods) {
      INFO(file << ", " << method_name(m));
      // 200 x 200 pixels: one pixel per document unit.
      const Drawn even = draw(kShapes + file, m, 200, FillRule::EvenOdd);
      const Drawn nonzero = draw(kShapes + file, m, 200, FillRule::NonZero);
      CHECK(is_colour(even.image, 100, 100, 255, 255, 255));  // the inner disk / square
      CHECK(is_colour(nonzero.image, 100, 100, 0, 0, 0));
      for (const Image* im : {&even.image, &nonzero.image}) {
        CHECK(is_colour(*im, 45, 100, 0, 0, 0));   // between the two boundaries
        CHECK(is_colour(*im, 100, 45, 0, 0, 0));
        CHECK(is_colour(*im, 5, 5, 255, 255, 255));  // outside
        CHECK(is_colour(*im, 195, 100, 255, 255, 255));
      }
    }
  }
}

TEST_CASE("the bundled SVGs by every method are within 0.5 % of rsvg-convert and of each other", "[render][reference]") {
  REQUIRE(have_reference_rasterizer());  // scripts/deps.sh installs librsvg2-bin
  check_against_reference(kData + "tiger.svg", 512);
  check_against_reference(kData + "spiral-high-winding.svg", 512);
  check_against_reference(kData + "spiral-low-winding.svg", 512);
  check_against_reference(kData + "self_intersecting_path.svg", 400);
  check_against_reference(kData + "lion.svg", 400);
  check_against_reference(kData + "at_paragraph_snowman_thunder_cloud.svg", 400);
}

TEST_CASE("holes, self-intersections, slivers, nearly full arcs and tangent circles by every method", "[render][reference]") {
  REQUIRE(have_reference_rasterizer());
  for (const char* file : {"hole.svg", "star.svg", "sliver.svg", "near_full_arc.svg", "tangent_circles.svg", "nested_circles.svg"})
    check_against_reference(kShapes + file, 300);
}

TEST_CASE("batched stencil passes draw what path-by-path passes draw", "[render]") {
  // 400 small squares in a grid, none overlapping, and one big disk over them all.
  std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">)";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      svg += "<rect x=\"" + std::to_string(10 * i + 1) + "\" y=\"" + std::to_string(10 * j + 1) +
             "\" width=\"7\" height=\"7\" fill=\"#" + (((i + j) % 2) ? "a02020" : "2040a0") + "\"/>";
  svg += R"(<circle cx="100" cy="100" r="60" fill="#20a040" fill-opacity="0.6"/></svg>)";
  const approx::Scene scene = approx::read_svg(svg, "<grid>").value();
  for (Method m : {Method::StencilArcs, Method::StencilLines}) {
    INFO(method_name(m));
    PrepareOptions po;
    po.method = m;
    const Drawn batched = draw(scene, 200, po);
    po.batch = false;
    const Drawn single = draw(scene, 200, po);
    CHECK(batched.stats.batches == 2);  // the squares together, then the disk over them
    CHECK(single.stats.batches == 401);
    CHECK(share(batched.image, single.image) == 0);
    CHECK(is_colour(batched.image, 4, 4, 0x20, 0x40, 0xa0));
    CHECK(is_colour(batched.image, 14, 4, 0xa0, 0x20, 0x20));
  }
}

TEST_CASE("impossible sizes, sample counts and rules are errors, not pictures", "[render]") {
  const ContextInfo& info = context().info();
  CHECK_FALSE(Renderer::create(context(), 0, 10, 1).ok());
  auto too_big = Renderer::create(context(), info.max_renderbuffer_size + 1, 10, 1);
  REQUIRE_FALSE(too_big.ok());
  CHECK(too_big.error().message.find("largest framebuffer") != std::string::npos);
  auto samples = Renderer::create(context(), 10, 10, 64);
  REQUIRE_FALSE(samples.ok());
  CHECK(samples.error().message.find("--msaa 64") != std::string::npos);
  CHECK(Renderer::create(context(), 10, 10, info.max_samples).ok());

  const approx::Scene scene = load(kShapes + "hole.svg");
  const View view = fit_view(scene, 64).value();
  PrepareOptions po;
  po.method = Method::StencilLines;
  po.rule = FillRule::Positive;
  auto p = prepare(scene, view, po);
  REQUIRE_FALSE(p.ok());
  CHECK(p.error().kind == Error::Kind::Unsupported);
  po.method = Method::Trapezoids;  // the decomposition has every rule
  CHECK(prepare(scene, view, po).ok());
  po.tolerance = 1e-300;  // below what double coordinates of this size can hold
  CHECK_FALSE(prepare(scene, view, po).ok());
}

TEST_CASE("piece colours give each trapezoid its own colour, same coverage", "[render]") {
  const approx::Scene scene = load(kShapes + "hole.svg");
  PrepareOptions po;
  const Drawn plain = draw(scene, 100, po);
  po.piece_colours = true;
  const Drawn pieces = draw(scene, 100, po);
  CHECK(plain.stats.quads == pieces.stats.quads);
  CHECK(share(plain.image, pieces.image) > 0.05);  // recoloured
  int white_plain = 0, white_pieces = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      white_plain += is_colour(plain.image, x, y, 255, 255, 255);
      white_pieces += is_colour(pieces.image, x, y, 255, 255, 255);
    }
  CHECK(std::abs(white_plain - white_pieces) <= 20);
}

TEST_CASE("PNG files round-trip and bad ones are errors", "[render]") {
  Image im;
  im.width = 3, im.height = 2;
  for (int i = 0; i < 6; ++i) im.rgba.insert(im.rgba.end(), {std::uint8_t(40 * i), std::uint8_t(255 - i), 7, std::uint8_t(200 + i)});
  const std::string path = std::string(ARCSWEEP_BINARY_DIR) + "/roundtrip.png";
  REQUIRE_FALSE(write_png(path, im).has_value());
  auto back = read_png(path);
  REQUIRE(back.ok());
  CHECK(back->width == 3);
  CHECK(back->height == 2);
  CHECK(back->rgba == im.rgba);
  CHECK(read_png(kShapes + "hole.svg").error().message == "not a PNG file");
  CHECK(read_png(kShapes + "no_such.png").error().message == "cannot open file");
  // A PNG cut short.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  std::vector<char> bytes(4096);
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
  std::fclose(f);
  const std::string cut = std::string(ARCSWEEP_BINARY_DIR) + "/cut.png";
  f = std::fopen(cut.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size() / 2, f);
  std::fclose(f);
  CHECK_FALSE(read_png(cut).ok());
  CHECK(write_png("/no/such/dir/x.png", im).has_value());
  CHECK_FALSE(compare(im, Image{}).ok());
}

TEST_CASE("prepare reports approx then paths, each from 0 to 1, the same result as without", "[render]") {
  const approx::Scene scene = load(kData + "tiger.svg");
  const View view = fit_view(scene, 256).value();
  for (const Method m : kAllMethods) {
    PrepareOptions po;
    po.method = m;
    const auto plain = prepare(scene, view, po);
    REQUIRE(plain.ok());
    std::vector<std::pair<std::string, double>> calls;
    po.progress = [&calls](const char* stage, double fraction) { calls.emplace_back(stage, fraction); };
    const auto reported = prepare(scene, view, po);
    REQUIRE(reported.ok());
    CHECK(reported->vertices.size() == plain->vertices.size());
    std::vector<std::string> stages;
    for (std::size_t i = 0; i < calls.size(); ++i) {
      if (i == 0 || calls[i].first != calls[i - 1].first) {
        stages.push_back(calls[i].first);
        CHECK(calls[i].second == 0.0);
      } else {
        CHECK(calls[i].second >= calls[i - 1].second);
      }
      if (i + 1 == calls.size() || calls[i + 1].first != calls[i].first) CHECK(calls[i].second == 1.0);
    }
    CHECK(stages == std::vector<std::string>{"approx", "paths"});
    CHECK(calls.size() > 100);  // the tiger's 130 paths and ~2000 curves report as they go
  }
}
