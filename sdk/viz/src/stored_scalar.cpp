#include <adit/viz/stored_scalar.h>

#include <adit/viz/scalar_source.h>

#include <adit/error.h>

#include <vector>

namespace adit::viz {

bool store_derived_scalar(FieldSet& fields, const std::string& name, std::size_t item_count) {
  if (name.empty() || fields.find(name)) return false;
  std::vector<double> values;
  std::string unit;
  try {
    const ScalarSource source = ScalarSource::resolve(fields, name, item_count, "stored scalar");
    values.resize(item_count);
    for (std::size_t n = 0; n < item_count; ++n) values[n] = source.at(n);
    unit = source.unit();
  } catch (const Error&) {
    return false;
  }
  // Added only now: set() may move the fields the source was reading.
  fields.set(Field{name, FieldKind::Scalar, unit, std::move(values)});
  return true;
}

}  // namespace adit::viz
