// ParameterReader against hand-written descriptions: defaults, ranges,
// choices, unknown names and misreads, with messages naming the component
// and the parameter.
#include <adit/parameter_reading.h>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace adit;

namespace {

std::vector<ParamDesc> described() {
  return {real_param("size", 2.0, "m", "Edge length.", 0.5, 10.0),
          integer_param("passes", 5, 0, 100, "Smoothing passes."),
          boolean_param("reverse", false, "Flip the triangles."),
          choice_param("method", "auto", {"auto", "lu", "gmres"}, "Linear solver."),
          text_param("min", "", "Lower end of the range; empty: automatic.")};
}

ParamValues values(std::initializer_list<std::pair<const char*, ParamValue>> list) {
  ParamValues v;
  for (const auto& [name, value] : list) v.set(name, value);
  return v;
}

class Example final : public Component {
 public:
  std::string id() const override { return "example-mesher"; }
  std::string name() const override { return "Example mesher"; }
  std::vector<ParamDesc> parameters() const override { return described(); }
};

}  // namespace

TEST_CASE("a value not given reads as its described default, a given one as given") {
  const ParameterReader defaults("Example", described(), {});
  CHECK(defaults.real("size") == 2.0);
  CHECK(defaults.integer("passes") == 5);
  CHECK_FALSE(defaults.boolean("reverse"));
  CHECK(defaults.choice("method") == "auto");
  CHECK_FALSE(defaults.optional_real("min").has_value());

  const ParameterReader given("Example", described(),
                              values({{"size", 4.5}, {"passes", 0LL}, {"reverse", true},
                                      {"method", std::string("gmres")}, {"min", std::string(" -12.5 ")}}));
  CHECK(given.real("size") == 4.5);
  CHECK(given.integer("passes") == 0);
  CHECK(given.boolean("reverse"));
  CHECK(given.choice("method") == "gmres");
  CHECK(given.optional_real("min") == -12.5);
  // An integer for a real and an integral real for an integer are the same number.
  CHECK(ParameterReader("Example", described(), values({{"size", 3LL}})).real("size") == 3.0);
  CHECK(ParameterReader("Example", described(), values({{"passes", 7.0}})).integer("passes") == 7);
}

TEST_CASE("values outside their range, choices not offered and unknown names are refused on construction") {
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"size", 0.1}})),
                    "Example: parameter 'size' = 0.1 m is outside its range [0.5, 10] m");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"passes", 101LL}})),
                    "Example: parameter 'passes' = 101 is outside its range [0, 100]");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"passes", 2.5}})),
                    "Example: parameter 'passes' is not an integer");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"method", std::string("cholesky")}})),
                    "Example: parameter 'method' = 'cholesky' is not one of its choices (auto, lu, gmres)");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"sise", 3.0}})),
                    "Example: unknown parameter 'sise'; known: size, passes, reverse, method, min");
  CHECK_THROWS_WITH(ParameterReader("Example", {}, values({{"size", 3.0}})),
                    "Example: unknown parameter 'size'; it takes no parameters");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"reverse", std::string("yes")}})),
                    "Example: parameter 'reverse' is not true or false");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"size", std::string("big")}})),
                    "Example: parameter 'size' is not a number");
  // NaN is outside every range.
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"size", std::nan("")}})),
                    Catch::Contains("parameter 'size' = nan"));
  // check_parameters is the same check for hosts, without reading.
  CHECK_NOTHROW(check_parameters("Example", described(), values({{"size", 10.0}})));
  CHECK_THROWS_WITH(check_parameters("Example", described(), values({{"size", 10.5}})),
                    Catch::Contains("outside its range"));
}

TEST_CASE("reading a parameter the component does not describe, or as another type, is a plugin bug named as such") {
  const ParameterReader p("Example", described(), {});
  CHECK_THROWS_WITH(p.real("tolerance"), "Example: reads parameter 'tolerance', which it does not describe");
  CHECK_THROWS_WITH(p.text("method"), "Example: reads parameter 'method' as text, which its description does not say");
  CHECK_THROWS_WITH(p.integer("size"), Catch::Contains("reads parameter 'size' as an integer"));
  CHECK_THROWS_WITH(p.optional_real("size"), Catch::Contains("as an optional number"));
  // A description whose default breaks its own range is caught when read.
  const ParameterReader broken("Example", {real_param("size", 0.0, "m", "Edge length.", 0.5, 10.0)}, {});
  CHECK_THROWS_WITH(broken.real("size"), Catch::Contains("parameter 'size' = 0 m is outside its range"));
}

TEST_CASE("an optional number is one number or nothing") {
  CHECK(ParameterReader("Example", described(), values({{"min", 3.0}})).optional_real("min") == 3.0);
  CHECK_FALSE(ParameterReader("Example", described(), values({{"min", std::string("  ")}})).optional_real("min"));
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"min", std::string("1, 2")}})).optional_real("min"),
                    "Example: parameter 'min' = '1, 2' is not one number or empty");
  CHECK_THROWS_WITH(ParameterReader("Example", described(), values({{"min", std::string("inf")}})).optional_real("min"),
                    Catch::Contains("is not one number or empty"));
}

TEST_CASE("a reader made from a component reads its own descriptions and names it by id") {
  const Example mesher;
  CHECK(ParameterReader(mesher, {}).real("size") == 2.0);
  CHECK_THROWS_WITH(ParameterReader(mesher, values({{"size", 20.0}})),
                    "example-mesher: parameter 'size' = 20 m is outside its range [0.5, 10] m");
}
