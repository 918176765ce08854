// Reading one JSON object of a model file with every problem reported under
// its key path ("excavations[1].surface: ...") and unknown keys warned.
// Internal to the model reader.
#pragma once

#include "core/model/model_file.h"

#include <adit/geometry.h>
#include <adit/parameters.h>

#include <array>
#include <optional>
#include <set>
#include <string>

namespace adit::core {

// No number in a model file is larger in magnitude than this (coordinates
// in metres, stresses in MPa, ...): past it a value is a typo or an overflow
// waiting to happen (1e308 squared is inf), never a mine. Documented in
// docs/model-format.md.
constexpr double kLargestModelNumber = 1e9;
// In-situ stresses, stress gradients times depth, and material moduli are
// checked against these (MPa): 10 GPa of in-situ stress is beyond any rock.
constexpr double kLargestStress = 1e4;

std::string key_path(const std::string& parent, const std::string& key);
std::string index_path(const std::string& parent, std::size_t index);

class ObjectReader {
 public:
  // Reports "<path>: must be an object" when value is not one (then every
  // getter returns nothing).
  ObjectReader(const ModelJson& value, std::string path, ModelDiagnostics& diagnostics);
  // Warns about every key no getter asked for.
  ~ObjectReader();
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;

  bool ok() const { return object_ != nullptr; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  // The raw value (marks the key as known); nullptr when absent, and an
  // error "<path>.<key>: missing" too when required.
  const ModelJson* get(const std::string& key, bool required = false);
  void error(const std::string& key, const std::string& message);

  // A finite number no larger in magnitude than kLargestModelNumber.
  std::optional<double> number(const std::string& key, bool required);
  // The same within [min, max]; the error names the range and its unit.
  std::optional<double> number_in(const std::string& key, bool required, double min, double max,
                                  const std::string& unit);
  std::optional<long long> integer(const std::string& key, bool required);
  std::optional<bool> boolean(const std::string& key, bool required);
  std::optional<std::string> text(const std::string& key, bool required);
  std::optional<Vec3> vec3(const std::string& key, bool required);
  std::optional<ParamValues> params(const std::string& key);  // optional object
  // A list; reports "must be a list" when it is something else.
  const ModelJson* list(const std::string& key, bool required);

  ModelDiagnostics& diagnostics() { return diagnostics_; }

 private:
  const ModelJson* object_ = nullptr;
  std::string path_;
  ModelDiagnostics& diagnostics_;
  std::set<std::string> known_;
};

// A polyline object {"name", "layer", "closed", "points": [[x,y,z], ...]}.
std::optional<Polyline> read_polyline(const ModelJson& value, const std::string& path,
                                      ModelDiagnostics& diagnostics);

}  // namespace adit::core
