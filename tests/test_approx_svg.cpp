// SVG input (approx/svg.hpp) and the path-data grammar (approx/path.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <arcsweep/approx/path.hpp>
#include <arcsweep/approx/svg.hpp>

using namespace arcsweep;
using namespace arcsweep::approx;

namespace {

std::vector<PathCommand> parse_ok(const std::string& d) {
  auto r = parse_path_data(d);
  INFO(d << " -> " << (r ? "" : r.error().to_string()));
  REQUIRE(r.ok());
  return r.value();
}

std::string parse_error(const std::string& d) {
  auto r = parse_path_data(d);
  REQUIRE_FALSE(r.ok());
  return r.error().message;
}

Scene svg_ok(const std::string& body, const std::string& extra_root = "") {
  const std::string text = "<svg xmlns=\"http://www.w3.org/2000/svg\"" + extra_root + ">\n" + body + "\n</svg>\n";
  auto r = read_svg(text, "t.svg");
  INFO(text << (r ? "" : r.error().to_string()));
  REQUIRE(r.ok());
  return r.value();
}

Error svg_error(const std::string& text) {
  auto r = read_svg(text, "t.svg");
  REQUIRE_FALSE(r.ok());
  return r.error();
}

/// All points where pieces start, in order (for transform tests).
std::vector<Point> starts(const Scene& s) {
  std::vector<Point> out;
  for (const auto& p : s.paths)
    for (const auto& sp : p.subpaths)
      for (const auto& pc : sp.curves) out.push_back(pc.from);
  return out;
}

bool near(Point a, Point b, double eps = 1e-12) { return std::abs(a.x - b.x) <= eps && std::abs(a.y - b.y) <= eps; }

}  // namespace

TEST_CASE("path data: compact numbers and implicit repeats", "[approx][svg]") {
  const auto c = parse_ok("M1.5.5e-3-2 3l1-1 2 2z");
  REQUIRE(c.size() == 5);
  CHECK(c[0] == PathCommand{'M', {1.5, 0.5e-3}});
  CHECK(c[1] == PathCommand{'L', {-2, 3}});  // the pair after a moveto is a lineto
  CHECK(c[2] == PathCommand{'l', {1, -1}});
  CHECK(c[3] == PathCommand{'l', {2, 2}});   // implicit repeat of l
  CHECK(c[4] == PathCommand{'z', {}});
}

TEST_CASE("path data: grammar cases", "[approx][svg]") {
  SECTION("moveto pairs become linetos of the same case") {
    const auto c = parse_ok("m 0 0 1 1 2 2 M 5 5 6 6");
    REQUIRE(c.size() == 5);
    CHECK(c[1].letter == 'l');
    CHECK(c[2].letter == 'l');
    CHECK(c[4] == PathCommand{'L', {6, 6}});
  }
  SECTION("arc flags without separators") {
    const auto c = parse_ok("M0 0a1 1 0 00 1 1A2,2,30,1,1,5,5");
    REQUIRE(c.size() == 3);
    CHECK(c[1] == PathCommand{'a', {1, 1, 0, 0, 0, 1, 1}});
    CHECK(c[2] == PathCommand{'A', {2, 2, 30, 1, 1, 5, 5}});
  }
  SECTION("every command letter") {
    const auto c = parse_ok("M0,0L1,1H2V3C1 1 2 2 3 3S4 4 5 5Q6 6 7 7T8 8A1 1 0 0 1 9 9Zm1 1l1 1h1v1c1 1 1 1 1 1s1 1 1 1q1 1 1 1t1 1a1 1 0 1 0 1 1z");
    std::string letters;
    for (const auto& x : c) letters += x.letter;
    CHECK(letters == "MLHVCSQTAZmlhvcsqtaz");
  }
  SECTION("exponents and signs") {
    const auto c = parse_ok("M1e2-1E-2L+.5-.5e+1");
    CHECK(c[0] == PathCommand{'M', {100, -0.01}});
    CHECK(c[1] == PathCommand{'L', {0.5, -5}});
  }
  SECTION("empty and blank data draw nothing") {
    CHECK(parse_ok("").empty());
    CHECK(parse_ok(" \n\t").empty());
  }
  SECTION("errors name the column") {
    CHECK(parse_error("L 1 2") == "path data, column 1: path data must begin with a moveto (M or m)");
    CHECK(parse_error("M 1") == "path data, column 4: command 'M' needs 2 numbers, found 1");
    CHECK(parse_error("M 1 2 X") == "path data, column 7: unexpected character 'X' (expected a command letter)");
    CHECK(parse_error("M0 0 A1 1 0 2 0 1 1") == "path data, column 13: arc flag must be 0 or 1, found '2'");
    CHECK(parse_error("M 1 2,") == "path data, column 7: expected a number after ','");
    CHECK(parse_error("M 1e999 0").find("too large for a double") != std::string::npos);
    CHECK(parse_error("M 1 2 L 3 .") == "path data, column 11: expected a number, found '.'");
  }
}

