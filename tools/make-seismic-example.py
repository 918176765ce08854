#!/usr/bin/env python3
"""Writes assets/examples/powerhouse_events.csv: a synthetic microseismic
catalogue for the powerhouse example, laid out like the ToC2ME catalogue
(split origin time columns, depth positive down).

The openings are read from assets/examples/powerhouse.adit: the cavern and
the transformer gallery are the boxes around their layers' polylines, each
busbar tunnel its contour swept along its path. Under the example's far
field (15 MPa vertical, 10 MPa east-west, 8 MPa north-south) the walls
facing north and south take the vertical stress round the openings, most
of all at mid-height and in the 20 m pillar between cavern and gallery, so
events are placed there: a point on a wall (mid-height favoured, pillar
walls twice as likely), pushed into the rock by an exponential distance
(mean 4 m); roofs, ends and floors get fewer, and one event in ten is
background anywhere round the complex. Events inside an opening are drawn
again. Origin times follow the excavation: benching advances from x = 0
to x = 60 m over five weeks from 2026-03-02, each event within days of the
face passing (exponential, mean 2 days). Magnitudes follow a Gutenberg-
Richter law, b = 1 above Mmin = -2 (capped at 1.5); energy is
log10 E[J] = 1.5 M + 4.8 with a log-normal scatter (0.2 decades).

Depth is positive down: Depth = -z of the model (metres below the model's
z = 0, the cavern floor), so the importer's z = -Depth puts the events back
in the model's frame. Fixed seed: the same file on every run.

usage: python3 tools/make-seismic-example.py [EVENTS] [MODEL] [OUT.csv]
"""
import calendar
import json
import math
import os
import random
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EVENTS = int(sys.argv[1]) if len(sys.argv) > 1 else 3000
MODEL = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "assets", "examples", "powerhouse.adit")
OUT = sys.argv[3] if len(sys.argv) > 3 else os.path.join(ROOT, "assets", "examples", "powerhouse_events.csv")
SEED = 20260302
START = calendar.timegm((2026, 3, 2, 6, 0, 0))
B_VALUE, M_MIN, M_MAX = 1.0, -2.0, 1.5


def bbox(points):
    return [min(p[a] for p in points) for a in range(3)], [max(p[a] for p in points) for a in range(3)]


def openings(model):
    """Boxes (lo, hi, name) of the openings drawn in the model."""
    sets = {s["name"]: s["polylines"] for s in model["polyline_sets"]}
    by_layer = {}
    for name, polylines in sets.items():
        for p in polylines:
            if p.get("closed"):
                by_layer.setdefault(p["layer"], []).extend(p["points"])
    boxes = []
    for layer in ("cavern", "gallery"):
        lo, hi = bbox(by_layer[layer])
        boxes.append((lo, hi, layer))
    for name in sorted(sets):  # "busbar 1 contour" swept along "busbar 1 path"
        if name.endswith(" contour") and name[:-8] + " path" in sets:
            clo, chi = bbox(sets[name][0]["points"])
            plo, phi = bbox(sets[name[:-8] + " path"][0]["points"])
            boxes.append(([clo[0], plo[1], clo[2]], [chi[0], phi[1], chi[2]], name[:-8]))
    return boxes


def inside_any(p, boxes):
    return any(all(lo[a] < p[a] < hi[a] for a in range(3)) for lo, hi, _ in boxes)


def wall_event(rng, lo, hi, pillar_side):
    """A point near one face of the box lo..hi, in the rock."""
    faces = [("y-", 1.0 if pillar_side != "y-" else 2.0), ("y+", 1.0 if pillar_side != "y+" else 2.0),
             ("roof", 0.35), ("x-", 0.15), ("x+", 0.15), ("floor", 0.1)]
    face = rng.choices([f for f, _ in faces], [w for _, w in faces])[0]
    depth_into_rock = min(rng.expovariate(1 / 4.0), 25.0)
    x = rng.uniform(lo[0], hi[0])
    y = rng.uniform(lo[1], hi[1])
    z = min(max(rng.gauss((lo[2] + hi[2]) / 2, (hi[2] - lo[2]) / 5), lo[2]), hi[2])  # mid-height favoured
    if face == "y-":
        y = lo[1] - depth_into_rock
    elif face == "y+":
        y = hi[1] + depth_into_rock
    elif face == "x-":
        x = lo[0] - depth_into_rock
    elif face == "x+":
        x = hi[0] + depth_into_rock
    elif face == "roof":
        z = hi[2] + depth_into_rock
    else:
        z = lo[2] - depth_into_rock
    return [x, y, z]


def main():
    rng = random.Random(SEED)
    with open(MODEL) as f:
        boxes = openings(json.load(f))
    cavern = next(b for b in boxes if b[2] == "cavern")
    gallery = next(b for b in boxes if b[2] == "gallery")
    lo_all = [min(b[0][a] for b in boxes) - 25 for a in range(3)]
    hi_all = [max(b[1][a] for b in boxes) + 25 for a in range(3)]
    length = cavern[1][0] - cavern[0][0]
    rows = []
    while len(rows) < EVENTS:
        pick = rng.random()
        if pick < 0.6:
            p = wall_event(rng, cavern[0], cavern[1], "y+")  # the pillar lies north of the cavern
        elif pick < 0.9:
            p = wall_event(rng, gallery[0], gallery[1], "y-")
        else:
            p = [rng.uniform(lo_all[a], hi_all[a]) for a in range(3)]
        if inside_any(p, boxes):
            continue
        face_passes = START + (min(max(p[0] - cavern[0][0], 0), length) / length) * 35 * 86400
        t = face_passes + rng.expovariate(1 / (2 * 86400.0))
        magnitude = min(M_MIN - math.log10(1 - rng.random()) / B_VALUE, M_MAX)
        energy = 10 ** (1.5 * magnitude + 4.8 + rng.gauss(0, 0.2))
        rows.append((t, p, magnitude, energy))
    rows.sort()
    with open(OUT, "w", newline="\n") as f:
        f.write("EventID,Year,Month,Day,Hour,Minute,Second,Easting (m),Northing (m),Depth (m),Magnitude,Energy (J)\n")
        for i, (t, p, magnitude, energy) in enumerate(rows):
            whole = math.floor(t)
            g = time.gmtime(whole)
            f.write(f"{i + 1},{g.tm_year},{g.tm_mon},{g.tm_mday},{g.tm_hour},{g.tm_min},{g.tm_sec + t - whole:.3f},"
                    f"{p[0]:.3f},{p[1]:.3f},{-p[2]:.3f},{magnitude:.2f},{energy:.4g}\n")
    print(f"{OUT}: {len(rows)} events from {time.strftime('%Y-%m-%d', time.gmtime(rows[0][0]))} "
          f"to {time.strftime('%Y-%m-%d', time.gmtime(rows[-1][0]))}, openings {[b[2] for b in boxes]}")


if __name__ == "__main__":
    main()
