#include "dxf_units.h"

namespace adit::dxf {

namespace {
struct Unit {
  const char* name;
  double metres;
};
// Index = $INSUNITS code (AutoCAD DXF reference, HEADER section).
constexpr Unit kUnits[] = {
    {"unitless", 0},        {"inches", 0.0254},        {"feet", 0.3048},
    {"miles", 1609.344},    {"millimetres", 1e-3},     {"centimetres", 1e-2},
    {"metres", 1.0},        {"kilometres", 1e3},       {"microinches", 0.0254e-6},
    {"mils", 0.0254e-3},    {"yards", 0.9144},         {"angstroms", 1e-10},
    {"nanometres", 1e-9},   {"microns", 1e-6},         {"decimetres", 0.1},
    {"decametres", 10.0},   {"hectometres", 100.0},    {"gigametres", 1e9},
    {"astronomical units", 1.495978707e11},            {"light years", 9.4607304725808e15},
    {"parsecs", 3.0856775814913673e16},                {"US survey feet", 1200.0 / 3937.0}};
constexpr int kCount = sizeof kUnits / sizeof kUnits[0];
}  // namespace

std::optional<double> metres_per_insunit(int code) {
  if (code <= 0 || code >= kCount) return std::nullopt;
  return kUnits[code].metres;
}

const char* insunit_name(int code) {
  if (code < 0 || code >= kCount) return "unknown";
  return kUnits[code].name;
}

}  // namespace adit::dxf
