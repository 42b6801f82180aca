// The decomposition pipeline on the bundled SVGs, and arcsweep's triangles against the GLU
// tessellator (the seed study's fastest method, the peer a user knows) on the same flattened
// input, in the same run.
//
//   bench_decompose [--repeat N] [--csv FILE] [--triangles-only] [--stages] [SVG...]
//                                                   (default: the bundled tiger and spirals)
//
// Per file: approx + arrangement + decomposition times for biarcs and for segments at tolerance
// 0.1 (per path, each path with its own fill rule); then, on the segments, arcsweep's triangles
// (triangulate(records, rule): the decomposition during the arrangement's sweep, no DCEL) against
// gluTess* with the same winding rule, both producing triangles (GLU forced to plain triangles by
// an edge-flag callback), interleaved in one loop. Times are the median of N runs (default 15). The
// triangle areas of the two are printed side by side as a check.
// --stages also prints, per file, the median time of each stage of the DCEL pipeline over all paths
// (arrangements, decompositions, triangulations: the same triangles in three steps), beside the
// one-sweep pipeline's time, to see where the time goes.
#include <GL/glu.h>

#ifndef CALLBACK
#define CALLBACK
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>

using namespace arcsweep;

namespace {

using clock_type = std::chrono::steady_clock;

double median_ms(int repeat, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = clock_type::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(clock_type::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

struct Path {
  std::vector<CurveRecord> records;
  FillRule rule;
};

std::vector<Path> flatten(const approx::Scene& scene, approx::Method m, double tol) {
  approx::ApproxOptions o;
  o.method = m;
  o.tolerance = tol;
  auto r = approx::approximate_scene(scene, o, false);
  if (!r) {
    std::cerr << "bench_decompose: " << r.error().to_string() << '\n';
    std::exit(1);
  }
  std::vector<Path> out;
  for (std::size_t i = 0; i < r->paths.size(); ++i)
    out.push_back({r->paths[i].records,
                   scene.paths[i].rule});
  return out;
}

// arcsweep: arrangement + decomposition (+ triangles) of every path.
struct Ours {
  std::size_t trapezoids = 0, triangles = 0;
  double area = 0;
};
Ours run_ours(const std::vector<Path>& paths, bool triangles) {
  Ours o;
  for (const Path& p : paths) {
    if (triangles) {  // decomposed during the arrangement's sweep, no DCEL (decompose.hpp)
      const auto t = triangulate(p.records, p.rule);
      o.triangles += t.value().triangles.size();
      o.area += total_area(t.value());
      continue;
    }
    const Arrangement a = build_arrangement(p.records).value();
    const Decomposition d = decompose(a, p.rule).value();
    o.trapezoids += d.trapezoids.size();  // (its area, rounded from the exact value, is not timed here)
  }
  return o;
}

// GLU: one polygon per path, one contour per closed run of segments.
struct GluState {
  std::vector<double> xy;  // current primitive's vertices (GL_TRIANGLES only, forced)
  std::vector<GLdouble*> combined;
  std::size_t triangles = 0;
  double area = 0;
  bool error = false;
};

void CALLBACK glu_begin(GLenum, void*) {}
void CALLBACK glu_edge(GLboolean, void*) {}
void CALLBACK glu_vertex(void* v, void* user) {
  auto* s = static_cast<GluState*>(user);
  const auto* p = static_cast<const GLdouble*>(v);
  s->xy.push_back(p[0]);
  s->xy.push_back(p[1]);
  if (s->xy.size() == 6) {
    const double* q = s->xy.data();
    s->area += 0.5 * ((q[2] - q[0]) * (q[5] - q[1]) - (q[3] - q[1]) * (q[4] - q[0]));
    ++s->triangles;
    s->xy.clear();
  }
}
void CALLBACK glu_end(void* user) { static_cast<GluState*>(user)->xy.clear(); }
void CALLBACK glu_combine(GLdouble c[3], void*[4], GLfloat[4], void** out, void* user) {
  auto* s = static_cast<GluState*>(user);
  auto* p = new GLdouble[3]{c[0], c[1], c[2]};
  s->combined.push_back(p);
  *out = p;
}
void CALLBACK glu_error(GLenum, void* user) { static_cast<GluState*>(user)->error = true; }

struct Glu {
  std::size_t triangles = 0;
  double area = 0;
  bool error = false;
};
Glu run_glu(const std::vector<Path>& paths) {
  GLUtesselator* tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(glu_begin));
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(glu_edge));
  gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(glu_vertex));
  gluTessCallback(tess, GLU_TESS_END_DATA, reinterpret_cast<_GLUfuncptr>(glu_end));
  gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(glu_combine));
  gluTessCallback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(glu_error));
  gluTessNormal(tess, 0, 0, 1);
  GluState s;
  std::vector<GLdouble> coords;
  for (const Path& p : paths) {
    coords.clear();
    coords.reserve(3 * (p.records.size() + 1));
    for (const CurveRecord& r : p.records) {
      const Segment& g = std::get<Segment>(r);
      coords.insert(coords.end(), {g.source.x, g.source.y, 0.0});
    }
    gluTessProperty(tess, GLU_TESS_WINDING_RULE,
                    p.rule == FillRule::EvenOdd ? GLU_TESS_WINDING_ODD : GLU_TESS_WINDING_NONZERO);
    gluTessBeginPolygon(tess, &s);
    bool open = false;
    for (std::size_t i = 0; i < p.records.size(); ++i) {
      const Segment& g = std::get<Segment>(p.records[i]);
      if (!open) {
        gluTessBeginContour(tess);
        open = true;
      }
      gluTessVertex(tess, &coords[3 * i], &coords[3 * i]);
      const bool last = i + 1 == p.records.size();
      if (last || !(std::get<Segment>(p.records[i + 1]).source == g.target)) {
        gluTessEndContour(tess);
        open = false;
      }
    }
    gluTessEndPolygon(tess);
  }
  gluDeleteTess(tess);
  for (GLdouble* c : s.combined) delete[] c;
  return {s.triangles, s.area, s.error};
}

