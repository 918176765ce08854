"""A CSV grid written back by Adit, checked by VTK: grid points of a linear
velocity field at mine coordinates (CSV) interpolated by `adit interpolate`
(Delaunay linear, exact for linear fields) onto the same lattice as .vti,
read with VTK's vtkXMLImageDataReader (errors captured) and probed with
vtkProbeFilter at points between the nodes: VTK's trilinear value there is
the linear field itself, so a misplaced origin, spacing or node order shows.

usage: vtk_probe_test.py ADIT OUT_DIR
"""
import itertools
import os
import shutil
import subprocess
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "support"))
from vtk_test_support import check, finish  # noqa: E402


def velocity(x, y, z):
    return 5000.0 + 2.0 * (x - 500000.0) + 3.0 * (y - 6000000.0) - 4.0 * (z + 800.0)


adit, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
with open(os.path.join(out, "grid.csv"), "w") as f:
    f.write("x,y,z,velocity\n")
    for k, j, i in itertools.product(range(4), range(5), range(6)):
        x, y, z = 500000.0 + 10 * i, 6000000.0 + 8 * j, -800.0 + 5 * k
        f.write(f"{x},{y},{z},{velocity(x, y, z)}\n")
run = subprocess.run([adit, "interpolate", "grid.csv", "--field", "velocity", "--plugin",
                      "adit.interpolator.delaunay_linear", "--grid", "500000,6000000,-800,50,32,15,5,4,3",
                      "-o", "velocity.vti"], cwd=out, capture_output=True, text=True, timeout=120)
if run.returncode != 0:
    print("FAIL: adit interpolate exit", run.returncode, run.stderr)
    sys.exit(1)

log = vtk.vtkStringOutputWindow()
vtk.vtkOutputWindow.SetInstance(log)
reader = vtk.vtkXMLImageDataReader()
reader.SetFileName(os.path.join(out, "velocity.vti"))
reader.Update()
check(not log.GetOutput().strip(), "VTK reader: " + log.GetOutput())
image = reader.GetOutput()
check(image.GetDimensions() == (6, 5, 4), f"dimensions {image.GetDimensions()}")

probe_points = vtk.vtkPoints()
probe_points.SetDataTypeToDouble()  # float32 points are 0.5 m apart at 6e6 m
wanted = []
for x, y, z in [(500003.7, 6000001.25, -799.0), (500049.0, 6000031.0, -785.5), (500025.0, 6000016.0, -792.5),
                (500012.5, 6000027.9, -786.1)]:
    probe_points.InsertNextPoint(x, y, z)
    wanted.append(velocity(x, y, z))
cloud = vtk.vtkPolyData()
cloud.SetPoints(probe_points)
probe = vtk.vtkProbeFilter()
probe.SetInputData(cloud)
probe.SetSourceData(image)
probe.Update()
result = probe.GetOutput()
valid = vtk_to_numpy(result.GetPointData().GetArray(probe.GetValidPointMaskArrayName()))
values = vtk_to_numpy(result.GetPointData().GetArray("velocity"))
for n, want in enumerate(wanted):
    check(valid[n] == 1 and abs(values[n] - want) <= 1e-6,
          f"probe {n}: valid {valid[n]}, {values[n]} m/s, expected {want}")

finish()
