#!/usr/bin/env bash
# `adit check` end to end: exit codes 0 / 1 / 2, the JSON keys, and
# --fix-orientation. Usage: check_command_test.sh ADIT SOURCE_DIR WORK_DIR
set -uo pipefail
adit=$1 source=$2 work=$3
mkdir -p "$work"
failures=0
expect() {  # expect CODE ARGS...
  local want=$1; shift
  "$adit" check "$@" > "$work/out.txt" 2> "$work/err.txt"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: adit check $* exited $got, expected $want"; cat "$work/out.txt" "$work/err.txt"
    failures=$((failures + 1))
  fi
}
surfaces=$source/assets/examples/surfaces

expect 0 "$surfaces/icosphere_2.obj"
expect 0 "$surfaces/box.stl" --json
for key in closed open_edges nonmanifold_edges misoriented_surfaces intersecting_pairs \
           degenerate_triangles duplicate_nodes max_aspect_ratio min_angle_deg node_count triangle_count; do
  grep -q "\"$key\"" "$work/out.txt" || { echo "FAIL: JSON lacks $key"; failures=$((failures + 1)); }
done
grep -q '"node_count": 42' "$work/out.txt" || { echo "FAIL: box node_count"; failures=$((failures + 1)); }

# a tetrahedron with two faces wound the wrong way: defects (1), repaired by --fix-orientation
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 1 3 4\n' > "$work/tet.obj"
expect 1 "$work/tet.obj"
grep -q "misoriented surfaces: 1" "$work/out.txt" || { echo "FAIL: misoriented not reported"; failures=$((failures + 1)); }
expect 0 "$work/tet.obj" --fix-orientation -o "$work/tet_fixed.off"
expect 0 "$work/tet_fixed.off"
# an open surface, and the aspect-ratio limit
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/open.obj"
expect 1 "$work/open.obj" --json
grep -q '"closed": false' "$work/out.txt" || { echo "FAIL: open surface reported closed"; failures=$((failures + 1)); }
expect 1 "$surfaces/cylinder.obj" --max-aspect-ratio 1.01

# unreadable input and bad usage: 2
expect 2 "$work/does-not-exist.obj"
printf 'v 0 0 0\nf 1 2 3\n' > "$work/bad.obj"
expect 2 "$work/bad.obj"
grep -q "bad.obj:2: face index 2 out of range (1 vertices)" "$work/err.txt" || { echo "FAIL: message lacks file:line"; cat "$work/err.txt"; failures=$((failures + 1)); }
expect 2 "$surfaces/box.obj" --fix-orientation

# models whose excavations are surface files: one alone is valid; with the
# box that cuts through the sphere, the intersections between them are found
model() {  # model FILE EXCAVATIONS_JSON
  cat > "$1" <<MODEL
{"format": "adit-model", "version": 1,
 "material": {"E": 50000.0, "nu": 0.25},
 "field_stress": {"sxx": 10, "syy": 10, "szz": 10, "sxy": 0, "syz": 0, "szx": 0},
 "excavations": [$2]}
MODEL
}
model "$work/one.adit" "{\"name\": \"chamber\", \"surface\": \"$surfaces/icosphere_1.obj\"}"
expect 0 "$work/one.adit"
model "$work/two.adit" "{\"name\": \"chamber\", \"surface\": \"$surfaces/icosphere_1.obj\"},
                 {\"name\": \"box\", \"surface\": \"$surfaces/box.off\"}"
expect 1 "$work/two.adit"
grep -q "2 surfaces" "$work/out.txt" || { echo "FAIL: model surfaces"; cat "$work/out.txt"; failures=$((failures + 1)); }
grep -q "'chamber' triangle [0-9]* x 'box' triangle" "$work/out.txt" || { echo "FAIL: no chamber x box pair"; failures=$((failures + 1)); }

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
