// adit::core::Model: a plain mirror of a `.adit` model file (JSON, see
// docs/model-format.md). Paths to external files are absolute in memory and
// stored relative to the model file on save. Every stress is MPa,
// compression positive; every length m; coordinates are model coordinates.
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>
#include <adit/parameters.h>
#include <adit/solver.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace adit::core {

// Version 1 knows only these units; anything else is refused on load.
struct Units {
  std::string length = "m";
  std::string stress = "MPa";
};

// A plugin and the values of its parameters.
struct PluginChoice {
  std::string plugin;  // plugin component id, e.g. "adit.mohr_coulomb"
  ParamValues parameters;
};

// "material": the rock (E, nu) with an optional failure criterion; further
// named materials in "materials" (criteria per material, issue 6).
struct MaterialSpec {
  std::string name;  // empty for the main "material"
  double E = 50000.0;  // MPa
  double nu = 0.25;
  std::optional<PluginChoice> criterion;  // "criterion": {"plugin", "parameters"}
};

struct PrincipalStress {
  double magnitude = 0.0;  // MPa, compression positive
  double trend = 0.0;      // degrees clockwise from north
  double plunge = 0.0;     // degrees below horizontal
};

// "gravity": stresses grow linearly with depth below reference_elevation.
// Either "gradient" (six components, MPa per m of depth, model axes) or
// "unit_weight" (MPa/m = MN/m^3, vertical) with horizontal-to-vertical ratios
// "k": [k1, k2], k1 acting along horizontal trend "k_trend" (degrees).
struct GravitySpec {
  enum class Form { Gradient, UnitWeight };
  double reference_elevation = 0.0;  // m, along the model's up axis
  Form form = Form::UnitWeight;
  StressTensor gradient{0, 0, 0, 0, 0, 0};  // Form::Gradient
  double unit_weight = 0.027;               // Form::UnitWeight
  std::array<double, 2> k{1.0, 1.0};
  double k_trend = 0.0;
};

// "field_stress": either the six components "sxx".."szx" in model axes, or
// "sigma1", "sigma2", "sigma3" each {magnitude, trend, plunge}.
struct FieldStressSpec {
  enum class Form { Components, Principal };
  Form form = Form::Components;
  StressTensor components{0, 0, 0, 0, 0, 0};  // xx, yy, zz, xy, yz, zx
  std::array<PrincipalStress, 3> principal{};  // sigma1 >= sigma2 >= sigma3
  std::optional<GravitySpec> gravity;
};

// One polyline of a recipe input or a polyline set.
//   points  #P model coordinates; closed: last joins first (not repeated)
// Uses adit::Polyline (name, layer, points, closed).

// "polyline_sets": named groups of polylines (contours, paths, sections).
struct PolylineSetSpec {
  std::string name;
  std::vector<Polyline> polylines;
};

// Which open boundary loops of an earlier part a BoundaryRef takes:
// "near" the one whose centroid is closest to the centroid of that part's
// first input polyline (an extrusion's contour end), "far" the farthest,
// "all" every loop.
enum class BoundaryEnd { Near, Far, All };
const char* boundary_end_name(BoundaryEnd end);  // "near", "far", "all"
std::optional<BoundaryEnd> boundary_end_from_name(const std::string& name);

// {"boundary_of": PART, "end": END}: the open boundary of an earlier part
// of the same excavation as built (closed loops through its very nodes),
// so an end face follows every later edit of that part.
struct BoundaryRef {
  std::string part;  // the earlier part's name
  BoundaryEnd end = BoundaryEnd::All;
};

// One input of a recipe part: a polyline set by name (all its polylines, in
// order), one inline polyline, or an earlier part's open boundary.
struct PartInput {
  std::string polyline_set;         // when non-empty
  std::optional<Polyline> polyline;  // or this
  std::optional<BoundaryRef> boundary_of;  // or this
};

