// The thread rule of docs/library.md: a const Arrangement (and what it hands out: points, curves,
// circles, areas, regions, decompositions) may be read from many threads at once, and copies of
// its points may outlive it and die on any thread. Each test starts its threads together (a spin
// barrier), so that they reach the same lazy values at the same time; scripts/test.sh also runs
// these under ThreadSanitizer.
#include <catch2/catch.hpp>

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/arrangement/region.hpp>
#include <arcsweep/kernel/constructions.hpp>

#include "arrangement_families.hpp"

using namespace arcsweep;

namespace {

constexpr int kThreads = 4;

// Inputs whose reading needs the lazy state: three-point arcs (circles whose exact centre is
// computed on first use), crossings of segments and arcs (points whose exact coordinates are
// dropped after the sweep and computed again on request), and a grid (degenerate: shared ends,
// overlaps).
std::vector<CurveRecord> input() {
  std::vector<CurveRecord> c = families::closed_arc_paths(30, 6, 7, 300, 60);
  for (const CurveRecord& r : families::closed_polygons(20, 5, 8, 300, 60)) c.push_back(r);
  for (const CurveRecord& r : families::grid_segments(60, 9, 10)) c.push_back(r);
  return c;
}

// Everything a reader can ask for, as text: exact vertices, exact circles of the arcs, face areas
// and windings, the filled region, the decomposition. Reading it computes every lazy value.
std::string read_all(const Arrangement& a) {
  std::string out;
  for (std::uint32_t v = 0; v < a.number_of_vertices(); ++v) {
    const RootPoint p = a.vertex(VertexId(v)).point;  // a copy: a count taken and dropped
    out += p.to_string();
    out += ';';
  }
  for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
    const XCurve c = a.curve(EdgeId(e));
    if (c.is_arc()) out += c.circle().cx().get_str() + ' ' + c.circle().cy().get_str() + ' ' + c.circle().r2().get_str();
    out += c.left().to_string() + c.right().to_string() + ';';
  }
  for (std::uint32_t f = 0; f < a.number_of_faces(); ++f)
    out += std::to_string(a.face_area(FaceId(f))) + ' ' + std::to_string(a.face(FaceId(f)).winding) + ';';
  const auto region = region_boundary(a, FillRule::NonZero);
  out += region.ok() ? region_svg_path(*region) : region.error().message;
  const auto d = decompose(a, FillRule::EvenOdd);
  out += d.ok() ? std::to_string(d->trapezoids.size()) + ' ' + std::to_string(total_area(a, *d)) : d.error().message;
  return out;
}

void start_together(std::atomic<int>& waiting) {
  waiting.fetch_sub(1);
  while (waiting.load() > 0) std::this_thread::yield();
}

}  // namespace

TEST_CASE("threads: many readers of one const Arrangement see what one reader sees", "[threads]") {
  const std::vector<CurveRecord> c = input();
  const std::string alone = read_all(build_arrangement(c).value());  // its own arrangement, read by one thread
  REQUIRE(alone.size() > 1000);
  for (int round = 0; round < 3; ++round) {
    const Arrangement shared = build_arrangement(c).value();  // fresh: nothing lazy computed yet
    std::vector<std::string> seen(kThreads);
    std::atomic<int> waiting{kThreads};
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k)
      threads.emplace_back([&, k] {
        start_together(waiting);
        seen[static_cast<std::size_t>(k)] = read_all(shared);
      });
    for (std::thread& t : threads) t.join();
    for (const std::string& s : seen) CHECK(s == alone);
  }
}

TEST_CASE("threads: copies of an arrangement's points and curves outlive it and die on other threads", "[threads]") {
  const std::vector<CurveRecord> c = input();
  auto a = std::make_unique<Arrangement>(build_arrangement(c).value());
  std::vector<std::vector<RootPoint>> points(kThreads);
  std::vector<std::vector<XCurve>> curves(kThreads);
  std::vector<std::string> before(kThreads), after(kThreads);
  std::atomic<int> waiting{kThreads};
  std::atomic<int> copied{kThreads};
  std::atomic<bool> gone{false};
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] {
      const auto i = static_cast<std::size_t>(k);
      start_together(waiting);
      for (std::uint32_t v = 0; v < a->number_of_vertices(); ++v) points[i].push_back(a->vertex(VertexId(v)).point);
      for (std::uint32_t e = 0; e < a->number_of_edges(); ++e) curves[i].push_back(a->curve(EdgeId(e)));
      for (std::size_t j = 0; j < points[i].size(); j += 7) before[i] += points[i][j].to_string();
      copied.fetch_sub(1);
      while (!gone.load()) std::this_thread::yield();
      // The arrangement is gone; the copies still hold their exact parts.
      for (std::size_t j = 0; j < points[i].size(); j += 7) after[i] += points[i][j].to_string();
      points[i].clear();  // the last references die here, on four threads at once
      curves[i].clear();
    });
  while (copied.load() > 0) std::this_thread::yield();
  a.reset();
  gone.store(true);
  for (std::thread& t : threads) t.join();
  for (int k = 0; k < kThreads; ++k) {
    CHECK(!before[static_cast<std::size_t>(k)].empty());
    CHECK(after[static_cast<std::size_t>(k)] == before[static_cast<std::size_t>(k)]);
    CHECK(before[static_cast<std::size_t>(k)] == before[0]);
  }
}

TEST_CASE("threads: a shared point of one's own may be copied on other threads", "[threads]") {
  // A point made by the caller (not by an arrangement) is counted without atomics until share().
  const XIntersection x = intersect(XCurve::whole_segment(Point{0, 0}, Point{3, 1}, true), XCurve::whole_segment(Point{0, 1}, Point{2, 0}, true));
  REQUIRE(x.points.size() == 1);
  const RootPoint p = x.points[0].point;
  REQUIRE(!p.is_double());
  p.share();
  std::atomic<int> waiting{kThreads};
  std::vector<std::thread> threads;
  std::vector<std::string> seen(kThreads);
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] {
      start_together(waiting);
      std::vector<RootPoint> copies(1000, p);
      seen[static_cast<std::size_t>(k)] = copies.back().to_string();
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& s : seen) CHECK(s == p.to_string());
}
