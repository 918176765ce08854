#include <adit/viz/scalar_source.h>

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace adit;

namespace {

FieldSet sample_fields() {
  FieldSet f;
  // Two points: a rotated tensor with principal values 30, 20, 10 and a
  // diagonal one; displacement (3, 4, 0) and (0, 0, -1).
  const double c = std::cos(0.3), s = std::sin(0.3);
  // R diag(30, 20) R^T in the xy plane, 10 along z.
  const double xx = 30 * c * c + 20 * s * s, yy = 30 * s * s + 20 * c * c, xy = 10 * c * s;
  f.set({"stress", FieldKind::SymTensor, "MPa", {xx, yy, 10, xy, 0, 0, 1, 2, 3, 0, 0, 0}});
  f.set({"displacement", FieldKind::Vector, "m", {3, 4, 0, 0, 0, -1}});
  f.set({"strength_factor", FieldKind::Scalar, "", {1.5, 0.8}});
  f.set({"other", FieldKind::SymTensor, "kPa", {6, 5, 4, 0, 0, 0, 1, 1, 1, 0, 0, 0}});
  return f;
}

double at(const FieldSet& f, const std::string& name, std::size_t item) {
  return viz::ScalarSource::resolve(f, name, 2, "test").at(item);
}

}  // namespace

TEST_CASE("every derived scalar of the brief", "[scalars]") {
  const FieldSet f = sample_fields();
  CHECK(at(f, "sigma1", 0) == Approx(30));
  CHECK(at(f, "sigma2", 0) == Approx(20));
  CHECK(at(f, "sigma3", 0) == Approx(10));
  CHECK(at(f, "max_shear", 0) == Approx(10));
  CHECK(at(f, "mean_stress", 0) == Approx(20));
  CHECK(at(f, "szz", 0) == 10);
  CHECK(at(f, "sxx", 1) == 1);
  CHECK(at(f, "syy", 1) == 2);
  CHECK(at(f, "sxy", 0) == Approx(10 * std::cos(0.3) * std::sin(0.3)));
  CHECK(at(f, "syz", 0) == 0);
  CHECK(at(f, "szx", 0) == 0);
  CHECK(at(f, "ux", 0) == 3);
  CHECK(at(f, "uy", 0) == 4);
  CHECK(at(f, "uz", 1) == -1);
  CHECK(at(f, "displacement_magnitude", 0) == Approx(5));
  CHECK(at(f, "displacement.magnitude", 1) == Approx(1));
  CHECK(at(f, "strength_factor", 1) == 0.8);
  // Qualified names pick another tensor field.
  CHECK(at(f, "other.sigma1", 0) == Approx(6));
  CHECK(at(f, "other.xx", 0) == 6);
  CHECK(viz::ScalarSource::resolve(f, "other.sigma3", 2, "test").unit() == "kPa");
  CHECK(viz::ScalarSource::resolve(f, "sigma3", 2, "test").unit() == "MPa");
}

TEST_CASE("unknown names and wrong sizes are adit::Errors listing what exists", "[scalars]") {
  const FieldSet f = sample_fields();
  CHECK_THROWS_WITH(viz::ScalarSource::resolve(f, "sigma4", 2, "grid 'g'"),
                    Catch::Contains("grid 'g'") && Catch::Contains("sigma4") && Catch::Contains("max_shear"));
  CHECK_THROWS_WITH(viz::ScalarSource::resolve(f, "sigma1", 3, "grid 'g'"), Catch::Contains("expected 3"));
  CHECK_THROWS_AS(viz::ScalarSource::resolve(FieldSet{}, "sigma1", 0, "empty"), Error);
  const auto names = viz::scalar_names(f);
  for (const char* n : {"sigma1", "ux", "strength_factor", "other.max_shear", "displacement.y"})
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
}
