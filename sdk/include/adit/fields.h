// Named result arrays attached to surfaces, grids and point sets.
#pragma once

#include <cstddef>
#include <utility>
#include <string>
#include <vector>

namespace adit {

// Symmetric tensors are stored as 6 components in the order
// xx, yy, zz, xy, yz, zx. Stresses in SDK data are compression positive.
enum class FieldKind { Scalar = 1, Vector = 3, SymTensor = 6 };

//   values  #items * components, item-major
struct Field {
  std::string name;
  FieldKind kind = FieldKind::Scalar;
  std::string unit;
  std::vector<double> values;

  std::size_t components() const { return static_cast<std::size_t>(kind); }
  std::size_t size() const { return values.size() / components(); }
};

struct FieldSet {
  std::vector<Field> fields;

  const Field* find(const std::string& name) const {
    for (const Field& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
  Field* find(const std::string& name) {
    for (Field& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
  // Adds or replaces the field of that name.
  Field& set(Field field) {
    if (Field* existing = find(field.name)) return *existing = std::move(field);
    fields.push_back(std::move(field));
    return fields.back();
  }
};

}  // namespace adit
