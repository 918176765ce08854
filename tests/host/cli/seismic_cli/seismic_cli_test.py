"""`adit import` and `adit density` of event catalogues end to end, the
written .vti read with VTK's own reader (python3-vtk9) and checked against
NumPy: the count method against numpy.histogramdd, totals (sum of density x
cell volume) against the number and energy of the events inside, the time
and magnitude filters, and the ToC2ME catalogue when /work/shared has it.

usage: seismic_cli_test.py ADIT OUT_DIR
"""
import calendar
import json
import math
import os
import subprocess
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

ADIT, OUT = sys.argv[1], sys.argv[2]
TOC2ME = "/work/shared/data/seismic/ToC2ME-Eaton2018/Catalog_Eaton2018_SRL.csv"
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def adit(*args):
    env = dict(os.environ, XDG_DATA_HOME=os.path.join(OUT, "no-user-plugins"), ADIT_PLUGIN_PATH="")
    run = subprocess.run([ADIT, *args], capture_output=True, text=True, env=env)
    if run.returncode != 0:
        print("adit", " ".join(args), "exited", run.returncode, run.stderr)
    return run


def read_vti(path):
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK reports an error")
    return reader.GetOutput()


def density_of(image, name):
    array = image.GetPointData().GetArray(name)
    check(array is not None, f"no point array {name}")
    # x fastest, as VTK stores image points
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(array).reshape(nz, ny, nx).transpose(2, 1, 0)


def settings(image):
    out = {}
    fd = image.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        out[a.GetName()] = [a.GetValue(k) for k in range(a.GetNumberOfValues())]
    return out


# ---------------------------------------------------------------- a synthetic catalogue
os.makedirs(OUT, exist_ok=True)
rng = np.random.default_rng(20261216)
N = 3000
ORIGIN = np.array([484000.0, 6023000.0, -3700.0])  # the grid's corner; depth 3700 m
xyz = ORIGIN + rng.uniform(-10, 210, size=(N, 3))  # the grid is 200 m: some events fall outside
magnitude = np.round(rng.uniform(-1.5, 1.5, N), 2)
start = calendar.timegm((2016, 10, 26, 0, 0, 0))
seconds = np.sort(rng.uniform(0, 20 * 86400, N))
csv = os.path.join(OUT, "events.csv")
with open(csv, "w") as f:
    f.write("EventID,Year,Month,Day,Hour,minute,second,Easting (m),Northing (m),TVD (m),MW,SNR\n")
    for i in range(N):
        t = start + seconds[i]
        g = __import__("time").gmtime(math.floor(t))
        snr = "NaN" if i % 7 == 0 else f"{i % 13}"
        f.write(f"{i + 1},{g.tm_year},{g.tm_mon},{g.tm_mday},{g.tm_hour},{g.tm_min},{t - math.floor(t) + g.tm_sec:.3f},"
                f"{xyz[i, 0]:.3f},{xyz[i, 1]:.3f},{-xyz[i, 2]:.3f},{magnitude[i]:.2f},{snr}\n")
    f.write(f"{N + 1},2016,10,27,1,1,1,NaN,6023100,3600,0.5,1\n")  # no usable coordinates: skipped
xyz = np.round(xyz, 3)
times = start + np.floor(seconds) + np.round(seconds - np.floor(seconds), 3)

# ---------------------------------------------------------------- adit import
run = adit("import", csv, "--json")
check(run.returncode == 0, "adit import exits 0")
report = json.loads(run.stdout)
events = report["point_sets"][0]
check(events["points"] == N, f"import: {events['points']} events, expected {N}")
check(report["skipped_rows"] == 1, f"import: skipped_rows {report['skipped_rows']}")
check(events["nan_counts"].get("SNR") == len(range(0, N, 7)), f"import: NaN counts {events['nan_counts']}")
check(abs(events["time_span"]["first_s"] - times.min()) < 2e-3, "import: first origin time")
check(abs(events["time_span"]["last_s"] - times.max()) < 2e-3, "import: last origin time")
check(events["magnitude_range"] == [magnitude.min(), magnitude.max()], f"import: magnitudes {events['magnitude_range']}")
check("z <- -'TVD (m)' (depth positive down)" in report["column_mapping"], "import: mapping " + report["column_mapping"])
text = adit("import", csv).stdout
check("origin times 2016-10-26T" in text and "skipped rows: 1" in text and "SNR " in text, "import text:\n" + text)

# ---------------------------------------------------------------- adit density
CELLS, SIZE = (20, 16, 10), (200.0, 200.0, 200.0)
grid = ",".join(str(v) for v in [*ORIGIN, *SIZE, *CELLS])
volume = np.prod(np.array(SIZE) / np.array(CELLS))
edges = [ORIGIN[a] + np.linspace(0, SIZE[a], CELLS[a] + 1) for a in range(3)]
inside = np.all((xyz >= ORIGIN) & (xyz <= ORIGIN + SIZE), axis=1)
histogram, _ = np.histogramdd(xyz, bins=edges)  # numpy closes the last bin on the right, as Adit does
check(histogram.sum() == inside.sum(), "the reference histogram holds every event inside")