// One part of a geometry recipe: a mesher plugin run on its inputs.
struct RecipePart {
  std::string name;    // optional label
  std::string plugin;  // mesher id, e.g. "adit.extrude"
  ParamValues parameters;
  std::vector<PartInput> inputs;
};

// "excavations": each has a name and either a surface file or a recipe.
struct ExcavationSpec {
  std::string name;
  std::string surface;  // absolute path when set (file: relative to the model)
  std::string importer;  // optional importer id for the surface file
  std::vector<RecipePart> recipe;  // when surface is empty
};

// "grids": a box of origin + size sampled by cells (+1 points per axis).
// A flat axis has size 0 and 0 cells (a plane of points, e.g. a plan view).
struct GridSpec {
  std::string name;
  Vec3 origin;
  Vec3 size{1, 1, 1};               // m, each >= 0
  std::array<int, 3> cells{1, 1, 1};  // each >= 0; 0 exactly where size is 0
};

// "datasets": external data (seismic catalogue, tomography) read by an importer.
struct DatasetSpec {
  std::string name;
  std::string file;      // absolute in memory, relative in the file
  std::string importer;  // importer plugin id ("" = chosen by extension)
  ParamValues parameters;
};

// "level_plans": a mine level's drawing (DXF of drifts and stopes) shown at
// its elevation over a plan cutting plane of `field` at that elevation
// (render/level_plans.h, docs/model-format.md).
struct LevelPlanSpec {
  std::string name;
  std::string drawing;   // absolute in memory, relative in the file
  std::string importer;  // importer plugin id ("" = chosen by extension)
  double elevation = 0;  // m, z of the level
  std::string field;     // the scalar contoured beneath it
  std::string grid;      // the grid it is sampled from ("" = the first)
  ParamValues parameters;  // the cutting plane's, over its defaults
};

// "visuals": a visualizer with its parameters (the desktop program's layers).
struct VisualSpec {
  std::string name;
  std::string plugin;
  ParamValues parameters;
  bool visible = true;
};

enum class StrengthFactorMethod { StressRatio, ShearRatio };
const char* strength_factor_method_name(StrengthFactorMethod method);  // "stress_ratio", "shear_ratio"

// "analysis": which solver runs, its parameters, how strength factors are found.
struct AnalysisSpec {
  std::string solver;  // solver plugin id ("" = the only or default one)
  ParamValues parameters;
  StrengthFactorMethod strength_factor = StrengthFactorMethod::StressRatio;
};

struct Model {
  Units units;
  Axes axes;
  MaterialSpec material;
  std::vector<MaterialSpec> materials;
  FieldStressSpec field_stress;
  std::vector<PolylineSetSpec> polyline_sets;
  std::vector<ExcavationSpec> excavations;
  std::vector<GridSpec> grids;
  std::vector<DatasetSpec> datasets;
  std::vector<LevelPlanSpec> level_plans;
  std::vector<VisualSpec> visuals;
  AnalysisSpec analysis;
  // "plugins": interface kind name ("importer", "mesher", "interpolator",
  // "visualizer", "failure-criterion", "solver") -> chosen plugin id.
  std::map<std::string, std::string> plugins;
};

// Exact equality (used by the round-trip tests and by the document to know
// whether a change is a no-op).
bool operator==(const Model& a, const Model& b);
inline bool operator!=(const Model& a, const Model& b) { return !(a == b); }
bool operator==(const MaterialSpec& a, const MaterialSpec& b);
bool operator==(const FieldStressSpec& a, const FieldStressSpec& b);
bool operator==(const AnalysisSpec& a, const AnalysisSpec& b);
bool operator==(const PluginChoice& a, const PluginChoice& b);
bool operator==(const RecipePart& a, const RecipePart& b);
bool operator==(const GridSpec& a, const GridSpec& b);
bool operator==(const DatasetSpec& a, const DatasetSpec& b);
bool operator==(const VisualSpec& a, const VisualSpec& b);
bool operator==(const LevelPlanSpec& a, const LevelPlanSpec& b);
bool same_polyline(const Polyline& a, const Polyline& b);

}  // namespace adit::core