TEST_CASE("path data: format then parse gives the same commands, bit for bit", "[approx][svg]") {
  for (const char* d : {"M1.5.5e-3-2 3l1-1 2 2z", "m-0 -0 0.1 0.2 1e-300 5e-324", "M0 0a1 1 0 00 1 1 2 2 45 1 1 3 3",
                        "M 1 2 C 3 4 5 6 7 8 S 1 1 2 2 Q 0 0 1 1 T 4 4 H 5 V 6 Z"}) {
    const auto c = parse_ok(d);
    const auto again = parse_ok(format_path_data(c));
    CHECK(again == c);
  }
}

TEST_CASE("path geometry: relative commands, S/T reflection, closing", "[approx][svg]") {
  const auto c = parse_ok("M10 10 h5 v5 l-5 0 z m1 1 c0 1 1 1 1 0 s1 -1 1 0");
  BuildCounts n;
  auto sub = build_subpaths(c, Affine{}, &n);
  REQUIRE(sub.ok());
  REQUIRE(sub->size() == 2);
  const auto& sq = sub.value()[0].curves;
  REQUIRE(sq.size() == 4);
  CHECK(sq[0].to == Point{15, 10});
  CHECK(sq[3].to == Point{10, 10});
  // the second subpath starts at the first one's start + (1, 1) (relative moveto after z)
  const auto& cu = sub.value()[1].curves;
  REQUIRE(cu.size() == 3);  // two cubics + the closing line
  CHECK(cu[0].from == Point{11, 11});
  CHECK(cu[1].cubic.p[1] == Point{12, 10});  // reflection of (11, 12) about (12, 11)
  CHECK(cu[2].kind == CurveKind::Line);
  CHECK(n.closing_lines == 2);  // z after a gap closes with a segment, and so does the open end
  // shared end points are the same doubles
  for (const auto& s : sub.value())
    for (std::size_t i = 0; i < s.curves.size(); ++i) CHECK(s.curves[i].to == s.curves[(i + 1) % s.curves.size()].from);
}

