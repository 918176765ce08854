"""Band plots that keep the true values: the .vtp files `adit viz` writes
for wall contours and a cutting plane, in discrete bands, probed with VTK
(python3-vtk9) against the results `adit solve` wrote for the same model.
Each vertex's "sigma1" must be the stress there (the walls' own value, or
the grid's interpolated one), not its band's middle value, and the band
goes in the separate cell array "sigma1_band" with the levels in the field
data "sigma1_band_levels".

usage: true_values_test.py ADIT MODEL WORK_DIR
"""
import os
import shutil
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "support"))
from vtk_test_support import check, finish, read, run  # noqa: E402


def probe(source, points, tolerance):
    """The source's point data interpolated at the polydata's points."""
    f = vtk.vtkProbeFilter()
    f.SetInputData(points)
    f.SetSourceData(source)
    f.SetTolerance(tolerance)
    f.ComputeToleranceOff()
    f.Update()
    out = f.GetOutput()
    return vtk_to_numpy(out.GetPointData().GetArray("sigma1")), \
        vtk_to_numpy(out.GetPointData().GetArray(f.GetValidPointMaskArrayName()))


def on_surface(surface, points):
    """The surface's point sigma1 interpolated at each point (linear on its
    nearest triangle) and the distance to that triangle."""
    locator = vtk.vtkCellLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    source = vtk_to_numpy(surface.GetPointData().GetArray("sigma1"))
    values, distances = np.empty(points.GetNumberOfPoints()), np.empty(points.GetNumberOfPoints())
    closest, weights = [0.0, 0.0, 0.0], [0.0] * 8
    cell_id, sub_id, dist2, pcoords = vtk.reference(0), vtk.reference(0), vtk.reference(0.0), [0.0, 0.0, 0.0]
    for v in range(points.GetNumberOfPoints()):
        p = points.GetPoint(v)
        locator.FindClosestPoint(p, closest, cell_id, sub_id, dist2)
        cell = surface.GetCell(cell_id.get())
        cell.EvaluatePosition(p, closest, sub_id, pcoords, dist2, weights)
        ids = [cell.GetPointId(c) for c in range(cell.GetNumberOfPoints())]
        values[v] = sum(weights[c] * source[ids[c]] for c in range(len(ids)))
        distances[v] = np.sqrt(dist2.get())
    return values, distances


def check_bands(poly, what, count):
    """Every triangle lies in the band its sigma1_band names."""
    levels_array = poly.GetFieldData().GetArray("sigma1_band_levels")
    check(levels_array is not None, f"{what}: no field data sigma1_band_levels")
    band_array = poly.GetCellData().GetArray("sigma1_band")
    check(band_array is not None, f"{what}: no cell array sigma1_band")
    if levels_array is None or band_array is None:
        return
    levels = vtk_to_numpy(levels_array)
    check(len(levels) == count + 1, f"{what}: {len(levels)} levels for {count} bands")
    band = vtk_to_numpy(band_array)
    values = vtk_to_numpy(poly.GetPointData().GetArray("sigma1"))
    polys = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    first = poly.GetNumberOfLines()  # cell data: lines first, then polys
    tri_band = band[first:first + len(polys)]
    check(np.all((tri_band >= 0) & (tri_band < count)), f"{what}: a triangle without a band")
    lo = levels[np.clip(tri_band, 0, count - 1)]
    hi = levels[np.clip(tri_band, 0, count - 1) + 1]
    width = levels[-1] - levels[0]
    corner = values[polys]
    inner = tri_band[:, None] > 0
    outer = tri_band[:, None] < count - 1
    below = (corner < lo[:, None] - 1e-5 * width) & inner
    above = (corner > hi[:, None] + 1e-5 * width) & outer
    check(not below.any() and not above.any(),
          f"{what}: {int(below.any(axis=1).sum() + above.any(axis=1).sum())} triangles reach outside their band")
    # The bands are not the values: many more distinct values than bands
    # and levels (the sphere's symmetry repeats each value up to 8 times).
    distinct = len(np.unique(corner))
    check(distinct > 4 * (count + 1), f"{what}: only {distinct} distinct sigma1 values for {count} bands")


