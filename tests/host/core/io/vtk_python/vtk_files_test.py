"""Adit's VTK files as ParaView sees them: read with VTK's own readers and
filters (python3-vtk9). The grid surrounds a spherical opening (radius 1 m,
hydrostatic far field p = 10 MPa) and holds the exact solution, where
sigma1 = p (1 + a^3 / (2 r^3)).

usage: vtk_files_test.py WRITE_SAMPLES OUT_DIR
"""
import math
import os
import subprocess
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "support"))
from vtk_test_support import check, failures, read  # noqa: E402

RADIUS, PRESSURE, SPACING = 1.0, 10.0, 0.2
# A grid edge between two points outside the sphere dips inside it by at
# most its sagitta, h^2 / (8 a).
CHORD_DIP = SPACING ** 2 / (8 * RADIUS)
HIDDENPOINT = 2  # vtkDataSetAttributes::HIDDENPOINT

def sigma1_at(r):
    return PRESSURE * (1 + 0.5 * (RADIUS / r) ** 3)


def radius_for(sigma1):
    return RADIUS * (0.5 / (sigma1 / PRESSURE - 1)) ** (1 / 3)


def strings(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None:
        return None
    return [array.GetValue(i) for i in range(array.GetNumberOfValues())]


def point_arrays(data):
    pd = data.GetPointData()
    return {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}


def cell_arrays(data):
    cd = data.GetCellData()
    return {cd.GetArrayName(i): vtk_to_numpy(cd.GetArray(i)) for i in range(cd.GetNumberOfArrays())}


def check_field_data(data, path):
    check(strings(data, "stress_unit") == ["MPa"], f"{path}: stress_unit")
    check(strings(data, "length_unit") == ["m"], f"{path}: length_unit")
    check(strings(data, "sign_convention") == ["compression positive"], f"{path}: sign_convention")
    check(strings(data, "model_name") == ["analytic sphere"], f"{path}: model_name")
    check(strings(data, "solver") == ["analytic.sphere"], f"{path}: solver")
    check(strings(data, "solver_settings") == ["radius = 1", "pressure = 10"], f"{path}: solver_settings")
    far = data.GetFieldData().GetArray("far_field_stress")
    check(far is not None and far.GetNumberOfComponents() == 6 and
          list(far.GetTuple(0)) == [PRESSURE] * 3 + [0.0] * 3, f"{path}: far_field_stress")


def same_arrays(a, b, what):
    check(a.keys() == b.keys(), f"{what}: binary and ASCII files hold different arrays")
    for name in a.keys() & b.keys():
        check(np.array_equal(a[name], b[name], equal_nan=True), f"{what}: '{name}' differs between binary and ASCII")


def test_grid(out):
    grids = {e: read(os.path.join(out, f"grid_{e}.vti")) for e in ("binary", "ascii")}
    same_arrays(point_arrays(grids["binary"]), point_arrays(grids["ascii"]), "grid")
    grid = grids["binary"]
    check_field_data(grid, "grid")
    arrays = point_arrays(grid)
    points = np.array([grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())])
    inside = np.linalg.norm(points, axis=1) < RADIUS
    check(inside.sum() > 0, "grid: the sample has points inside the opening")
    check("mask" not in arrays, "grid: the old 'mask' array is still written")
    check(np.array_equal(arrays["inside_opening"] == 1, inside), "grid: inside_opening marks the opening")
    check(np.array_equal(arrays["vtkGhostType"] == HIDDENPOINT, inside), "grid: vtkGhostType hides the opening")
    check(grid.HasAnyBlankPoints(), "grid: VTK sees no blanked points")
    check(all(not grid.IsPointVisible(i) for i in np.flatnonzero(inside)), "grid: a point inside is visible")
    for name in ("stress", "displacement", "sigma1", "sigma3"):
        values = arrays[name].reshape(len(points), -1)
        check(np.isnan(values[inside]).all(), f"grid: '{name}' is not NaN inside the opening")
        check(np.isfinite(values[~inside]).all(), f"grid: '{name}' is not finite outside the opening")

    grid.GetPointData().SetActiveScalars("sigma1")
    for level in (12.0, 14.5):
        contour = vtk.vtkContourFilter()
        contour.SetInputData(grid)
        contour.SetValue(0, level)
        contour.Update()
        surface = contour.GetOutput()
        xyz = vtk_to_numpy(surface.GetPoints().GetData()) if surface.GetNumberOfPoints() else np.zeros((0, 3))
        r = np.linalg.norm(xyz, axis=1)
        finite = r[np.isfinite(r)]
        check(len(finite) > 0, f"contour {level}: empty")
        # With zeros inside the opening a contour would also run just inside
        # the wall. VTK 9.1's contouring of image data does not skip hidden
        # points: an edge to a NaN point gives a NaN point (never drawn).
        check((finite >= RADIUS - CHORD_DIP).all(),
              f"contour {level}: {np.sum(finite < RADIUS - CHORD_DIP)} points inside the opening "
              f"(down to r = {finite.min():.3f} m)")
        expected = radius_for(level)
        check(np.abs(finite - expected).max() < SPACING,
              f"contour {level}: radius {finite.min():.3f}-{finite.max():.3f} m, exact {expected:.3f} m")
    # Away from the wall the whole surface is there: area within 2 %.
    contour = vtk.vtkContourFilter()
    contour.SetInputData(grid)
    contour.SetValue(0, 12.0)
    mass = vtk.vtkMassProperties()
    mass.SetInputConnection(contour.GetOutputPort())
    mass.Update()
    exact = 4 * math.pi * radius_for(12.0) ** 2
    check(abs(mass.GetSurfaceArea() / exact - 1) < 0.02,
          f"contour 12: area {mass.GetSurfaceArea():.2f} m^2, exact {exact:.2f} m^2")

    direction = np.array([0.6, 0.8, 0.0])
    radii = [0.3, 0.7, 0.95, 1.05, 1.3, 2.0]
    probe_points = vtk.vtkPoints()
    for r in radii:
        probe_points.InsertNextPoint(*(r * direction))
    where = vtk.vtkPolyData()
    where.SetPoints(probe_points)
    probe = vtk.vtkProbeFilter()
    probe.SetInputData(where)
    probe.SetSourceData(grid)
    probe.Update()
    probed = point_arrays(probe.GetOutput())
    for n, r in enumerate(radii):
        valid = probed["vtkValidPointMask"][n] == 1
        value = probed["sigma1"][n]
        if r < RADIUS:
            check(not (valid and np.isfinite(value)), f"probe at r = {r} m (inside the opening) gives {value} MPa")
        elif r >= RADIUS + math.sqrt(3) * SPACING:  # the probe's cell is all rock
            check(valid and abs(value / sigma1_at(r) - 1) < 0.02,
                  f"probe at r = {r} m gives {value} MPa, exact {sigma1_at(r):.3f} MPa")