TEST_CASE("path geometry: circular and elliptical arcs", "[approx][svg]") {
  SECTION("a circular arc stays circular under a similarity") {
    auto sub = build_subpaths(parse_ok("M0 0 A5 5 0 0 1 10 0"), Affine::rotate_deg(30) * Affine::scale(2, 2));
    REQUIRE(sub.ok());
    const PathCurve& p = sub.value()[0].curves[0];
    CHECK(p.kind == CurveKind::CircularArc);
    CHECK(p.radius == Approx(10));
    CHECK(std::abs(p.dtheta) == Approx(M_PI));
  }
  SECTION("non-uniform scale makes it elliptical") {
    auto sub = build_subpaths(parse_ok("M0 0 A5 5 0 0 1 10 0"), Affine::scale(1, 2));
    REQUIRE(sub.ok());
    CHECK(sub.value()[0].curves[0].kind == CurveKind::EllipticalArc);
  }
  SECTION("too small radii are scaled up (F.6.6)") {
    auto sub = build_subpaths(parse_ok("M0 0 A1 1 0 0 1 10 0"), Affine{});
    REQUIRE(sub.ok());
    const PathCurve& p = sub.value()[0].curves[0];
    CHECK(p.radius == Approx(5));
    CHECK(near(p.arc_point(p.theta0 + p.dtheta / 2), Point{5, -5}, 1e-9));  // sweep=1: y-down clockwise on screen
  }
  SECTION("the flags decide the sweep when the ends are within rounding as seen from the centre") {
    // Radius 1e16, ends 1 apart: the computed angle between them is rounding noise (here exactly
    // 0); F.6.5.6's "add 2 pi by its sign" turned such large arcs into tiny ones (a fuzz input,
    // fuzz/corpus/svg_path/regress_huge_circle_large_arc). Each flag combination.
    for (const bool large : {false, true})
      for (const bool sweep : {false, true}) {
        const std::string d = std::string("M0 0 A1e16 1e16 30 ") + (large ? "1 " : "0 ") + (sweep ? "1" : "0") + " 0 1";
        auto sub = build_subpaths(parse_ok(d), Affine{});
        REQUIRE(sub.ok());
        const PathCurve& p = sub.value()[0].curves[0];
        INFO(d << ": dtheta " << p.dtheta);
        const Point mid = p.arc_point(p.theta0 + p.dtheta / 2);
        if (large) {
          CHECK((p.dtheta > 0) == sweep);
          CHECK(std::abs(p.dtheta) > M_PI);
          CHECK(std::hypot(mid.x, mid.y) > 1.9e16);  // the other side of the circle
        } else {
          CHECK(std::abs(p.dtheta) < 1e-15);  // (0 here: the chord, to rounding)
          CHECK(std::hypot(mid.x, mid.y) < 2);
        }
      }
  }
  SECTION("zero radius is a line") {
    auto sub = build_subpaths(parse_ok("M0 0 A0 1 0 0 1 10 0"), Affine{});
    REQUIRE(sub.ok());
    CHECK(sub.value()[0].curves[0].kind == CurveKind::Line);
  }
}