out = os.path.join(OUT, "count.vti")
run = adit("density", csv, "--grid", grid, "--method", "count", "-o", out)
check(run.returncode == 0, "adit density count exits 0")
check(f"outside the grid {N - inside.sum()}" in run.stdout, "density reports the events outside: " + run.stdout)
image = read_vti(out)
check(image.GetDimensions() == CELLS, f"count: dimensions {image.GetDimensions()}")
check(np.allclose(image.GetOrigin(), ORIGIN + np.array(SIZE) / np.array(CELLS) / 2, atol=1e-6), "count: cell centres")
count = density_of(image, "event_density")
check(np.allclose(count * volume, histogram, atol=1e-9), "count: each cell holds numpy's histogram / volume")
check(abs(count.sum() * volume - inside.sum()) < 1e-6, "count: total equals the events inside")

out = os.path.join(OUT, "distribute.vti")
check(adit("density", csv, "--grid", grid, "--method", "distribute", "-o", out).returncode == 0, "distribute runs")
image = read_vti(out)
check(image.GetDimensions() == tuple(c + 1 for c in CELLS), f"distribute: dimensions {image.GetDimensions()}")
distribute = density_of(image, "event_density")
check(abs(distribute.sum() * volume - inside.sum()) < 1e-6,
      f"distribute: total {distribute.sum() * volume} equals the {inside.sum()} events inside")
check("1/m^3" in str(settings(image)), "the file states the unit 1/m^3")

energy = 10 ** (1.5 * magnitude + 4.8)
out = os.path.join(OUT, "energy.vti")
check(adit("density", csv, "--grid", grid, "--method", "distribute", "--energy",
           "--param", "energy_from_magnitude=true", "-o", out).returncode == 0, "energy density runs")
image = read_vti(out)
total = density_of(image, "energy_density").sum() * volume
check(abs(total - energy[inside].sum()) < 1e-9 * energy[inside].sum(), f"energy: total {total} J")

# the time window and magnitude range
t0, t1 = start + 5 * 86400, start + 9 * 86400
window = inside & (times >= t0) & (times <= t1) & (magnitude >= -0.5) & (magnitude <= 1.0)
out = os.path.join(OUT, "window.vti")
check(adit("density", csv, "--grid", grid, "--method", "count", "--from", "2016-10-31", "--to", "2016-11-04T00:00:00",
           "--magnitude", "-0.5,1.0", "-o", out).returncode == 0, "filtered density runs")
total = density_of(read_vti(out), "event_density").sum() * volume
check(abs(total - window.sum()) < 1e-6, f"filters: total {total}, expected {window.sum()}")

# usage errors
check(adit("density", csv, "--grid", "0,0,0,10,0,10,2,0,2", "-o", out).returncode == 2, "a flat grid is refused")
check(adit("density", csv, "--grid", grid, "--method", "kriging", "-o", out).returncode == 2, "an unknown method")
check(adit("density", csv, "--grid", grid, "--from", "soon", "-o", out).returncode == 2, "a bad time")

# ---------------------------------------------------------------- the ToC2ME catalogue
if os.path.exists(TOC2ME):
    rows = np.genfromtxt(TOC2ME, delimiter=",", skip_header=1)
    report = json.loads(adit("import", TOC2ME, "--json").stdout)
    events = report["point_sets"][0]
    check(events["points"] == len(rows) == 4083, f"ToC2ME import: {events['points']} events")
    first = min(calendar.timegm(tuple(int(v) for v in r[1:6]) + (0,)) + r[6] for r in rows)
    check(abs(events["time_span"]["first_s"] - first) < 1e-3, "ToC2ME import: first origin time")
    check(events["magnitude_range"] == [rows[:, 10].min(), rows[:, 10].max()], "ToC2ME import: magnitudes")
    check(events["nan_counts"].get("MWBB") == int(np.isnan(rows[:, 11]).sum()), "ToC2ME import: NaN count of MWBB")
    e, n, tvd = rows[:, 7], rows[:, 8], rows[:, 9]
    lo = np.array([e.min() - 50, n.min() - 50, -tvd.max() - 50])
    size = np.array([e.max() - e.min() + 100, n.max() - n.min() + 100, tvd.max() - tvd.min() + 100])
    grid = ",".join(f"{v:.3f}" for v in [*lo, *size]) + ",128,128,128"
    volume = np.prod(np.round(size, 3) / 128)
    for method in ("count", "distribute"):
        out = os.path.join(OUT, f"toc2me-{method}.vti")
        run = adit("density", TOC2ME, "--grid", grid, "--method", method, "-o", out)
        check(run.returncode == 0, f"ToC2ME {method} runs")
        total = density_of(read_vti(out), "event_density").sum() * volume
        check(abs(total - 4083) < 1e-6, f"ToC2ME {method}: total {total}, expected 4083")
else:
    print("skipped the ToC2ME part:", TOC2ME, "is absent")

if failures:
    print(len(failures), "failures")
    sys.exit(1)
print("all checks passed")