def test_walls(out):
    walls = {e: read(os.path.join(out, f"walls_{e}.vtu")) for e in ("binary", "ascii")}
    same_arrays(point_arrays(walls["binary"]), point_arrays(walls["ascii"]), "walls (points)")
    same_arrays(cell_arrays(walls["binary"]), cell_arrays(walls["ascii"]), "walls (cells)")
    w = walls["binary"]
    check_field_data(w, "walls")
    check(strings(w, "surface_names") == ["spherical chamber"], "walls: surface_names")
    cells = cell_arrays(w)
    check("surface_index" in cells and (cells["surface_index"] == 0).all(), "walls: surface_index")
    check(w.GetNumberOfCells() == 24 * (2 + 2 * 10), "walls: 528 triangles")
    check(np.allclose(point_arrays(w)["sigma1"], 1.5 * PRESSURE), "walls: sigma1")
    b = vtk_to_numpy(walls["binary"].GetPoints().GetData())
    a = vtk_to_numpy(walls["ascii"].GetPoints().GetData())
    check(np.array_equal(a, b), "walls: binary and ASCII points differ")


def test_polydata(out):
    planes = {e: read(os.path.join(out, f"plane_{e}.vtp")) for e in ("binary", "ascii")}
    same_arrays(point_arrays(planes["binary"]), point_arrays(planes["ascii"]), "plane")
    p = planes["binary"]
    check_field_data(p, "plane")
    check(strings(p, "scalar_unit") == ["MPa"], "plane: scalar_unit")
    check(strings(p, "part_names") == ["triangle mesh 0"], "plane: part_names")
    check(np.allclose(point_arrays(p)["sigma1"], [15, 10.625, 10.2, 10.9]), "plane: sigma1")


def main():
    writer, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    subprocess.run([writer, out], check=True)
    test_grid(out)
    test_walls(out)
    test_polydata(out)
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
