#include "core/model/json_reader.h"

#include "core/model/param_json.h"

#include <cmath>
#include <cstdio>

namespace adit::core {

std::string key_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

ObjectReader::ObjectReader(const ModelJson& value, std::string path,
                           ModelDiagnostics& diagnostics)
    : path_(std::move(path)), diagnostics_(diagnostics) {
  if (value.is_object())
    object_ = &value;
  else
    diagnostics_.errors.push_back((path_.empty() ? std::string("model") : path_) +
                                  ": must be an object {...}");
}

ObjectReader::~ObjectReader() {
  if (!object_) return;
  for (auto it = object_->begin(); it != object_->end(); ++it)
    if (!known_.count(it.key()))
      diagnostics_.warnings.push_back(key_path(path_, it.key()) + ": unknown key (ignored)");
}

bool ObjectReader::has(const std::string& key) const {
  return object_ && object_->contains(key);
}

const ModelJson* ObjectReader::get(const std::string& key, bool required) {
  if (!object_) return nullptr;
  known_.insert(key);
  auto it = object_->find(key);
  if (it == object_->end()) {
    if (required) error(key, "missing");
    return nullptr;
  }
  return &*it;
}

void ObjectReader::error(const std::string& key, const std::string& message) {
  diagnostics_.errors.push_back(key_path(path_, key) + ": " + message);
}

std::optional<double> ObjectReader::number(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return std::nullopt;
  if (!v->is_number()) {
    error(key, "must be a number");
    return std::nullopt;
  }
  double d = v->get<double>();
  if (!std::isfinite(d)) {
    error(key, "must be a finite number");
    return std::nullopt;
  }
  if (std::abs(d) > kLargestModelNumber) {
    error(key, "must be within +-1e9 (no model number is larger)");
    return std::nullopt;
  }
  return d;
}

std::optional<double> ObjectReader::number_in(const std::string& key, bool required, double min,
                                              double max, const std::string& unit) {
  const std::optional<double> d = number(key, required);
  if (!d) return std::nullopt;
  if (*d < min || *d > max) {
    char range[96];
    std::snprintf(range, sizeof range, "must be in [%g, %g]", min, max);
    error(key, range + (unit.empty() ? std::string() : " " + unit));
    return std::nullopt;
  }
  return d;
}

std::optional<long long> ObjectReader::integer(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return std::nullopt;
  if (v->is_number_integer() && !(v->is_number_unsigned() &&
                                  v->get<unsigned long long>() > 9223372036854775807ull))
    return v->get<long long>();
  if (v->is_number_float()) {
    double d = v->get<double>();
    if (std::isfinite(d) && std::floor(d) == d && std::abs(d) < 9e15)
      return static_cast<long long>(d);
  }
  error(key, "must be a whole number");
  return std::nullopt;
}

std::optional<bool> ObjectReader::boolean(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    error(key, "must be true or false");
    return std::nullopt;
  }
  return v->get<bool>();
}

std::optional<std::string> ObjectReader::text(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    error(key, "must be a string \"...\"");
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::optional<Vec3> ObjectReader::vec3(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 3) {
    error(key, "must be a list of three numbers [x, y, z]");
    return std::nullopt;
  }
  double c[3];
  for (int i = 0; i < 3; ++i) {
    const ModelJson& e = (*v)[static_cast<std::size_t>(i)];
    if (!e.is_number() || !std::isfinite(e.get<double>()) ||
        std::abs(e.get<double>()) > kLargestModelNumber) {
      error(key, "must be a list of three finite numbers [x, y, z], each within +-1e9");
      return std::nullopt;
    }
    c[i] = e.get<double>();
  }
  return Vec3{c[0], c[1], c[2]};
}

std::optional<ParamValues> ObjectReader::params(const std::string& key) {
  const ModelJson* v = get(key, false);
  if (!v) return ParamValues{};
  if (!v->is_object()) {
    error(key, "must be an object {\"name\": value, ...}");
    return std::nullopt;
  }
  ParamValues out;
  bool good = true;
  for (auto it = v->begin(); it != v->end(); ++it) {
    std::optional<ParamValue> value = param_from_json(it.value());
    if (!value) {
      diagnostics_.errors.push_back(key_path(key_path(path_, key), it.key()) +
                                    ": must be a number, true/false or a string");
      good = false;
      continue;
    }
    out.set(it.key(), *value);
  }
  if (!good) return std::nullopt;
  return out;
}

const ModelJson* ObjectReader::list(const std::string& key, bool required) {
  const ModelJson* v = get(key, required);
  if (!v) return nullptr;
  if (!v->is_array()) {
    error(key, "must be a list [...]");
    return nullptr;
  }
  return v;
}

std::optional<Polyline> read_polyline(const ModelJson& value, const std::string& path,
                                      ModelDiagnostics& diagnostics) {
  ObjectReader r(value, path, diagnostics);
  if (!r.ok()) return std::nullopt;
  Polyline line;
  const std::size_t errors_before = diagnostics.errors.size();
  line.name = r.text("name", false).value_or("");
  line.layer = r.text("layer", false).value_or("");
  line.closed = r.boolean("closed", false).value_or(false);
  if (const ModelJson* points = r.list("points", true)) {
    for (std::size_t i = 0; i < points->size(); ++i) {
      const ModelJson& p = (*points)[i];
      bool good = p.is_array() && p.size() == 3;
      for (std::size_t c = 0; good && c < 3; ++c)
        good = p[c].is_number() && std::isfinite(p[c].get<double>()) &&
               std::abs(p[c].get<double>()) <= kLargestModelNumber;
      if (!good) {
        diagnostics.errors.push_back(index_path(key_path(path, "points"), i) +
                                     ": must be [x, y, z] with finite numbers, each within +-1e9");
        continue;
      }
      line.points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
    }
    const std::size_t needed = line.closed ? 3 : 2;
    if (diagnostics.errors.size() == errors_before && line.points.size() < needed)
      r.error("points", "a " + std::string(line.closed ? "closed" : "open") +
                            " polyline needs at least " + std::to_string(needed) + " points");
  }
  if (diagnostics.errors.size() != errors_before) return std::nullopt;
  return line;
}

}  // namespace adit::core
