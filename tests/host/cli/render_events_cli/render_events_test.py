"""adit render with --colour-by, --size-by, --from, --to, --magnitude on the
seismic example's catalogue (assets/examples/powerhouse_events.csv) in a
model of its own (the events alone, so the picture's coloured pixels are
the events').

Truth is independent of Adit: the CSV is read here with the csv module (split
time columns to seconds with calendar.timegm), and the pictures are read
back with VTK's PNG reader. Usage: render_events_test.py ADIT EXAMPLES OUT
"""
import calendar
import csv
import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

adit, examples, out = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
model = os.path.join(out, "events_only.adit")
# The example's settings (units, axes, material, far field) with its
# catalogue as the only content.
settings = json.load(open(os.path.join(examples, "powerhouse_seismic.adit")))
kept = {k: settings[k] for k in ("format", "version", "units", "axes", "material", "field_stress") if k in settings}
kept["datasets"] = [{"name": "events", "file": os.path.join(examples, "powerhouse_events.csv"),
                     "importer": "adit.importer.catalogue_csv",
                     "parameters": {"preset": "auto", "z_positive": "down"}}]
with open(model, "w") as f:
    json.dump(kept, f)
env = dict(os.environ)
env.pop("DISPLAY", None)  # EGL surfaceless: no X needed
failures = []
checks = []


def check(condition, what):
    checks.append(what)
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def render(name, *options):
    picture = os.path.join(out, name + ".png")
    run = subprocess.run([adit, "render", model, "-o", picture, "--view", "plan", "--width", "480",
                          "--height", "320", *options], capture_output=True, text=True, env=env)
    return run, picture


def shown(run):
    m = re.search(r"^events: (\d+) of (\d+) events shown", run.stdout, re.M)
    return (int(m.group(1)), int(m.group(2))) if m else None


def event_pixels(picture):
    """Pixels of strong colour: the plasma-coloured spheres, not the grey
    background, the rock-coloured walls or the white triad."""
    reader = vtkPNGReader()
    reader.SetFileName(picture)
    reader.Update()
    image = reader.GetOutput()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int)
    return int(np.count_nonzero(rgb.max(axis=1) - rgb.min(axis=1) > 90))


rows = list(csv.DictReader(open(os.path.join(examples, "powerhouse_events.csv"))))
times = np.array([calendar.timegm((int(r["Year"]), int(r["Month"]), int(r["Day"]), int(r["Hour"]),
                                   int(r["Minute"]), 0)) + float(r["Second"]) for r in rows])
magnitudes = np.array([float(r["Magnitude"]) for r in rows])
t0 = calendar.timegm((2026, 3, 10, 0, 0, 0))
t1 = calendar.timegm((2026, 3, 20, 12, 0, 0))

run, all_picture = render("all")
check(run.returncode == 0, "all events rendered: " + run.stderr.strip())
check(shown(run) == (len(rows), len(rows)), "every event shown without filters: %s" % (shown(run),))

run, window_picture = render("window", "--from", "2026-03-10", "--to", "2026-03-20T12:00")
expected = int(np.count_nonzero((times >= t0) & (times <= t1)))
check(run.returncode == 0 and shown(run) == (expected, len(rows)),
      "time window shows the %d events in it (adit: %s)" % (expected, shown(run)))

run, range_picture = render("range", "--magnitude", "0,1.5", "--colour-by", "time", "--size-by", "energy")
expected = int(np.count_nonzero((magnitudes >= 0) & (magnitudes <= 1.5)))
check(run.returncode == 0 and shown(run) == (expected, len(rows)),
      "magnitude range shows the %d events in it (adit: %s)" % (expected, shown(run)))
check("coloured by time, sized by energy" in run.stdout, "colour and size attributes reported")

# The seconds form of the window, both filters at once.
run, both = render("both", "--from", str(t0), "--to", str(t1), "--magnitude", "-1,0.5", "--size-by", "none")
expected = int(np.count_nonzero((times >= t0) & (times <= t1) & (magnitudes >= -1) & (magnitudes <= 0.5)))
check(run.returncode == 0 and shown(run) == (expected, len(rows)),
      "window and range together show %d (adit: %s)" % (expected, shown(run)))

full, windowed = event_pixels(all_picture), event_pixels(window_picture)
print("event pixels: all %d, window %d" % (full, windowed))
check(full > 2000, "the events show in the picture")
check(0 < windowed < 0.8 * full, "a narrower window draws fewer events (hidden, not faded)")

run, _ = render("bad_size", "--size-by", "volume")
check(run.returncode == 2 and "--size-by" in run.stderr, "a bad --size-by is a usage error")
run, _ = render("bad_colour", "--colour-by", "depth")
check(run.returncode == 1 and "'depth'" in run.stderr and "magnitude" in run.stderr,
      "a colour attribute the events lack is named, with the ones they have: " + run.stderr.strip())
run, _ = render("bad_time", "--from", "last tuesday")
check(run.returncode == 2 and "--from" in run.stderr, "a time that is not one is refused")
run, _ = render("bad_range", "--magnitude", "2,1")
check(run.returncode == 2 and "MAX is below MIN" in run.stderr, "an upside-down range is refused")

print("%d passed, %d failed" % (len(checks) - len(failures), len(failures)))
sys.exit(1 if failures else 0)
