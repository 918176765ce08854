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

Beside it, for the array importer (adit.importer.array_csv):
- powerhouse_sensors.csv: 12 geophones in boreholes round the complex
  (name, easting, northing, depth positive down);
- powerhouse_rays.csv: the ray paths of every 25th event to its three
  nearest sensors, straight, with the travel time at 5600 m/s;
- powerhouse_velocity.csv: a synthetic P-wave tomography on a 5 m lattice
  (x, y, z, velocity, confidence): 5800 m/s in sound rock, slower where the
  events cluster (up to 900 m/s less where they are densest, counted within
  8 m) and next to the walls (300 m/s less, falling off over 5 m), empty
  (NaN) inside the openings; confidence falls off with the distance to the
  nearest sensor (a Gaussian of 45 m) and is a third lower where events
  cluster, where the rays are scattered. The events above are unchanged;
- powerhouse_level_10.dxf: the plan of the level at z = 10 m (mid-height
  of the busbar tunnels) as a mine drawing: the outlines of the cavern,
  the gallery and the busbar tunnels on layer OPENINGS, and an access
  drift running east on layer DRIFTS, 2D (z = 0) as such plans are drawn.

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


def distance_to_box(p, lo, hi):
    return math.sqrt(sum(max(lo[a] - p[a], 0, p[a] - hi[a]) ** 2 for a in range(3)))


def sensors_around(boxes):
    """12 sensors: the 8 corners of the complex's box grown by 20 m and 4 mid-sides at mid-height."""
    lo = [min(b[0][a] for b in boxes) - 20 for a in range(3)]
    hi = [max(b[1][a] for b in boxes) + 20 for a in range(3)]
    mid = [(lo[a] + hi[a]) / 2 for a in range(3)]
    points = [[x, y, z] for z in (lo[2], hi[2]) for y in (lo[1], hi[1]) for x in (lo[0], hi[0])]
    points += [[mid[0], lo[1], mid[2]], [mid[0], hi[1], mid[2]], [lo[0], mid[1], mid[2]], [hi[0], mid[1], mid[2]]]
    return [(f"G{i + 1:02d}", p) for i, p in enumerate(points)]


def write_array(rows, boxes, folder):
    sensors = sensors_around(boxes)
    with open(os.path.join(folder, "powerhouse_sensors.csv"), "w", newline="\n") as f:
        f.write("name,easting (m),northing (m),depth (m)\n")
        for name, p in sensors:
            f.write(f"{name},{p[0]:.3f},{p[1]:.3f},{-p[2]:.3f}\n")
    with open(os.path.join(folder, "powerhouse_rays.csv"), "w", newline="\n") as f:
        f.write("event_id,source_x,source_y,source_z,receiver_x,receiver_y,receiver_z,sensor,travel_time (s)\n")
        for i in range(0, len(rows), 25):
            p = rows[i][1]
            nearest = sorted(sensors, key=lambda s: math.dist(p, s[1]))[:3]
            for name, q in nearest:
                f.write(f"{i + 1},{p[0]:.3f},{p[1]:.3f},{p[2]:.3f},{q[0]:.3f},{q[1]:.3f},{q[2]:.3f},{name},"
                        f"{math.dist(p, q) / 5600.0:.6f}\n")
    # Events counted within 8 m of each lattice point, through 8 m buckets.
    cell = 8.0
    buckets = {}
    for _, p, _, _ in rows:
        buckets.setdefault(tuple(math.floor(p[a] / cell) for a in range(3)), []).append(p)

    def events_near(q):
        key = [math.floor(q[a] / cell) for a in range(3)]
        n = 0
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for p in buckets.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                        n += math.dist(p, q) <= cell
        return n

    lo = [-15.0, -25.0, -15.0]
    counts = [19, 17, 13]  # 5 m apart: the powerhouse's volume grid and more
    lattice = [[lo[0] + 5 * i, lo[1] + 5 * j, lo[2] + 5 * k]
               for k in range(counts[2]) for j in range(counts[1]) for i in range(counts[0])]
    near = [events_near(q) for q in lattice]
    densest = max(near)
    with open(os.path.join(folder, "powerhouse_velocity.csv"), "w", newline="\n") as f:
        f.write("x,y,z,velocity (m/s),confidence\n")
        for q, n in zip(lattice, near):
            cluster = n / densest
            if inside_any(q, boxes):
                velocity = confidence = "NaN"
            else:
                wall = min(distance_to_box(q, b[0], b[1]) for b in boxes)
                velocity = f"{5800 - 900 * cluster - 300 * math.exp(-wall / 5):.1f}"
                sensor = min(math.dist(q, s[1]) for s in sensors)
                confidence = f"{math.exp(-(sensor / 45) ** 2) * (1 - cluster / 3):.4f}"
            f.write(f"{q[0]:.1f},{q[1]:.1f},{q[2]:.1f},{velocity},{confidence}\n")
    print(f"{folder}: {len(sensors)} sensors, {3 * len(range(0, len(rows), 25))} rays, "
          f"{len(lattice)} velocity grid points (events within 8 m: up to {densest})")


def write_level_plan(boxes, path):
    """An R12 DXF: one closed POLYLINE per opening's outline, an open one for the drift."""
    def polyline(layer, points, closed):
        text = f"0\nPOLYLINE\n8\n{layer}\n66\n1\n70\n{1 if closed else 0}\n10\n0.0\n20\n0.0\n30\n0.0\n"
        for x, y in points:
            text += f"0\nVERTEX\n8\n{layer}\n10\n{x:.3f}\n20\n{y:.3f}\n30\n0.0\n"
        return text + f"0\nSEQEND\n8\n{layer}\n"

    text = "0\nSECTION\n2\nENTITIES\n"
    for lo, hi, _ in boxes:
        text += polyline("OPENINGS", [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])], True)
    gallery = next(b for b in boxes if b[2] == "gallery")
    middle = (gallery[0][1] + gallery[1][1]) / 2
    text += polyline("DRIFTS", [(gallery[1][0], middle - 2), (gallery[1][0] + 20, middle - 2)], False)
    text += polyline("DRIFTS", [(gallery[1][0], middle + 2), (gallery[1][0] + 20, middle + 2)], False)
    with open(path, "w", newline="\n") as f:
        f.write(text + "0\nENDSEC\n0\nEOF\n")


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
    write_array(rows, boxes, os.path.dirname(OUT))
    write_level_plan(boxes, os.path.join(os.path.dirname(OUT), "powerhouse_level_10.dxf"))
    print(f"{OUT}: {len(rows)} events from {time.strftime('%Y-%m-%d', time.gmtime(rows[0][0]))} "
          f"to {time.strftime('%Y-%m-%d', time.gmtime(rows[-1][0]))}, openings {[b[2] for b in boxes]}")


if __name__ == "__main__":
    main()
