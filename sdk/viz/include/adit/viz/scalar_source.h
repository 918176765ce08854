// Any scalar a display can show, read item by item from a FieldSet without
// copying it: a scalar field by name, a tensor or vector component, principal
// stresses (sigma1 >= sigma2 >= sigma3, compression positive), maximum shear
// (sigma1 - sigma3) / 2, mean stress, displacement components and magnitude.
//
// Names: "sxx" "syy" "szz" "sxy" "syz" "szx" "sigma1" "sigma2" "sigma3"
// "max_shear" "mean_stress" read the tensor field "stress" (else the first
// tensor field); "ux" "uy" "uz" "displacement_magnitude" read the vector
// field "displacement" (else the first vector field). Qualified forms pick
// the field: "<tensor>.sigma1", "<tensor>.xx", "<vector>.x", "<vector>.magnitude".
// Any other name is a scalar field of that name (e.g. "strength_factor").
#pragma once

#include <adit/fields.h>

#include <cstddef>
#include <string>
#include <vector>

namespace adit::viz {

class ScalarSource {
 public:
  // Throws adit::Error naming `where` and listing the available names when
  // `name` matches nothing or the field does not hold `item_count` items.
  static ScalarSource resolve(const FieldSet& fields, const std::string& name,
                              std::size_t item_count, const std::string& where);

  double at(std::size_t item) const {
    // Inline for stored values: a cutting plane reads eight per vertex.
    if (op_ == Op::Component) return values_[item * static_cast<std::size_t>(stride_) + component_];
    return derived(item);
  }
  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }

 private:
  enum class Op { Component, Sigma1, Sigma2, Sigma3, MaxShear, MeanStress, Magnitude };
  ScalarSource(const Field& field, Op op, int component, std::string name);
  double derived(std::size_t item) const;

  const double* values_ = nullptr;
  int stride_ = 1;
  int component_ = 0;
  Op op_ = Op::Component;
  std::string name_, unit_;
};

// Every name resolve() accepts for these fields, for messages and menus.
std::vector<std::string> scalar_names(const FieldSet& fields);

// The tensor field the stress names refer to ("stress", else the first
// tensor field), or nullptr.
const Field* stress_field(const FieldSet& fields);
// The vector field the displacement names refer to, or nullptr.
const Field* displacement_field(const FieldSet& fields);

}  // namespace adit::viz
