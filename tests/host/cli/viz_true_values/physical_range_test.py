"""Values extrapolated next to the openings stay physical: cutting planes
through the powerhouse grid, read by VTK (python3-vtk9), never show a
strength factor below 0 (it showed -0.27 where the grid's own values were
extrapolated linearly into the caverns), and sigma1 >= sigma2 >= sigma3 and
max_shear >= 0 at every vertex of planes that share their mesh.

usage: physical_range_test.py ADIT MODEL WORK_DIR
"""
import os
import shutil
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "support"))
from vtk_test_support import check, finish, run  # noqa: E402


# Planes through the caverns, where the old extrapolation went negative.
PLANES = [("east-west", "0"), ("plan", "10"), ("north-south", "30"), ("plan", "0")]


def plane(adit, grid, field, orientation, position, out):
    run(adit, "viz", "adit.visualizer.cutting_plane", "--input", grid, "--param", f"field={field}",
        "--param", f"orientation={orientation}", "--param", f"positions={position}", "--param", "mode=smooth",
        "--param", "evaluation=grid", "-o", out)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    data = reader.GetOutput()
    return vtk_to_numpy(data.GetPoints().GetData()), vtk_to_numpy(data.GetPointData().GetArray(field))


def main():
    adit, model, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    results = os.path.join(work, "results")
    run(adit, "solve", model, "--out", results)
    grid = os.path.join(results, "volume.vti")
    lowest = np.inf
    for orientation, position in PLANES:
        where = f"{orientation} plane at {position}"
        out = os.path.join(work, f"{orientation}_{position}")
        _, factor = plane(adit, grid, "strength_factor", orientation, position, out + "_sf.vtp")
        lowest = min(lowest, factor.min())
        check(factor.min() >= 0, f"{where}: strength factor down to {factor.min():.3g}")
        points = {}
        values = {}
        for field in ("sigma1", "sigma2", "sigma3", "max_shear"):
            points[field], values[field] = plane(adit, grid, field, orientation, position, f"{out}_{field}.vtp")
        same = all(np.array_equal(points["sigma1"], points[f]) for f in values)
        check(same, f"{where}: the planes of different fields have different meshes")
        if same:
            check(np.all(values["sigma1"] >= values["sigma2"] - 1e-4), f"{where}: sigma1 < sigma2 at a vertex")
            check(np.all(values["sigma2"] >= values["sigma3"] - 1e-4), f"{where}: sigma2 < sigma3 at a vertex")
            check(values["max_shear"].min() >= 0, f"{where}: max_shear down to {values['max_shear'].min():.3g}")
    print(f"lowest strength factor on {len(PLANES)} planes: {lowest:.3g}")
    finish()
    print("all checks passed")


main()
