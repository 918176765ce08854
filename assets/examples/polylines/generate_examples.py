#!/usr/bin/env python3
"""Writes the meshing examples tunnel_ramp.adit, stope.adit and powerhouse.adit
(one folder up) from the geometry below. The polylines are stored inline in
each model's "polyline_sets"; rerun this script after changing them:

    python3 assets/examples/polylines/generate_examples.py
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)

COMMON = {
    "format": "adit-model",
    "version": 1,
    "units": {"length": "m", "stress": "MPa"},
    "axes": {"x": "east", "y": "north", "z": "up"},
    "material": {"E": 40000.0, "nu": 0.25},
}


def r(v):
    return [round(c, 6) + 0.0 for c in v]


def polyline(name, layer, points, closed):
    return {"name": name, "layer": layer, "closed": closed, "points": [r(p) for p in points]}


def newell(points):
    n = [0.0, 0.0, 0.0]
    for i, a in enumerate(points):
        b = points[(i + 1) % len(points)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return n


def facing(points, rock):
    """The facer's rock_direction choice making the face's normal point along `rock`."""
    n = newell(points)
    return "right-hand" if sum(a * b for a, b in zip(n, rock)) > 0 else "left-hand"


def write(name, model):
    doc = dict(COMMON)
    doc.update(model)
    with open(os.path.join(OUT, name), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


# --- Ramped access tunnel ---------------------------------------------------
# Arched contour: floor 5 m wide, walls 3 m, semicircular roof of radius 2.5 m;
# offsets (a across, b up) from the floor's centre, where the path runs.
def arch_offsets():
    pts = [(-2.5, 0.0), (2.5, 0.0)]
    for k in range(13):
        t = math.pi * k / 12
        pts.append((2.5 * math.cos(t), 3.0 + 2.5 * math.sin(t)))
    return pts


def section(at, ahead, offsets):
    """Contour in the vertical plane through `at` square to horizontal `ahead`;
    offset a runs along up x ahead (the extruder's 'side'), b up."""
    side = (-ahead[1], ahead[0], 0.0)  # (0, 0, 1) x ahead
    return [(at[0] + a * side[0], at[1] + a * side[1], at[2] + b) for a, b in offsets]


def tunnel_ramp():
    radius, grade, turn, z0 = 30.0, 0.12, 1.5 * math.pi, -250.0
    path = [(radius, -10.0, z0)]  # level approach along +y
    steps = 54
    for k in range(steps + 1):
        t = turn * k / steps
        path.append((radius * math.cos(t), radius * math.sin(t), z0 + grade * radius * t))
    tangent = (-math.sin(turn), math.cos(turn), 0.0)
    end = path[-1]
    path.append((end[0] + 10 * tangent[0], end[1] + 10 * tangent[1], end[2]))  # level landing
    start_section = section(path[0], (0.0, 1.0, 0.0), arch_offsets())
    end_section = section(path[-1], tangent, arch_offsets())
    h = 1.5
    write("tunnel_ramp.adit", {
        "field_stress": {
            "sigma1": {"magnitude": 20.0, "trend": 90.0, "plunge": 0.0},
            "sigma2": {"magnitude": 12.0, "trend": 0.0, "plunge": 0.0},
            "sigma3": {"magnitude": 8.0, "trend": 0.0, "plunge": 90.0},
        },
        "polyline_sets": [
            {"name": "ramp contour", "polylines": [polyline("arch", "ramp", start_section, True)]},
            {"name": "ramp path", "polylines": [polyline("spiral", "ramp", path, False)]},
            {"name": "portal", "polylines": [polyline("portal", "ramp", start_section, True)]},
            {"name": "face", "polylines": [polyline("face", "ramp", end_section, True)]},
        ],
        "excavations": [{
            "name": "ramp",
            "recipe": [
                {"name": "tube", "plugin": "adit.mesher.extrusion", "parameters": {"element_size": h},
                 "inputs": ["ramp contour", "ramp path"]},
                {"name": "portal end", "plugin": "adit.mesher.quadtree_facer",
                 "parameters": {"element_size": h, "rock_direction": facing(start_section, (0, -1, 0))},
                 "inputs": ["portal"]},
                {"name": "face end", "plugin": "adit.mesher.quadtree_facer",
                 "parameters": {"element_size": h, "rock_direction": facing(end_section, tangent)},
                 "inputs": ["face"]},
            ],
        }],
        "grids": [{"name": "plan", "origin": [-45.0, -45.0, -240.0], "size": [90.0, 90.0, 0.0], "cells": [45, 45, 0]}],
        "analysis": {"strength_factor": "stress_ratio"},
    })


# --- Stope in two intersecting parts (after the Gaspe E-32 stope) ---------------
# Sections in vertical planes x = const, as (y, z) about the stope's axis. The
# west part's last section and the east part's first share the plane x = 24
# and cross each other at their common vertices P = (6, 0) and Q = (-6, 0).
WEST = [(-5, -12), (0, -13), (5, -12), (6, -6), (6, 0), (5, 6), (0, 8), (-5, 6), (-6, 0), (-6, -6)]
EAST = [(-3, -5), (3, -5), (6, 0), (10, 8), (7, 16), (0, 20), (-7, 16), (-10, 8), (-6, 0)]


def stope():
    z0 = -400.0
    west, east = [], []
    for x, scale, lift in [(0, 0.7, -2), (8, 0.85, -1), (16, 0.95, 0), (24, 1.0, 0)]:
        west.append(polyline("W%d" % x, "stope-west",
                             [(x, scale * y, z0 + lift + scale * z) for y, z in WEST], True))
    for x, scale, lift in [(24, 1.0, 0), (32, 0.95, 2), (40, 0.85, 4), (50, 0.7, 6)]:
        east.append(polyline("E%d" % x, "stope-east",
                             [(x, scale * y, z0 + lift + scale * (z - 4) + 4) for y, z in EAST], True))
    h = 2.0
    write("stope.adit", {
        "field_stress": {
            "sigma1": {"magnitude": 30.0, "trend": 0.0, "plunge": 0.0},
            "sigma2": {"magnitude": 20.0, "trend": 90.0, "plunge": 0.0},
            "sigma3": {"magnitude": 11.0, "trend": 0.0, "plunge": 90.0},
        },
        "polyline_sets": [
            {"name": "west sections", "polylines": west},
            {"name": "east sections", "polylines": east},
            {"name": "west end", "polylines": [west[0]]},
            {"name": "east end", "polylines": [east[-1]]},
            {"name": "intersection", "polylines": [west[-1], east[0]]},
        ],
        "excavations": [{
            "name": "stope",
            "recipe": [
                {"name": "west skin", "plugin": "adit.mesher.skin", "parameters": {"element_size": h},
                 "inputs": ["west sections"]},
                {"name": "east skin", "plugin": "adit.mesher.skin", "parameters": {"element_size": h},
                 "inputs": ["east sections"]},
                {"name": "west end", "plugin": "adit.mesher.quadtree_facer",
                 "parameters": {"element_size": h, "rock_direction": "-x"}, "inputs": ["west end"]},
                {"name": "east end", "plugin": "adit.mesher.quadtree_facer",
                 "parameters": {"element_size": h, "rock_direction": "+x"}, "inputs": ["east end"]},
                # Side A (layer stope-west, listed first) ends here: its own
                # region faces +x (into the rock beyond it); side B's faces -x.
                {"name": "intersection", "plugin": "adit.mesher.quadtree_facer",
                 "parameters": {"element_size": h, "rock_direction": "+x"}, "inputs": ["intersection"]},
            ],
        }],
        "grids": [{"name": "section", "origin": [-10.0, 0.0, -430.0], "size": [70.0, 0.0, 60.0], "cells": [35, 0, 30]}],
        "analysis": {"strength_factor": "stress_ratio"},
    })


# --- Underground powerhouse ------------------------------------------------------
# Machine cavern (x 0..60, y -10..10, floor 0, walls 25 m, arch rise 5 m),
# transformer gallery (x 5..55, y 30..44, floor 5, walls 14 m, rise 3 m) and two
# busbar tunnels along +y between them at x = 18 and x = 42 (6 m wide arched,
# 7 m high, floor at z = 8). The long walls facing each other are faces with holes.
def arch(y0, y1, z, rise, n):
    """Circular roof from (y0, z) to (y1, z) rising `rise` at mid-span."""
    half = (y1 - y0) / 2
    radius = (half * half + rise * rise) / (2 * rise)
    centre = z + rise - radius
    a = math.asin(half / radius)
    return [((y0 + y1) / 2 - radius * math.sin(a - 2 * a * k / n), centre + radius * math.cos(a - 2 * a * k / n))
            for k in range(n + 1)]


def cavern(name, x0, x1, y0, y1, floor, wall, rise, holes_side, hole_sets, h):
    """Recipe parts and polyline sets of a cavern: roof strip, floor, two long
    walls (the one at y = holes_side has the holes), two end walls."""
    roof = arch(y0, y1, floor + wall, rise, 12)
    sets, parts = [], []
    sets.append({"name": name + " roof", "polylines": [polyline(name + " roof", name, [(x0, y, z) for y, z in roof], False)]})
    sets.append({"name": name + " axis", "polylines": [polyline(name + " axis", name, [(x0, 0, 0), (x1, 0, 0)], False)]})
    # An open contour has no inside: "reverse" makes the roof face up.
    parts.append({"name": name + " roof", "plugin": "adit.mesher.extrusion", "parameters": {"element_size": h, "reverse": True},
                  "inputs": [name + " roof", name + " axis"]})
    fl = [(x0, y0, floor), (x1, y0, floor), (x1, y1, floor), (x0, y1, floor)]
    sets.append({"name": name + " floor", "polylines": [polyline(name + " floor", name, fl, True)]})
    parts.append({"name": name + " floor", "plugin": "adit.mesher.quadtree_facer",
                  "parameters": {"element_size": h, "rock_direction": "-z"}, "inputs": [name + " floor"]})
    top = floor + wall
    for y, rock in [(y0, "-y"), (y1, "+y")]:
        label = "%s wall y=%g" % (name, y)
        outline = [(x0, y, floor), (x1, y, floor), (x1, y, top), (x0, y, top)]
        lines = [polyline(label, name, outline, True)]
        if y == holes_side:
            lines += hole_sets
        sets.append({"name": label, "polylines": lines})
        parts.append({"name": label, "plugin": "adit.mesher.quadtree_facer",
                      "parameters": {"element_size": h, "rock_direction": rock}, "inputs": [label]})
    for x, rock in [(x0, "-x"), (x1, "+x")]:
        label = "%s end x=%g" % (name, x)
        outline = [(x, y0, floor), (x, y1, floor)] + [(x, y, z) for y, z in reversed(roof)]
        sets.append({"name": label, "polylines": [polyline(label, name, outline, True)]})
        parts.append({"name": label, "plugin": "adit.mesher.quadtree_facer",
                      "parameters": {"element_size": h, "rock_direction": rock}, "inputs": [label]})
    return sets, parts


def powerhouse():
    tunnel_offsets = [(-3.0, 0.0), (3.0, 0.0)] + [(3 * math.cos(math.pi * k / 8), 4.0 + 3 * math.sin(math.pi * k / 8))
                                                  for k in range(9)]
    sets, parts, near_holes, far_holes = [], [], [], []
    for i, x in enumerate([18.0, 42.0]):
        label = "busbar %d" % (i + 1)
        start, end = (x, 10.0, 8.0), (x, 30.0, 8.0)
        contour = section(start, (0.0, 1.0, 0.0), tunnel_offsets)
        sets.append({"name": label + " contour", "polylines": [polyline(label, "busbar", contour, True)]})
        sets.append({"name": label + " path", "polylines": [polyline(label + " path", "busbar", [start, end], False)]})
        parts.append({"name": label, "plugin": "adit.mesher.extrusion", "parameters": {"element_size": 1.5},
                      "inputs": [label + " contour", label + " path"]})
        near_holes.append(polyline(label + " at cavern", "busbar", contour, True))
        far_holes.append(polyline(label + " at gallery", "busbar", section(end, (0.0, 1.0, 0.0), tunnel_offsets), True))
    s, p = cavern("cavern", 0.0, 60.0, -10.0, 10.0, 0.0, 25.0, 5.0, 10.0, near_holes, 3.0)
    sets += s
    parts += p
    s, p = cavern("gallery", 5.0, 55.0, 30.0, 44.0, 5.0, 14.0, 3.0, 30.0, far_holes, 3.0)
    sets += s
    parts += p
    write("powerhouse.adit", {
        "field_stress": {
            "sigma1": {"magnitude": 15.0, "trend": 0.0, "plunge": 90.0},
            "sigma2": {"magnitude": 10.0, "trend": 90.0, "plunge": 0.0},
            "sigma3": {"magnitude": 8.0, "trend": 0.0, "plunge": 0.0},
        },
        "polyline_sets": sets,
        "excavations": [{"name": "powerhouse", "recipe": parts}],
        # A rock mass of fair quality, so that the strength factor shows zones
        # below 1 on the high walls.
        "material": {"E": 40000.0, "nu": 0.25,
                     "criterion": {"plugin": "adit.failure_criterion.generalized_hoek_brown",
                                   "parameters": {"sigma_ci": 60.0, "gsi": 55.0, "m_i": 10.0, "disturbance": 0.0}}},
        # A section across both caverns, and a volume around the complex for
        # isosurfaces and stress trajectories.
        "grids": [{"name": "section", "origin": [-20.0, 0.0, -20.0], "size": [100.0, 0.0, 70.0], "cells": [50, 0, 35]},
                  {"name": "volume", "origin": [-15.0, -25.0, -15.0], "size": [90.0, 84.0, 60.0], "cells": [30, 28, 20]}],
        "analysis": {"strength_factor": "stress_ratio"},
    })


if __name__ == "__main__":
    tunnel_ramp()
    stope()
    powerhouse()