TEST_CASE("svg: shapes, transforms and styles", "[approx][svg]") {
  SECTION("nested groups compose transforms, parent first") {
    const Scene s = svg_ok("<g transform='translate(10,0)'><g transform='scale(2)'><rect x='1' y='1' width='1' height='1'/></g></g>");
    REQUIRE(s.paths.size() == 1);
    const auto p = starts(s);
    REQUIRE(p.size() == 4);
    CHECK(p[0] == Point{12, 2});
    CHECK(p[1] == Point{14, 2});
  }
  SECTION("every transform function") {
    const Scene s = svg_ok(
        "<path d='M1 0 L0 0 L0 1z' transform='matrix(1 0 0 1 5 6) rotate(90) skewX(45) skewY(0) scale(1,1) translate(0)'/>");
    const auto p = starts(s);
    // (1,0): skewX(45) keeps it, rotate(90) -> (0,1), matrix -> (5,7)
    CHECK(near(p[0], Point{5, 7}));
    const Scene r = svg_ok("<rect width='2' height='2' transform='rotate(180 1 1)'/>");
    CHECK(near(starts(r)[0], Point{2, 2}));
  }
  SECTION("fill, fill-rule, opacities and the style attribute") {
    const Scene s = svg_ok(
        "<g fill='red' opacity='0.5'><path d='M0 0h1v1z' style='fill-rule:evenodd; fill-opacity: 0.5'/>"
        "<path d='M0 0h1v1z' fill='#0f0' style='fill:#0000ff'/><path d='M0 0h1v1z' fill='none'/></g>");
    REQUIRE(s.paths.size() == 2);
    CHECK(s.paths[0].fill == Rgb{255, 0, 0});
    CHECK(s.paths[0].rule == FillRule::EvenOdd);
    CHECK(s.paths[0].opacity == Approx(0.25));
    CHECK(s.paths[1].fill == Rgb{0, 0, 255});  // style wins over the attribute
    CHECK(s.paths[1].rule == FillRule::NonZero);
    CHECK(s.unfilled == 1);
  }
  SECTION("every CSS colour keyword, in any case") {
    // Values from CSS Color Module Level 4 (checked once against matplotlib's CSS4 table).
    const Scene s = svg_ok(
        "<path d='M0 0h1v1z' fill='RebeccaPurple'/><path d='M0 0h1v1z' fill='lightgoldenrodyellow'/>"
        "<path d='M0 0h1v1z' fill='DarkSlateGrey'/><path d='M0 0h1v1z' fill='aliceblue'/>"
        "<path d='M0 0h1v1z' fill='yellowgreen'/>");
    REQUIRE(s.paths.size() == 5);
    CHECK(s.paths[0].fill == Rgb{102, 51, 153});
    CHECK(s.paths[1].fill == Rgb{250, 250, 210});
    CHECK(s.paths[2].fill == Rgb{47, 79, 79});
    CHECK(s.paths[3].fill == Rgb{240, 248, 255});
    CHECK(s.paths[4].fill == Rgb{154, 205, 50});
  }
  SECTION("circle under a similarity is a circle; ellipse and rounded rect have arcs") {
    const Scene s = svg_ok("<circle cx='1' cy='2' r='3' transform='rotate(30) scale(2)'/><ellipse rx='2' ry='1'/>"
                           "<rect width='10' height='4' rx='1'/>");
    REQUIRE(s.paths.size() == 3);
    const PathCurve& c = s.paths[0].subpaths[0].curves[0];
    CHECK(c.kind == CurveKind::Circle);
    CHECK(c.radius == Approx(6));
    CHECK(s.paths[1].subpaths[0].curves[0].kind == CurveKind::EllipticalArc);
    int arcs = 0;
    for (const auto& pc : s.paths[2].subpaths[0].curves) arcs += pc.kind == CurveKind::CircularArc;
    CHECK(arcs == 4);
  }
  SECTION("polygon, polyline, line") {
    const Scene s = svg_ok("<polygon points='0,0 1,0 1,1'/><polyline points='0 0 2 0 2 2'/><line x1='0' y1='0' x2='1' y2='1'/>");
    REQUIRE(s.paths.size() == 3);
    CHECK(s.paths[0].subpaths[0].curves.size() == 3);
    CHECK(s.paths[1].subpaths[0].curves.size() == 3);  // closed for filling
  }
  SECTION("use with x, y and its own transform") {
    const Scene s = svg_ok("<defs><rect id='r' width='1' height='1'/></defs><use href='#r' x='5' y='1'/>"
                           "<use xlink:href='#r' transform='scale(2)' xmlns:xlink='http://www.w3.org/1999/xlink'/>");
    REQUIRE(s.paths.size() == 2);
    CHECK(starts(s)[0] == Point{5, 1});
    CHECK(starts(s)[5] == Point{2, 0});
  }
  SECTION("viewBox, width and height") {
    const Scene s = svg_ok("", " width='200mm' height='100' viewBox='0 0 800 400'");
    CHECK(s.has_viewbox);
    CHECK(s.viewbox[2] == 800);
    CHECK(s.width == Approx(200 * 96 / 25.4));
    CHECK(s.height == 100);
  }
  SECTION("unknown elements: one warning per kind") {
    const Scene s = svg_ok("<text>a</text>\n<text>b</text>\n<image/>");
    REQUIRE(s.warnings.size() == 2);
    CHECK(s.warnings[0] == "t.svg:2: <text> is not supported; ignored");
    CHECK(s.warnings[1] == "t.svg:4: <image> is not supported; ignored");
  }
}

