#!/usr/bin/env python3
"""Level plans saved by the desktop program (tests/host/gui/CMakeLists.txt,
gui_level_plan_round_trip): ORIGINAL opened and saved as SAVED, SAVED
opened and saved as AGAIN. Each file's level_plans entries must be the
original's (the drawing the same file once its relative path is resolved
against the model's folder), and the drawing and the plan's plane must not
come back as a polyline set and a visual besides."""
import json
import os
import sys


def entries(path):
    with open(path) as f:
        model = json.load(f)
    folder = os.path.dirname(os.path.abspath(path))
    plans = []
    for plan in model.get("level_plans", []):
        plan = dict(plan)
        plan["drawing"] = os.path.normpath(os.path.join(folder, plan["drawing"]))
        plans.append(plan)
    sets = [s["name"] for s in model.get("polyline_sets", [])]
    visuals = [v["name"] for v in model.get("visuals", [])]
    return plans, sets, visuals


def main():
    original, saved, again = (entries(p) for p in sys.argv[1:4])
    failures = []
    if not original[0]:
        failures.append(f"{sys.argv[1]} has no level plan to test with")
    for name, got in (("saved", saved), ("saved again", again)):
        if got[0] != original[0]:
            failures.append(f"{name}: level_plans {got[0]} differ from the original's {original[0]}")
        if got[1] != original[1]:
            failures.append(f"{name}: polyline sets {got[1]}, the original has {original[1]}")
        if got[2] != original[2]:
            failures.append(f"{name}: visuals {got[2]}, the original has {original[2]}")
    for failure in failures:
        print("FAIL:", failure)
    if not failures:
        print(f"{len(original[0])} level plan(s) round trip: {[p['name'] for p in original[0]]}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
