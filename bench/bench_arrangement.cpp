// arcsweep's build_arrangement against CGAL's aggregated insertion (Arrangement_with_history_2,
// Arr_circle_segment_traits_2, Epeck) on the same inputs, in the same run. Each build runs in a
// forked child so that its peak memory (growth of its resident set) is its own.
//
//   bench_arrangement [--quick] [--family NAME] [--no-cgal] [--repeat N] [--csv FILE]
//   bench_arrangement [--quick] [--family NAME] --write-inputs DIR
//
// Prints one markdown table row per input: counts (which must agree), times, the ratio
// CGAL / arcsweep, peak memory of each and bytes per vertex. --no-cgal runs arcsweep's side only
// (for quick checks of a change; the ratios need both). --repeat N builds each input N times on
// each side and keeps the shortest time and the smallest peak (this machine's speed drifts). Rows
// whose two builds take under a second together are built more often, until about 3 s were spent
// on the row (at most 15 times each): a build of a few tens of milliseconds varies a lot from run
// to run here, and the best of three of it does not settle. --write-inputs DIR writes the selected inputs as .curves
// files (DIR/<family>-<size>.curves, bit-exact) and builds nothing: the same inputs for a profiler
// or for `arcsweep arrange`.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "arrangement_families.hpp"
#include "cgal_oracle.hpp"
#include "in_child.hpp"

