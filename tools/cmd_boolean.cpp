// arcsweep boolean A [B] --op union|intersection|difference|xor [--fill-rule R] [--fill-rule-b R]
//                 [--biarc|--lines --tolerance T] [-o OUT(.curves|.svg)] [--json] [--svg PICTURE.svg]
//                 [--pieces PIECES.json] [--snap GRID]
//
// A boolean operation on the regions of two inputs, exactly (docs/boolean.md). A .curves operand is
// one region under its fill rule (default nonzero); an .svg operand is the union of its filled
// paths, each under its own fill rule unless one is given, approximated first as `arcsweep
// approx` does. With only A, --op union gives A's filled region as a clean boundary.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {
namespace {

struct BooleanCliOptions {
  std::string a, b;
  std::string op = "union";
  std::string rule_a, rule_b;  // empty: nonzero for .curves, each path's own for .svg
  bool biarc = false, lines = false;
  double tolerance = 0;
  std::string out;
  bool json = false;
  std::string picture;
  std::string pieces;
  double snap = 0;  // 0: not snapped
};

// --pieces: the overlay of every operand path cut into pieces, each with the paths that cover it
// (GIS "union" / "identity": attributes join by index), its exact area and its boundary as SVG
// path data in the operands' coordinates.
int write_pieces(const std::string& file, const Overlay& o, const std::vector<Region>& regions) {
  const std::vector<OverlayPiece> pieces = overlay_pieces(o);
  std::ostringstream j;
  j << "{\"operands\": [";
  for (std::size_t i = 0; i < regions.size(); ++i)
    j << (i ? ", " : "") << "{\"index\": " << i << ", \"name\": " << json_string(regions[i].name)
      << ", \"file\": " << json_string(regions[i].file) << "}";
  j << "],\n \"pieces\": [";
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const OverlayPiece& p = pieces[k];
    std::size_t holes = 0;
    for (const RegionCycle& c : p.boundary) holes += c.hole();
    j << (k ? ",\n  " : "\n  ") << "{\"covering\": [";
    for (std::size_t i = 0; i < p.covering.size(); ++i) j << (i ? ", " : "") << p.covering[i];
    j << "], \"area\": " << json_area(p.area) << ", \"outer_boundaries\": " << p.boundary.size() - holes
      << ", \"holes\": " << holes << ", \"path\": " << json_string(region_svg_path(p.boundary)) << "}";
  }
  j << "]}\n";
  return write_text_file(file, [&](std::ostream& out) { out << j.str(); });
}

// One operand (`name` A or B): the regions of its paths (one for a .curves file).
std::optional<Error> read_operand(const std::string& name, const std::string& file, const std::string& rule,
                                  const BooleanCliOptions& opt, Progress& progress, std::vector<Region>* out) {
  const bool forced = !rule.empty();
  const FillRule forced_rule = parse_fill_rule(rule).value_or(FillRule::NonZero);  // (validated by CLI11)
  if (!has_svg_extension(file)) {
    auto input = read_curves_reporting(file, progress);
    if (!input) return input.error();
    out->push_back(Region{std::move(input->records), forced_rule, name, file});
    return std::nullopt;
  }
  auto svg = approximate_svg(file, approx_options(opt.lines, 0, /*seed=*/false, opt.tolerance), false, progress);
  if (!svg) return svg.error();
  for (std::size_t i = 0; i < svg->result.paths.size(); ++i)
    out->push_back(Region{std::move(svg->result.paths[i].records), forced ? forced_rule : svg->scene.paths[i].rule,
                          name + " (path " + std::to_string(i) + ")", file});
  return std::nullopt;
}

