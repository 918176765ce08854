#!/usr/bin/env bash
# Sets up Adit and runs the main job on the bundled example, the underground
# powerhouse complex (assets/examples/powerhouse.adit).
#
# With a display (and not under CI), opens it in the desktop program.
# Otherwise (or with ADIT_BATCH=1) runs the batch pipeline: mesh, check,
# solve (walls and a grid), visualizations as VTK polydata, and pictures,
# all written to out/example/. The model is solved once: adit solve keeps
# its results beside it (assets/examples/powerhouse.adit.results/, see
# docs/kept-results.md) and viz and render on the model use them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh

model=assets/examples/powerhouse.adit
bin=${ADIT_BUILD_DIR:-build}/bin

if [ -n "${DISPLAY:-}" ] && [ -z "${CI:-}" ] && [ -z "${ADIT_BATCH:-}" ]; then
  echo "run-example: opening $model in the desktop program"
  exec "$bin/adit-gui" "$model"
fi

out=out/example
rm -rf "$out"
mkdir -p "$out"
step() { echo; echo "== $*"; }

step "mesh the openings from the model's recipes"
"$bin/adit" mesh "$model" -o "$out/mesh.vtu"
step "check the mesh (closed, oriented, no intersections, quality)"
"$bin/adit" check "$model" --json > "$out/check.json"
"$bin/adit" check "$model" | tail -n 1
step "solve: BEM stresses on the walls and on the model's grids (kept beside the model)"
"$bin/adit" solve "$model" --out "$out/results"

step "visualizations as VTK polydata (open in ParaView)"
"$bin/adit" viz adit.visualizer.wall_contours --input "$out/results/walls.vtu" \
  --param field=sigma1 --param count=10 -o "$out/wall_contours.vtp"
# On the model (its kept solution, no new solve) rather than the results
# folder: with the solution the plane is cut exactly by the walls and valued
# at its own points.
"$bin/adit" viz adit.visualizer.cutting_plane --input "$model" \
  --param field=sigma1 --param grid=volume --param orientation=north-south --param positions=30 -o "$out/cutting_plane.vtp"
"$bin/adit" viz adit.visualizer.isosurface --input "$out/results" \
  --param field=sigma1 --param grid=volume --param values=20 -o "$out/isosurface.vtp"
"$bin/adit" viz adit.visualizer.stress_ribbons --input "$out/results" \
  --param grid=volume --param start=-10,20,12 --param end=70,20,12 --param count=12 -o "$out/ribbons.vtp"

step "pictures (from the kept results)"
"$bin/adit" render "$model" -o "$out/wall_contours.png" \
  --layer adit.visualizer.wall_contours:field=sigma1,count=10
# Seen from the east: the plane's exact section through both caverns and the
# busbar, with the walls' contours behind it in the openings, one bar.
"$bin/adit" render "$model" -o "$out/cutting_plane.png" --view east \
  --layer adit.visualizer.wall_contours:field=sigma1,count=10 \
  --layer adit.visualizer.cutting_plane:field=sigma1,grid=volume,orientation=north-south,positions=30,count=10
"$bin/adit" render "$model" -o "$out/isosurface.png" \
  --layer adit.visualizer.isosurface:field=sigma1,grid=volume,values=20
"$bin/adit" render "$model" -o "$out/ribbons.png" --layer adit.visualizer.stress_ribbons:grid=volume,start=-10,20,12,end=70,20,12,count=12

echo
echo "run-example: results in $out/"
echo "  mesh.vtu, check.json, results/ (walls.vtu, *.vti, summary.json),"
echo "  *.vtp (ParaView), *.png (pictures)"