namespace {

struct Measure {
  double seconds = 0;
  long peak_kb = 0;
  std::size_t vertices = 0, edges = 0, faces = 0;
  unsigned long long predicates = 0, exact = 0;
  bool ok = false;
};

// f in a child process (bench::in_child): its peak memory is the child's own.
Measure in_child(const std::function<Measure()>& f, const std::function<void()>& warm) {
  const bench::ChildRun<Measure> run = bench::in_child(f, warm);
  Measure m = run.value;
  m.peak_kb = run.peak_kb;
  m.ok = run.ok;
  return m;
}

Measure run_arcsweep(const std::vector<arcsweep::CurveRecord>& c) {
  arcsweep::reset_filter_stats();
  arcsweep::ArrangementOptions o;
  o.validate = false;
  const auto t0 = std::chrono::steady_clock::now();
  const arcsweep::Arrangement a = arcsweep::build_arrangement(c, o).value();
  Measure m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.vertices = a.number_of_vertices();
  m.edges = a.number_of_edges();
  m.faces = a.number_of_faces();
  const arcsweep::FilterStats s = arcsweep::filter_stats_total();
  m.predicates = s.calls;
  m.exact = s.exact;
  return m;
}

Measure run_cgal(const std::vector<arcsweep::CurveRecord>& c) {
  const cgal_oracle::Result r = cgal_oracle::arrange(c, /*areas=*/false);
  Measure m;
  m.seconds = r.build_seconds;
  m.vertices = r.vertices;
  m.edges = r.edges;
  m.faces = r.faces;
  return m;
}

// The shorter time and the smaller peak of two runs of the same build (counts are the same).
Measure best(const Measure& x, const Measure& y) {
  if (!x.ok || !y.ok) return x.ok ? x : y;
  Measure m = x.seconds <= y.seconds ? x : y;
  m.peak_kb = std::min(x.peak_kb, y.peak_kb);
  m.ok = x.vertices == y.vertices && x.edges == y.edges && x.faces == y.faces;
  return m;
}

struct Case {
  std::string family;
  std::string size;
  std::function<std::vector<arcsweep::CurveRecord>()> make;
  bool with_cgal = true;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, cgal = true;
  int repeat = 1;
  std::string only, csv, write_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--family" && i + 1 < argc) only = argv[++i];
    else if (a == "--csv" && i + 1 < argc) csv = argv[++i];
    else if (a == "--no-cgal") cgal = false;
    else if (a == "--write-inputs" && i + 1 < argc) write_dir = argv[++i];
    else if (a == "--repeat" && i + 1 < argc && std::atoi(argv[i + 1]) >= 1) repeat = std::atoi(argv[++i]);
    else {
      std::cerr << "usage: bench_arrangement [--quick] [--family NAME] [--no-cgal] [--repeat N] [--csv FILE]\n"
                   "       bench_arrangement [--quick] [--family NAME] --write-inputs DIR\n";
      return 2;
    }
  }
  using namespace families;
  std::vector<Case> cases;
  const auto add = [&](std::string fam, std::string size, std::function<std::vector<arcsweep::CurveRecord>()> f, bool cg = true) {
    if (only.empty() || only == fam) cases.push_back({std::move(fam), std::move(size), std::move(f), cg && cgal});
  };
  if (quick) {
    add("random segments", "300", [] { return random_segments(300, 1); });
    add("random arcs", "200", [] { return random_arcs(200, 1); });
    add("grid segments", "1k on 20x20", [] { return grid_segments(1000, 1, 20); });
    add("closed polygons", "1k x 6", [] { return closed_polygons(1000, 6, 1); });
  } else {
    add("random segments", "1k", [] { return random_segments(1000, 1); });
    add("random segments", "3k", [] { return random_segments(3000, 1); });
    add("random arcs", "1k", [] { return random_arcs(1000, 1); });
    add("mixed", "1k", [] { return mixed(1000, 1); });
    add("closed polygons", "10k x 6", [] { return closed_polygons(10000, 6, 1, 1000, 10); });
    add("grid segments", "10k on 20x20", [] { return grid_segments(10000, 1, 20); });
    // Short segments with k about n: box side grows as sqrt(n), lengths about 19.
    add("short segments", "10k", [] { return short_segments(10000, 1, 1000, 25); });
    add("short segments", "100k", [] { return short_segments(100000, 1, 3162.3, 25); });
    add("short segments", "1M", [] { return short_segments(1000000, 1, 10000, 25); }, false);
  }
  if (cases.empty()) {
    std::cerr << "bench_arrangement: no family named '" << only << "'\n";
    return 2;
  }
  if (!write_dir.empty()) {
    for (const Case& c : cases) {
      std::string name = c.family + "-" + c.size;
      for (char& ch : name)
        if (ch == ' ') ch = '-';
      const std::string path = write_dir + "/" + name + ".curves";
      std::ofstream out(path);
      arcsweep::write_curves(out, c.make());
      out.close();
      if (!out) {
        std::cerr << "bench_arrangement: cannot write " << path << "\n";
        return 1;
      }
      std::cout << path << "\n";
    }
    return 0;
  }
  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    csv_out << "family,size,curves,vertices,edges,faces,arcsweep_s,arcsweep_kb,cgal_s,cgal_kb,counts_agree,predicates,exact\n";
  }
  std::printf("| family | size | V | E | F | arcsweep s | CGAL s | CGAL/arcsweep | arcsweep MB | CGAL MB | B/vertex (ours, CGAL) | counts | exact stage |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  // The small build each child runs before it measures (see in_child).
  const std::vector<arcsweep::CurveRecord> small = random_segments(20, 7);
  const auto warm_arcsweep = [&] { (void)run_arcsweep(small); };
  const auto warm_cgal = [&] { (void)run_cgal(small); };
  for (const Case& c : cases) {
    const std::vector<arcsweep::CurveRecord> input = c.make();
    // The best of `repeat` runs (more for short rows), the two sides in the order AB BA AB ...:
    // each side gets runs right after the other side's and right after its own. (A build right
    // after a large one is slower here: the virtual machine hands freed memory back to its host,
    // and touching it again is a fault on the host too. In the order AB AB ... every run of the
    // side with the smaller peak came right after the other's, and CGAL's peak is many times
    // ours, so ours was timed slow.)
    Measure a, g;
    int runs = repeat;
    for (int r = 0; r < runs; ++r) {
      const auto run_a = [&] {
        const Measure ar = in_child([&] { return run_arcsweep(input); }, warm_arcsweep);
        a = r == 0 ? ar : best(a, ar);
        return ar;
      };
      const auto run_g = [&] {
        const Measure gr = in_child([&] { return run_cgal(input); }, warm_cgal);
        g = r == 0 ? gr : best(g, gr);
      };
      Measure ar;
      if (c.with_cgal && r % 2 == 1) {
        run_g();
        ar = run_a();
      } else {
        ar = run_a();
        if (c.with_cgal) run_g();
      }
      if (r == 0) {  // short rows: more runs (see the top of this file)
        const double row_s = ar.seconds + (c.with_cgal ? g.seconds : 0.0);
        if (row_s > 0 && row_s < 1.0) runs = std::max(runs, std::min(15, static_cast<int>(3.0 / row_s)));
      }
    }
    const bool agree = g.ok && a.vertices == g.vertices && a.edges == g.edges && a.faces == g.faces;
    const double v = static_cast<double>(a.vertices);
    std::printf("| %s | %s | %zu | %zu | %zu | %.3f | %s | %s | %.1f | %s | %.0f, %s | %s | %.2f%% |\n", c.family.c_str(), c.size.c_str(),
                a.vertices, a.edges, a.faces, a.seconds, g.ok ? std::to_string(g.seconds).substr(0, 6).c_str() : "-",
                g.ok ? (std::to_string(g.seconds / a.seconds).substr(0, 5) + "x").c_str() : "-", a.peak_kb / 1024.0,
                g.ok ? std::to_string(g.peak_kb / 1024).c_str() : "-", a.peak_kb * 1024.0 / v,
                g.ok ? std::to_string(static_cast<long>(g.peak_kb * 1024.0 / v)).c_str() : "-",
                !g.ok ? "(no CGAL)" : (agree ? "agree" : "DIFFER"), a.predicates ? 100.0 * a.exact / a.predicates : 0.0);
    std::fflush(stdout);
    if (csv_out)
      csv_out << c.family << ',' << c.size << ',' << input.size() << ',' << a.vertices << ',' << a.edges << ',' << a.faces << ','
              << a.seconds << ',' << a.peak_kb << ',' << (g.ok ? g.seconds : -1) << ',' << (g.ok ? g.peak_kb : -1) << ','
              << (agree ? 1 : 0) << ',' << a.predicates << ',' << a.exact << '\n';
  }
  return 0;
}
