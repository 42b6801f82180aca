// The public surface's shared pieces: Result and the one FillRule.
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <variant>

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
  CHECK_THROWS_AS(*bad, std::bad_variant_access);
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
  const Arrangement a = build_arrangement(approximated->paths[0].records);
  CHECK(a.filled_area(scene->paths[0].rule).value_or(-1) == Approx(100 - 36));
  CHECK(a.filled_area(FillRule::NonZero).value_or(-1) == Approx(100));
}