// The triangles pipeline stage by stage, each over all paths (median of `repeat`).
void print_stages(const std::string& name, const std::vector<Path>& paths, int repeat) {
  std::vector<Arrangement> arrangements;
  std::vector<Decomposition> decompositions;
  const double arrange_ms = median_ms(repeat, [&] {
    arrangements.clear();
    for (const Path& p : paths) arrangements.push_back(build_arrangement(p.records).value());
  });
  const double decompose_ms = median_ms(repeat, [&] {
    decompositions.clear();
    for (std::size_t i = 0; i < paths.size(); ++i) decompositions.push_back(decompose(arrangements[i], paths[i].rule).value());
  });
  std::size_t triangles = 0;
  const double triangulate_ms = median_ms(repeat, [&] {
    triangles = 0;
    for (std::size_t i = 0; i < paths.size(); ++i) triangles += triangulate(arrangements[i], decompositions[i])->triangles.size();
  });
  std::size_t swept = 0;
  const double one_sweep_ms = median_ms(repeat, [&] {
    swept = 0;
    for (const Path& p : paths) swept += triangulate(p.records, p.rule).value().triangles.size();
  });
  std::printf("%s stages: arrangements %.2f ms, decompositions %.2f ms, triangulations %.2f ms (%zu triangles); "
              "in one sweep %.2f ms (%zu triangles)\n",
              name.c_str(), arrange_ms, decompose_ms, triangulate_ms, triangles, one_sweep_ms, swept);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 15;
  std::string csv;
  bool triangles_only = false;  // for profiling: only the triangles comparison
  bool stages = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--csv" && i + 1 < argc) {
      csv = argv[++i];
    } else if (a == "--triangles-only") {
      triangles_only = true;
    } else if (a == "--stages") {
      stages = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: bench_decompose [--repeat N] [--csv FILE] [--triangles-only] [--stages] [SVG...]\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "bench_decompose: unknown option " << a << '\n';
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty())
    for (const char* f : {"tiger.svg", "spiral-high-winding.svg", "spiral-low-winding.svg"})
      files.push_back(std::string(ARCSWEEP_SOURCE_DIR) + "/data/" + f);
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "file,paths,approx_biarc_ms,pipeline_biarc_ms,trapezoids_biarc,approx_lines_ms,pipeline_lines_ms,"
           "trapezoids_lines,triangles_ms,glu_ms,triangles,glu_triangles,area,glu_area\n";
  }
  std::printf("| file | paths | biarcs: approx + arrange + decompose | pieces | segments: approx + arrange + decompose | pieces |"
              " triangles: arcsweep | GLU | GLU / arcsweep | triangles (ours / GLU) | area (ours / GLU) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& file : files) {
    const auto scene = approx::read_svg_file(file);
    if (!scene) {
      std::cerr << "bench_decompose: " << scene.error().to_string() << '\n';
      return 1;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    const double tol = 0.1;
    Ours biarc, lines, tri;
    const int r = triangles_only ? 1 : repeat;
    double approx_b = 0, pipe_b = 0;
    if (!triangles_only) {
      approx_b = median_ms(r, [&] { flatten(scene.value(), approx::Method::Biarc, tol); });
      const auto b_paths = flatten(scene.value(), approx::Method::Biarc, tol);
      pipe_b = median_ms(r, [&] { biarc = run_ours(b_paths, false); });
    }
    const double approx_l = median_ms(r, [&] { flatten(scene.value(), approx::Method::Lines, tol); });
    const auto l_paths = flatten(scene.value(), approx::Method::Lines, tol);
    const double pipe_l = median_ms(r, [&] { lines = run_ours(l_paths, false); });
    Glu glu;
    // Interleaved so that both see the same machine state.
    double ours_ms = 0, glu_ms = 0;
    {
      std::vector<double> a, g;
      for (int i = 0; i < repeat; ++i) {
        auto t0 = clock_type::now();
        tri = run_ours(l_paths, true);
        a.push_back(std::chrono::duration<double, std::milli>(clock_type::now() - t0).count());
        t0 = clock_type::now();
        glu = run_glu(l_paths);
        g.push_back(std::chrono::duration<double, std::milli>(clock_type::now() - t0).count());
      }
      std::sort(a.begin(), a.end());
      std::sort(g.begin(), g.end());
      ours_ms = a[a.size() / 2];
      glu_ms = g[g.size() / 2];
    }
    std::printf("| %s | %zu | %.2f + %.2f ms | %zu | %.2f + %.2f ms | %zu | %.2f ms | %.2f ms | %.2fx | %zu / %zu | %.6g / %.6g%s |\n",
                name.c_str(), scene->paths.size(), approx_b, pipe_b, biarc.trapezoids, approx_l, pipe_l,
                lines.trapezoids, ours_ms, glu_ms, glu_ms / ours_ms, tri.triangles, glu.triangles, tri.area, glu.area,
                glu.error ? " (GLU reported an error)" : "");
    std::fflush(stdout);
    if (stages) print_stages(name, l_paths, repeat);
    if (out)
      out << name << ',' << scene->paths.size() << ',' << approx_b << ',' << pipe_b << ',' << biarc.trapezoids << ','
          << approx_l << ',' << pipe_l << ',' << lines.trapezoids << ',' << ours_ms << ',' << glu_ms << ','
          << tri.triangles << ',' << glu.triangles << ',' << tri.area << ',' << glu.area << '\n';
  }
  return 0;
}