int run_boolean(const BooleanCliOptions& opt) {
  Progress progress("boolean");
  std::vector<Region> regions;
  if (std::optional<Error> e = read_operand("A", opt.a, opt.rule_a, opt, progress, &regions)) return report(*e);
  const std::size_t in_a = regions.size();
  if (!opt.b.empty())
    if (std::optional<Error> e = read_operand("B", opt.b, opt.rule_b, opt, progress, &regions)) return report(*e);
  const BooleanOp op = opt.op == "intersection" ? BooleanOp::Intersection
                       : opt.op == "difference" ? BooleanOp::Difference
                       : opt.op == "xor"        ? BooleanOp::Xor
                                                : BooleanOp::Union;
  ArrangementOptions build;
  build.progress = progress.fn();
  const auto t0 = std::chrono::steady_clock::now();
  // An operand holds a face when any of its paths does.
  auto result = combine(
      regions,
      [&](const std::vector<bool>& in) {
        bool a = false, b = false;
        for (std::size_t i = 0; i < in.size(); ++i)
          if (in[i]) (i < in_a ? a : b) = true;
        return holds(op, a, b);
      },
      build);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  progress.done();
  if (!result) {
    Error e = result.error();  // (an open operand's error names it and its file)
    if (e.file.empty()) e.file = opt.a;
    return report(e);
  }
  const BooleanResult& r = *result;
  std::size_t holes = 0, arcs = 0, segments = 0;
  for (const RegionCycle& c : r.boundary) {
    holes += c.hole();
    for (const RegionCurve& k : c.curves) (k.circle ? arcs : segments) += 1;
  }
  // --snap: what -o and --svg write is the boundary snap rounded to the grid.
  std::optional<SnappedRegion> snapped;
  if (opt.snap > 0) {
    Result<SnappedRegion> s = snap_round(r, opt.snap);
    if (!s) return report(s.error());
    snapped = std::move(*s);
  }
  const std::string what = opt.op + " of " + opt.a + (opt.b.empty() ? "" : " and " + opt.b) + ": ";
  const std::string comment =
      snapped ? what + "snap rounded to the grid of step " + json_number(opt.snap) + " (" + std::to_string(snapped->cycles.size()) +
                    " cycles), outer boundaries counterclockwise, holes clockwise"
              : what + std::to_string(r.boundary.size()) + " cycles (" + std::to_string(holes) +
                    " holes), outer boundaries counterclockwise, holes clockwise; ends rounded to doubles";
  // Pictures of .svg operands keep the document's y down; .curves are drawn y up.
  const bool flip = !has_svg_extension(opt.a);
  const auto write = [&](const std::string& path, const std::vector<Outline>& outlines) {
    return snapped ? write_region(path, *snapped, comment, outlines, flip) : write_region(path, r.boundary, comment, outlines, flip);
  };
  if (!opt.out.empty())
    if (const int rc = write(opt.out, {})) return rc;
  if (!opt.picture.empty()) {
    // The operands outlined (each its own filled region), the result filled.
    std::vector<RegionCycle> outline_a, outline_b;
    const Overlay& o = r.overlay;
    const auto holds = [&](FaceId f, std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i)
        if (o.inside(f, i)) return true;
      return false;
    };
    outline_a = region_boundary(o.arrangement, [&](FaceId f) { return holds(f, 0, in_a); });
    outline_b = region_boundary(o.arrangement, [&](FaceId f) { return holds(f, in_a, regions.size()); });
    std::vector<Outline> outlines{{&outline_a, "#c0392b"}, {&outline_b, "#27ae60"}};
    if (snapped) outlines.push_back({&r.boundary, "#222222"});  // the exact result over the snapped one
    if (const int rc = write(opt.picture, outlines)) return rc;
  }
  if (!opt.pieces.empty())
    if (const int rc = write_pieces(opt.pieces, r.overlay, regions)) return rc;
  const std::size_t outer = r.boundary.size() - holes;
  if (opt.json) {
    std::cout << "{\"op\": " << json_string(opt.op) << ", \"a\": " << json_string(opt.a) << ", \"b\": "
              << (opt.b.empty() ? "null" : json_string(opt.b)) << ", \"area\": " << json_area(r.area)
              << ", \"outer_boundaries\": " << outer << ", \"holes\": " << holes << ", \"curves\": {\"arcs\": " << arcs
              << ", \"segments\": " << segments << "}, \"vertices\": " << r.overlay.arrangement.number_of_vertices()
              << ", \"build_ms\": " << json_number(build_ms);
    if (snapped) {
      std::size_t points = 0, snapped_holes = 0;
      for (const SnappedCycle& c : snapped->cycles) points += c.points.size(), snapped_holes += c.hole();
      std::cout << ", \"snap\": {\"grid\": " << json_number(snapped->grid) << ", \"area\": " << json_area(snapped->area)
                << ", \"outer_boundaries\": " << snapped->cycles.size() - snapped_holes << ", \"holes\": " << snapped_holes
                << ", \"segments\": " << points << ", \"hot_pixels\": " << snapped->hot_pixels
                << ", \"flattened\": " << (snapped->flattened ? "true" : "false") << "}";
    }
    std::cout << ", \"peak_rss_mb\": " << json_number(peak_rss_mb()) << "}\n";
  } else {
    std::cout << opt.op << " of " << opt.a << (opt.b.empty() ? "" : " and " + opt.b) << "\n"
              << "area          " << json_area(r.area) << "\n"
              << "boundary      " << outer << " outer, " << holes << " holes; " << arcs << " arcs, " << segments << " segments\n";
    if (snapped)
      std::cout << "snapped       to the grid of step " << json_number(snapped->grid) << ": area " << json_area(snapped->area) << ", "
                << snapped->cycles.size() << " cycles" << (snapped->flattened ? " (arcs flattened first)" : "") << "\n";
    if (!opt.out.empty()) std::cout << "written       " << opt.out << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_boolean(CLI::App& app) {
  auto* sub = app.add_subcommand("boolean", "Union, intersection, difference or xor of two regions, exactly");
  auto opt = std::make_shared<BooleanCliOptions>();
  sub->add_option("A", opt->a, "first operand: a .curves file (one region) or an .svg file (its filled paths)")->required();
  sub->add_option("B", opt->b, "second operand (without it, --op union gives A's filled region as a clean boundary)");
  sub->add_option("--op", opt->op, "union (the default), intersection, difference (A - B) or xor")
      ->check(CLI::IsMember({"union", "intersection", "difference", "xor"}));
  sub->add_option("--fill-rule", opt->rule_a,
                  "A's rule: evenodd, nonzero, positive or negative (default: nonzero for .curves, each path's own for .svg)")
      ->check(CLI::IsMember({"evenodd", "nonzero", "positive", "negative"}));
  sub->add_option("--fill-rule-b", opt->rule_b, "B's rule (the same choices and default)")
      ->check(CLI::IsMember({"evenodd", "nonzero", "positive", "negative"}));
  auto* biarc = sub->add_flag("--biarc", opt->biarc, ".svg: approximate by certified biarcs (the default)");
  auto* lines = sub->add_flag("--lines", opt->lines, ".svg: approximate by certified line segments");
  biarc->excludes(lines);
  sub->add_option("--tolerance", opt->tolerance, ".svg: Hausdorff tolerance in document units")->check(positive_finite());
  sub->add_option("-o,--output", opt->out, "write the result's boundary (outer counterclockwise, holes clockwise) to this .curves or .svg file");
  sub->add_flag("--json", opt->json, "print one JSON object instead of a table");
  sub->add_option("--svg", opt->picture, "draw the operands outlined and the result filled, to this SVG file");
  sub->add_option("--snap", opt->snap,
                  "snap round the result's boundary to the grid of this step (Hobby): -o and --svg write it, with no two "
                  "edges crossing; arcs are flattened first")
      ->check(positive_finite());
  sub->add_option("--pieces", opt->pieces,
                  "write the overlay of every operand path as pieces to this JSON file: for each, the paths that cover it "
                  "(by index), its exact area and its boundary as SVG path data");
  add_output_flags(sub);
  sub->callback([opt] {
    const bool svg = has_svg_extension(opt->a) || (!opt->b.empty() && has_svg_extension(opt->b));
    if (svg && !(opt->tolerance > 0)) throw CLI::ValidationError("--tolerance", "required for .svg input (with --biarc or --lines)");
    if (opt->b.empty() && opt->op != "union")
      throw CLI::ValidationError("--op", opt->op + " needs two operands (with only A, --op union gives its region)");
  });
  return {sub, [opt] { return run_boolean(*opt); }};
}

}  // namespace arcsweep::cli
