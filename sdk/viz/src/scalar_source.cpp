#include <adit/viz/scalar_source.h>

#include <adit/viz/principal_stress.h>

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace adit::viz {
namespace {

const Field* first_of_kind(const FieldSet& fields, const std::string& preferred, FieldKind kind) {
  if (const Field* f = fields.find(preferred); f && f->kind == kind) return f;
  for (const Field& f : fields.fields)
    if (f.kind == kind) return &f;
  return nullptr;
}

const char* const kTensorComponents[] = {"xx", "yy", "zz", "xy", "yz", "zx"};
const char* const kVectorComponents[] = {"x", "y", "z"};

}  // namespace

const Field* stress_field(const FieldSet& fields) {
  return first_of_kind(fields, "stress", FieldKind::SymTensor);
}

const Field* displacement_field(const FieldSet& fields) {
  return first_of_kind(fields, "displacement", FieldKind::Vector);
}

ScalarSource::ScalarSource(const Field& field, Op op, int component, std::string name)
    : values_(field.values.data()),
      stride_(static_cast<int>(field.components())),
      component_(component),
      op_(op),
      name_(std::move(name)),
      unit_(field.unit) {
  if (field.kind != FieldKind::Scalar) {
    basis_ = values_;
    basis_stride_ = stride_;
    basis_op_ = op_;
    basis_component_ = component_;
  }
}

ScalarSource ScalarSource::resolve(const FieldSet& fields, const std::string& name,
                                   std::size_t item_count, const std::string& where) {
  struct Found {
    const Field* field = nullptr;
    Op op = Op::Component;
    int component = 0;
  } found;

  auto tensor_quantity = [&](const Field* f, const std::string& q) {
    for (int c = 0; c < 6; ++c)
      if (q == kTensorComponents[c] || q == std::string("s") + kTensorComponents[c]) return Found{f, Op::Component, c};
    if (q == "sigma1") return Found{f, Op::Sigma1, 0};
    if (q == "sigma2") return Found{f, Op::Sigma2, 0};
    if (q == "sigma3") return Found{f, Op::Sigma3, 0};
    if (q == "max_shear") return Found{f, Op::MaxShear, 0};
    if (q == "mean_stress") return Found{f, Op::MeanStress, 0};
    return Found{};
  };
  auto vector_quantity = [&](const Field* f, const std::string& q) {
    for (int c = 0; c < 3; ++c)
      if (q == kVectorComponents[c] || q == std::string("u") + kVectorComponents[c]) return Found{f, Op::Component, c};
    if (q == "magnitude" || q == "displacement_magnitude") return Found{f, Op::Magnitude, 0};
    return Found{};
  };

  // The tensor or vector quantity a name derives from, ignoring stored scalars.
  auto derivable = [&](const std::string& n) {
    Found d;
    if (auto dot = n.rfind('.'); dot != std::string::npos) {
      const Field* f = fields.find(n.substr(0, dot));
      const std::string q = n.substr(dot + 1);
      if (f && f->kind == FieldKind::SymTensor) d = tensor_quantity(f, q);
      if (f && f->kind == FieldKind::Vector) d = vector_quantity(f, q);
      return d;
    }
    if (const Field* s = stress_field(fields); s && !n.empty() && (n[0] == 's' || n == "max_shear" || n == "mean_stress"))
      d = tensor_quantity(s, n);
    if (const Field* u = displacement_field(fields); u && !d.field && !n.empty() && (n[0] == 'u' || n == "displacement_magnitude"))
      d = vector_quantity(u, n);
    return d;
  };

  if (const Field* f = fields.find(name); f && f->kind == FieldKind::Scalar) {
    found = {f, Op::Component, 0};
  } else {
    found = derivable(name);
  }

  if (!found.field) {
    std::string list;
    for (const std::string& n : scalar_names(fields)) list += (list.empty() ? "" : ", ") + n;
    throw Error(where + ": no scalar named '" + name + "' (available: " +
                (list.empty() ? "none" : list) + ")");
  }
  if (found.field->size() != item_count || found.field->values.size() % found.field->components() != 0)
    throw Error(where + ": field '" + found.field->name + "' has " +
                std::to_string(found.field->size()) + " values, expected " + std::to_string(item_count));
  ScalarSource source(*found.field, found.op, found.component, name);
  if (found.field->kind == FieldKind::Scalar) {
    const Found basis = derivable(name);
    if (basis.field && basis.field->size() == item_count) {
      source.basis_ = basis.field->values.data();
      source.basis_stride_ = static_cast<int>(basis.field->components());
      source.basis_op_ = basis.op;
      source.basis_component_ = basis.component;
    }
  }
  return source;
}

double ScalarSource::of_basis(const double* components) const {
  return apply(basis_op_, basis_component_, components);
}

double ScalarSource::derived(std::size_t item) const {
  return apply(op_, component_, values_ + item * static_cast<std::size_t>(stride_));
}

double ScalarSource::apply(Op op, int component, const double* v) {
  switch (op) {
    case Op::Component: return v[component];
    case Op::Magnitude: return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    case Op::MeanStress: return (v[0] + v[1] + v[2]) / 3.0;
    default: break;
  }
  const auto s = principal_values({v[0], v[1], v[2], v[3], v[4], v[5]});
  switch (op) {
    case Op::Sigma1: return s[0];
    case Op::Sigma2: return s[1];
    case Op::Sigma3: return s[2];
    default: return 0.5 * (s[0] - s[2]);  // Op::MaxShear
  }
}

std::vector<std::string> scalar_names(const FieldSet& fields) {
  std::vector<std::string> names;
  // A stored scalar field shadows the derived quantity of the same name.
  auto push = [&](std::string n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(std::move(n));
  };
  for (const Field& f : fields.fields)
    if (f.kind == FieldKind::Scalar) names.push_back(f.name);
  if (stress_field(fields))
    for (const char* n : {"sxx", "syy", "szz", "sxy", "syz", "szx", "sigma1", "sigma2", "sigma3", "max_shear", "mean_stress"})
      push(n);
  if (displacement_field(fields))
    for (const char* n : {"ux", "uy", "uz", "displacement_magnitude"}) push(n);
  for (const Field& f : fields.fields) {
    if (f.kind == FieldKind::SymTensor)
      for (const char* q : {"xx", "yy", "zz", "xy", "yz", "zx", "sigma1", "sigma2", "sigma3", "max_shear", "mean_stress"})
        push(f.name + "." + q);
    if (f.kind == FieldKind::Vector)
      for (const char* q : {"x", "y", "z", "magnitude"}) push(f.name + "." + q);
  }
  return names;
}

}  // namespace adit::viz
