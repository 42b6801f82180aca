// The public surface's shared pieces: Result and the one FillRule.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <limits>
#include <stdexcept>
#include <variant>
#include <vector>

#include <arcsweep/arcsweep.hpp>

using namespace arcsweep;

TEST_CASE("Result: value, *, ->, value_or and the error", "[api]") {
  Result<std::string> good(std::string("abc"));
  REQUIRE(good.ok());
  CHECK(*good == "abc");
  CHECK(good->size() == 3);
  CHECK(good.value_or("zzz") == "abc");
  Result<std::string> bad(Error{Error::Kind::Value, "no", "f.txt", 3});
  CHECK_FALSE(bad.ok());
  CHECK(bad.value_or("zzz") == "zzz");
  CHECK(bad.error().to_string() == "f.txt:3: no");
  CHECK_THROWS_AS(*bad, BadResultAccess);
  try {
    (void)bad.value();
  } catch (const BadResultAccess& x) {
    CHECK(std::string(x.what()) == "f.txt:3: no");  // the error travels with the exception
    CHECK(x.error().kind == Error::Kind::Value);
  }
  const Result<int> number(7);
  CHECK(*number + number.value_or(0) == 14);
}

TEST_CASE("one FillRule: the SVG reader's rule is the arrangement's and the decomposition's", "[api]") {
  static_assert(std::is_same_v<approx::FillRule, FillRule>);
  const auto scene = approx::read_svg(
      R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><path fill-rule="evenodd" d="M0 0 H10 V10 H0 Z M2 2 H8 V8 H2 Z"/>
         <path d="M0 0 H1 V1 Z"/></svg>)",
      "t.svg");
  REQUIRE(scene.ok());
  REQUIRE(scene->paths.size() == 2);
  CHECK(scene->paths[0].rule == FillRule::EvenOdd);
  CHECK(scene->paths[1].rule == FillRule::NonZero);
  CHECK(std::string(to_string(scene->paths[0].rule)) == "evenodd");
  CHECK(std::string(approx::fill_rule_name(FillRule::Positive)) == "positive");
  // The outer square and the inner one run the same way: even-odd leaves the inner one empty.
  approx::ApproxOptions o;
  o.method = approx::Method::Lines;
  o.tolerance = 0.01;
  const auto approximated = approx::approximate_scene(*scene, o, false);
  REQUIRE(approximated.ok());
  const Arrangement a = build_arrangement(approximated->paths[0].records).value();
  CHECK(a.filled_area(scene->paths[0].rule).value_or(-1) == Approx(100 - 36));
  CHECK(a.filled_area(FillRule::NonZero).value_or(-1) == Approx(100));
}

TEST_CASE("records built in memory are checked at the boundary: NaN, infinities, negative radii", "[api]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<CurveRecord> square = {Segment{{0, 0}, {1, 0}}, Segment{{1, 0}, {1, 1}}, Segment{{1, 1}, {0, 1}},
                                           Segment{{0, 1}, {0, 0}}};
  CHECK_FALSE(check_records(square).has_value());
  struct Case {
    CurveRecord bad;
    const char* message;
  };
  const Case cases[] = {
      {Segment{{nan, 0}, {1, 0}}, "record 4: segment x0 is NaN; coordinates must be finite"},
      {Segment{{0, 0}, {1, -inf}}, "record 4: segment y1 is -infinity; coordinates must be finite"},
      {ArcRecord{{0, 0}, {0.5, inf}, {1, 0}}, "record 4: arc ym is infinity; coordinates must be finite"},
      {CircleRecord{{0, 0}, -1}, "record 4: negative circle radius -1.000000"},
      {CircleRecord{{0, 0}, nan}, "record 4: circle r is NaN; coordinates must be finite"},
      {CircleRecord{{inf, 0}, 1}, "record 4: circle cx is infinity; coordinates must be finite"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    std::vector<CurveRecord> records = square;
    records.push_back(c.bad);
    const auto e = check_records(records);
    REQUIRE(e.has_value());
    CHECK(e->message == c.message);
    const auto a = build_arrangement(records);
    REQUIRE_FALSE(a.ok());
    CHECK(a.error().kind != Error::Kind::Internal);  // the input's fault, said as such
    CHECK(a.error().message == c.message);
    const auto t = triangulate(records, FillRule::NonZero);
    REQUIRE_FALSE(t.ok());
    CHECK(t.error().message == c.message);
  }
}

TEST_CASE("random records with NaN, infinities, huge and subnormal values never crash the boundary", "[api]") {
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300, -1e300, 4.9e-324, -4.9e-324, 0.0, 1.0, -2.5};
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  int rejected = 0, accepted = 0;
  for (int round = 0; round < 400; ++round) {
    std::vector<CurveRecord> records;
    const int n = 1 + int(next() % 4);
    for (int k = 0; k < n; ++k) {
      const auto v = [&] { return specials[next() % 10]; };
      switch (next() % 3) {
        case 0: records.push_back(Segment{{v(), v()}, {v(), v()}}); break;
        case 1: records.push_back(ArcRecord{{v(), v()}, {v(), v()}, {v(), v()}}); break;
        default: records.push_back(CircleRecord{{v(), v()}, v()}); break;
      }
    }
    const bool finite_ok = !check_records(records).has_value();
    const auto a = build_arrangement(records);
    CHECK(a.ok() == finite_ok);
    if (!a.ok()) {
      CHECK(a.error().kind != Error::Kind::Internal);
      ++rejected;
      continue;
    }
    ++accepted;
    // Areas of accepted input are numbers: finite, or an overflow (never NaN).
    for (std::uint32_t f = 0; f < a->number_of_faces(); ++f) CHECK_FALSE(std::isnan(a->face_area(FaceId(f))));
    for (const FillRule r : {FillRule::EvenOdd, FillRule::NonZero})
      if (const auto area = a->filled_area(r)) CHECK_FALSE(std::isnan(*area));
  }
  CHECK(rejected > 100);
  CHECK(accepted > 10);
}
