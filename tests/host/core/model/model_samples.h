// Models used by several tests: a full one touching every key, and the JSON
// text of a small valid one.
#pragma once

#include "core/model/model.h"

#include <string>

namespace adit::test {

// Every feature of the format; surface and dataset paths under `folder`.
inline core::Model full_model(const std::string& folder) {
  using namespace core;
  Model m;
  m.axes = Axes{{WorldDirection::North, WorldDirection::West, WorldDirection::Up}};
  m.material.E = 42000.5;
  m.material.nu = 0.27;
  PluginChoice mc;
  mc.plugin = "adit.mohr_coulomb";
  mc.parameters.set("cohesion", 12.5);
  mc.parameters.set("friction_angle", 35.0);
  mc.parameters.set("tension_cutoff", true);
  m.material.criterion = mc;
  MaterialSpec ore;
  ore.name = "ore";
  ore.E = 60000;
  ore.nu = 0.2;
  m.materials.push_back(ore);
  m.field_stress.form = FieldStressSpec::Form::Principal;
  m.field_stress.principal = {PrincipalStress{30.25, 91, 0.5}, PrincipalStress{20, 1, 0},
                              PrincipalStress{12, 0, 89.5}};
  GravitySpec g;
  g.reference_elevation = 312.75;
  g.unit_weight = 0.0265;
  g.k = {1.4, 0.9};
  g.k_trend = 45;
  m.field_stress.gravity = g;

  Polyline contour{"contour", "TUNNELS", {{0, 0, 0}, {4, 0, 0}, {4, 0, 3}, {0, 0, 3}}, true};
  Polyline path{"path", "", {{0, 0, 0}, {0, 50, -5.125}}, false};
  m.polyline_sets.push_back({"contour", {contour}});
  m.polyline_sets.push_back({"sections", {contour, path}});

  ExcavationSpec tunnel;
  tunnel.name = "access ramp";
  RecipePart extrude;
  extrude.name = "ramp";
  extrude.plugin = "adit.extrude";
  extrude.parameters.set("element_size", 0.5);
  extrude.parameters.set("divisions", 12LL);
  extrude.parameters.set("mode", std::string("path"));
  PartInput by_set;
  by_set.polyline_set = "contour";
  PartInput inline_path;
  inline_path.polyline = path;
  extrude.inputs = {by_set, inline_path};
  RecipePart face;
  face.plugin = "adit.mesher.quadtree_facer";
  PartInput sections;
  sections.polyline_set = "sections";
  face.inputs = {sections};
  tunnel.recipe = {extrude, face};
  m.excavations.push_back(tunnel);

  ExcavationSpec stope;
  stope.name = "stope";
  stope.surface = folder + "/surfaces/stope.obj";
  stope.importer = "adit.surface_io";
  m.excavations.push_back(stope);

  m.grids.push_back({"box", {-10, -10.5, -3}, {20, 21, 6}, {20, 21, 6}});
  m.grids.push_back({"plan", {-10, -10, 1.5}, {20, 20, 0}, {40, 40, 0}});

  DatasetSpec events;
  events.name = "events";
  events.file = folder + "/data/catalogue.csv";
  events.importer = "adit.seismic-csv";
  events.parameters.set("delimiter", std::string(","));
  m.datasets.push_back(events);

  VisualSpec contours;
  contours.name = "sigma1 on walls";
  contours.plugin = "adit.wall-contours";
  contours.parameters.set("field", std::string("sigma1"));
  contours.parameters.set("levels", 10LL);
  m.visuals.push_back(contours);
  VisualSpec hidden;
  hidden.plugin = "adit.cutting-plane";
  hidden.visible = false;
  m.visuals.push_back(hidden);

  m.analysis.solver = "adit.bem_solver";
  m.analysis.parameters.set("tolerance", 1e-8);
  m.analysis.strength_factor = StrengthFactorMethod::ShearRatio;
  m.plugins["importer"] = "adit.dxf";
  m.plugins["interpolator"] = "adit.idw";
  return m;
}

}  // namespace adit::test
