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
//
// Next to an opening a grid sampler extrapolates values into it
// (grid_sampler.h). A quantity is extrapolated where it is linear: the
// tensor or vector it derives from (its basis), component by component,
// then derived again, so principal stresses stay ordered and a magnitude or
// shear stays positive. A stored scalar with a derivable name ("sigma1"
// beside "stress", as a solve's grid has) keeps that basis. A scalar that
// derives from nothing here (strength_factor) has no basis.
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
  // So a source can be passed where a sampler takes a value callable.
  double operator()(std::size_t item) const { return at(item); }
  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }

  // The tensor (6) or vector (3) components the value derives from, or 0.
  int basis_size() const { return basis_ ? basis_stride_ : 0; }
  double basis(std::size_t item, int c) const { return basis_[item * static_cast<std::size_t>(basis_stride_) + c]; }
  // The value of the given basis components (basis_size() of them).
  double of_basis(const double* components) const;

 private:
  enum class Op { Component, Sigma1, Sigma2, Sigma3, MaxShear, MeanStress, Magnitude };
  ScalarSource(const Field& field, Op op, int component, std::string name);
  double derived(std::size_t item) const;
  static double apply(Op op, int component, const double* v);

  const double* values_ = nullptr;
  int stride_ = 1;
  int component_ = 0;
  Op op_ = Op::Component;
  // The basis: what values_ derive from (itself for a tensor or vector).
  const double* basis_ = nullptr;
  int basis_stride_ = 0;
  Op basis_op_ = Op::Component;
  int basis_component_ = 0;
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