def main():
    adit, model, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    results = os.path.join(work, "results")
    run(adit, "solve", model, "--out", results)
    walls = read(os.path.join(results, "walls.vtu"))

    # Wall contours in 8 bands: every vertex holds the wall stress itself,
    # the walls' own vertices and the points where a band edge splits a
    # triangle alike (linear between the wall's vertices, as the probe).
    walls_vtp = os.path.join(work, "walls.vtp")
    run(adit, "viz", "adit.visualizer.wall_contours", "--input", results, "--param", "field=sigma1",
        "--param", "count=8", "--param", "lines=true", "-o", walls_vtp)
    poly = read(walls_vtp)
    values = vtk_to_numpy(poly.GetPointData().GetArray("sigma1"))
    expected, distance = on_surface(walls, poly)
    check(distance.max() < 1e-9, f"walls: a vertex of the .vtp lies {distance.max():.3g} m off the walls")
    scale = np.abs(expected).max()
    error = np.abs(values - expected).max()
    print(f"walls: {poly.GetNumberOfPoints()} vertices, largest |sigma1 - wall value| {error:.3g} MPa"
          f" of {scale:.3g} MPa")
    check(error <= 1e-5 * scale, f"walls: sigma1 differs from the wall value by up to {error:.3g} MPa")
    # The walls' own vertices are in the file with exactly their values.
    locator = vtk.vtkPointLocator()
    locator.SetDataSet(poly)
    locator.BuildLocator()
    wall_values = vtk_to_numpy(walls.GetPointData().GetArray("sigma1"))
    worst = 0.0
    for v in range(walls.GetNumberOfPoints()):
        p = walls.GetPoint(v)
        nearest = locator.FindClosestPoint(p)
        check(np.linalg.norm(np.subtract(poly.GetPoint(nearest), p)) < 1e-9, f"walls: vertex {v} missing")
        worst = max(worst, abs(values[nearest] - wall_values[v]))
    check(worst <= 1e-5 * scale, f"walls: a wall vertex's sigma1 is off by {worst:.3g} MPa")
    check_bands(poly, "walls", 8)

    # A cutting plane through the opening, read from the grid: the vertices
    # of the plane's own mesh hold the stress there, close to ParaView's
    # trilinear probe of the grid (the plane's sampler may differ from it
    # next to the opening), where a band's middle would be off by up to half
    # a band (1/12 of the range) and by a quarter band in the median. Points where a band edge splits a triangle
    # hold their level, linear along the plane's edge: left out.
    plane_vtp = os.path.join(work, "plane.vtp")
    run(adit, "viz", "adit.visualizer.cutting_plane", "--input", os.path.join(results, "box.vti"),
        "--param", "field=sigma1", "--param", "orientation=north-south", "--param", "positions=0.35",
        "--param", "count=6", "-o", plane_vtp)
    plane = read(plane_vtp)
    values = vtk_to_numpy(plane.GetPointData().GetArray("sigma1"))
    expected, valid = probe(read(os.path.join(results, "box.vti")), plane, 1e-6)
    levels = vtk_to_numpy(plane.GetFieldData().GetArray("sigma1_band_levels")).astype(np.float32)
    known = (valid == 1) & np.isfinite(expected) & ~np.isin(values, levels)
    check(known.sum() > plane.GetNumberOfPoints() // 4,
          f"plane: only {known.sum()} of {plane.GetNumberOfPoints()} vertices probe the grid")
    span = float(levels[-1] - levels[0])
    error = np.abs(values - expected)[known]
    print(f"plane: {plane.GetNumberOfPoints()} vertices, {known.sum()} of the plane's mesh in grid cells clear"
          f" of the opening: |sigma1 - grid probe| median {np.median(error):.3g}, largest {error.max():.3g} MPa"
          f" of a {span:.3g} MPa range")
    check(np.median(error) <= 1e-4 * span, f"plane: sigma1 differs from the grid's value by {np.median(error):.3g} MPa (median)")
    check(error.max() <= 0.05 * span, f"plane: sigma1 differs from the grid's value by up to {error.max():.3g} MPa")
    check_bands(plane, "plane", 6)

    finish()
    print("all checks passed")


main()