TEST_CASE("svg: errors carry FILE:LINE", "[approx][svg]") {
  Error e = svg_error("<svg xmlns='http://www.w3.org/2000/svg'>\n\n<path d='M0 0 L1'/>\n</svg>");
  CHECK(e.to_string() == "t.svg:3: path data, column 8: command 'L' needs 2 numbers, found 1");
  e = svg_error("<svg>\n<g>\n<path d='M0 0'>\n</svg>");
  CHECK(e.file == "t.svg");
  CHECK(e.line == 4);
  CHECK(e.message.rfind("XML: ", 0) == 0);
  e = svg_error("<svg>\n<rect width='-1' height='1'/></svg>");
  CHECK(e.to_string() == "t.svg:2: <rect> with a negative width or height");
  e = svg_error("<svg>\n<g transform='rotate(1 2)'/></svg>");
  CHECK(e.line == 2);
  CHECK(e.message.find("rotate() with 2 arguments") != std::string::npos);
  e = svg_error("<svg><path d='M0 0h1v1z' fill='notacolour'/></svg>");
  CHECK(e.message == "fill \"notacolour\" is not a colour this reader knows");
  e = svg_error("<html/>");
  CHECK(e.message == "the root element is <html>, not <svg>");
  e = svg_error("<svg><use href='#nothing'/></svg>");
  CHECK(e.kind == Error::Kind::Value);
  e = svg_error("<svg><path d='M1e308 0 L1 1' transform='scale(10)'/></svg>");
  CHECK(e.message.find("not finite") != std::string::npos);
  e = svg_error("<svg>\n<rect width='50%' height='1'/></svg>");
  CHECK(e.to_string() == "t.svg:2: attribute width: a percentage length needs a viewBox or a width and height on <svg>");
  e = svg_error("<svg width='100%'/>");
  CHECK(e.kind == Error::Kind::Unsupported);
}

TEST_CASE("svg: percentage lengths refer to the viewport", "[approx][svg]") {
  // viewBox 200 x 100: x-like lengths are per cent of 200, y-like of 100, r of
  // sqrt((200^2 + 100^2) / 2) = sqrt(25000).
  const Scene s = svg_ok("<rect x='10%' y='10%' width='50%' height='50%'/><circle cx='50%' cy='50%' r='10%'/>",
                         " width='10cm' height='5cm' viewBox='0 0 200 100'");
  REQUIRE(s.paths.size() == 2);
  const auto& rect = s.paths[0].subpaths[0].curves;
  CHECK(rect[0].from == Point{20, 10});
  CHECK(rect[0].to == Point{120, 10});
  CHECK(rect[1].to == Point{120, 60});
  const PathCurve& c = s.paths[1].subpaths[0].curves[0];
  CHECK(c.kind == CurveKind::Circle);
  CHECK(c.centre == Point{100, 50});
  CHECK(c.radius == Approx(std::sqrt(25000.0) / 10).epsilon(1e-15));
  // Without a viewBox, width and height (in px) are the viewport.
  const Scene t = svg_ok("<rect x='25%' y='0' width='50%' height='50%'/>", " width='400' height='300'");
  REQUIRE(t.paths.size() == 1);
  CHECK(t.paths[0].subpaths[0].curves[0].from == Point{100, 0});
  CHECK(t.paths[0].subpaths[0].curves[0].to == Point{300, 0});
  CHECK(t.paths[0].subpaths[0].curves[1].to == Point{300, 150});
}

TEST_CASE("svg: the bundled samples read", "[approx][svg]") {
  const std::string dir = std::string(ARCSWEEP_SOURCE_DIR) + "/data/";
  auto hi = read_svg_file(dir + "spiral-high-winding.svg");
  REQUIRE(hi.ok());
  REQUIRE(hi->paths.size() == 1);
  CHECK(hi->paths[0].rule == FillRule::EvenOdd);
  long cubics = 0;
  for (const auto& sp : hi->paths[0].subpaths)
    for (const auto& p : sp.curves) cubics += p.kind == CurveKind::Cubic;
  CHECK(cubics == 30);  // as data/SOURCES.md says
  auto tiger = read_svg_file(dir + "tiger.svg");
  REQUIRE(tiger.ok());
  CHECK(tiger->paths.size() + std::size_t(tiger->unfilled) == 138);  // data/SOURCES.md: 138 paths
}
