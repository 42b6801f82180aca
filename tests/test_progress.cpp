// The progress callback of the long calls (kernel/progress.hpp): stages in their documented order,
// each from exactly 0 to exactly 1 with fractions that never decrease, from the work itself, and
// the same results with and without it.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include <arcsweep/arcsweep.hpp>

#include "arrangement_families.hpp"

using namespace arcsweep;

namespace {

// Every call, in order.
struct Recorder {
  std::vector<std::pair<std::string, double>> calls;
  ProgressFn fn() {
    return [this](const char* stage, double fraction) { calls.emplace_back(stage, fraction); };
  }
  // The stages in order of appearance, after checking each one's run of calls: one run per
  // stage, starting at exactly 0, non-decreasing, ending at exactly 1 (once).
  std::vector<std::string> stages() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < calls.size();) {
      const std::string& stage = calls[i].first;
      for (const std::string& seen : out) CHECK(seen != stage);  // one run per stage
      out.push_back(stage);
      CHECK(calls[i].second == 0.0);
      std::size_t j = i + 1;
      for (; j < calls.size() && calls[j].first == stage; ++j) {
        CHECK(calls[j].second >= calls[j - 1].second);
        CHECK(calls[j].second <= 1.0);
        if (j + 1 < calls.size() && calls[j + 1].first == stage) CHECK(calls[j].second < 1.0);  // 1 only last
      }
      CHECK(calls[j - 1].second == 1.0);
      i = j;
    }
    return out;
  }
  // Calls strictly between 0 and 1 in a stage.
  std::size_t inside(const std::string& stage) const {
    std::size_t n = 0;
    for (const auto& c : calls) n += c.first == stage && c.second > 0 && c.second < 1;
    return n;
  }
  std::size_t count(const std::string& stage) const {
    std::size_t n = 0;
    for (const auto& c : calls) n += c.first == stage;
    return n;
  }
};

using Stages = std::vector<std::string>;

}  // namespace

TEST_CASE("progress: build_arrangement reports pieces, sweep, faces (and validate) from 0 to 1", "[progress]") {
  const auto records = families::short_segments(20000, 7, 1000, 10);  // ~60k events
  ArrangementOptions plain;
  plain.validate = false;
  const auto reference = build_arrangement(records, plain);
  REQUIRE(reference);

  Recorder r;
  ArrangementOptions o;
  o.validate = false;
  o.progress = r.fn();
  const auto built = build_arrangement(records, o);
  REQUIRE(built);
  CHECK(r.stages() == Stages{"pieces", "sort", "sweep", "faces"});
  // From the work: the sweep reports as it goes, and about every 1/1024 of it at most.
  CHECK(r.inside("sweep") > 100);
  CHECK(r.count("sweep") <= 1025);  // 0, at most 1023 between, 1
  CHECK(r.inside("pieces") > 100);
  CHECK(r.inside("faces") > 0);
  // The same arrangement.
  CHECK(built->number_of_vertices() == reference->number_of_vertices());
  CHECK(built->number_of_edges() == reference->number_of_edges());
  CHECK(built->number_of_faces() == reference->number_of_faces());

  Recorder v;
  o.validate = true;
  o.progress = v.fn();
  REQUIRE(build_arrangement(records, o));
  CHECK(v.stages() == Stages{"pieces", "sort", "sweep", "faces", "validate"});
}

TEST_CASE("progress: small and empty inputs still go from 0 to 1", "[progress]") {
  for (const std::vector<CurveRecord>& records :
       {std::vector<CurveRecord>{}, std::vector<CurveRecord>{Segment{{0, 0}, {1, 1}}},
        std::vector<CurveRecord>{CircleRecord{{0, 0}, 1}}}) {
    Recorder r;
    ArrangementOptions o;
    o.validate = true;
    o.progress = r.fn();
    REQUIRE(build_arrangement(records, o));
    CHECK(r.stages() == Stages{"pieces", "sort", "sweep", "faces", "validate"});
  }
}

TEST_CASE("progress: a failing build stops without 1, no callback no calls", "[progress]") {
  Recorder r;
  ArrangementOptions o;
  o.progress = r.fn();
  const std::vector<CurveRecord> bad = {Segment{{0, 0}, {std::nan(""), 1}}};
  CHECK_FALSE(build_arrangement(bad, o));  // refused at the boundary, before any stage
  CHECK(r.calls.empty());
}

TEST_CASE("progress: decompose and triangulate(records)", "[progress]") {
  const auto records = families::closed_polygons(3000, 6, 11);
  ArrangementOptions ao;
  ao.validate = false;
  const auto a = build_arrangement(records, ao);
  REQUIRE(a);
  REQUIRE(a->closed());
  const auto reference = decompose(*a, FillRule::NonZero);
  REQUIRE(reference);

  Recorder r;
  DecomposeOptions o;
  o.progress = r.fn();
  const auto d = decompose(*a, FillRule::NonZero, o);
  REQUIRE(d);
  CHECK(r.stages() == Stages{"decompose"});
  CHECK(r.inside("decompose") > 100);
  CHECK(d->trapezoids.size() == reference->trapezoids.size());

  Recorder t;
  o.progress = t.fn();
  const auto tri = triangulate(records, FillRule::NonZero, TriangleMethod::Monotone, o);
  REQUIRE(tri);
  CHECK(t.stages() == Stages{"pieces", "sort", "sweep", "triangles"});
  CHECK(t.inside("sweep") > 100);
  const auto tri_plain = triangulate(records, FillRule::NonZero);
  REQUIRE(tri_plain);
  CHECK(tri->triangles == tri_plain->triangles);
}

TEST_CASE("progress: approximate_scene and approximate_subpaths by input curve", "[progress]") {
  const auto scene = approx::read_svg_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/tiger.svg");
  REQUIRE(scene);
  approx::ApproxOptions o;
  o.tolerance = 0.5;
  const auto reference = approx::approximate_scene(*scene, o, false);
  REQUIRE(reference);

  Recorder r;
  o.progress = r.fn();
  const auto result = approx::approximate_scene(*scene, o, false);
  REQUIRE(result);
  CHECK(r.stages() == Stages{"approx"});
  CHECK(r.inside("approx") > 100);
  CHECK(result->stats.arcs == reference->stats.arcs);
  CHECK(result->stats.segments == reference->stats.segments);

  Recorder s;
  o.progress = s.fn();
  approx::ApproxStats stats;
  REQUIRE(approx::approximate_subpaths(scene->paths[0].subpaths, o, stats));
  CHECK(s.stages() == Stages{"approx"});
}

TEST_CASE("progress: ProgressMeter on its own", "[progress]") {
  Recorder r;
  const ProgressFn fn = r.fn();
  {
    ProgressMeter m(fn, "loop", 10);
    for (int i = 0; i <= 10; ++i) m.update(i);  // 10 of 10 is left to finish()
    m.finish();
    m.finish();  // once
  }
  CHECK(r.stages() == Stages{"loop"});
  CHECK(r.calls.size() == 11);  // 0, 1/10 .. 9/10, 1
  {
    const ProgressFn none;
    ProgressMeter m(none, "quiet", 10);
    CHECK_FALSE(m.active());
    m.update(5);
    m.finish();
  }
  CHECK(r.calls.size() == 11);
}
