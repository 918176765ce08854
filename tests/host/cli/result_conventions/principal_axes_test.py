"""One convention for principal stresses in every file `adit solve` writes
(docs/architecture.md, "Signs and frames"): sigma1 >= sigma2 >= sigma3, the
direction triad right-handed (e3 = e1 x e2), sigma1 and sigma2 pointing
down (a horizontal one north, or east along x), and R diag(s) R^T equal to
the stress tensor, on the walls (the solver's results) and on the grids
(the host's) alike. The sphere model is solved twice: with its own far field,
whose axes are horizontal and vertical (the tie rules), and with a general
one.

usage: principal_axes_test.py ADIT MODEL WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "support"))
from vtk_test_support import check, failures, finish, read  # noqa: E402

HORIZONTAL = 1e-12


def check_triads(data, what):
    pd = data.GetPointData()
    arrays = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    stress = arrays["stress"]
    rock = np.all(np.isfinite(stress), axis=1)
    if "inside_opening" in arrays:
        rock &= arrays["inside_opening"] == 0
    s = [arrays[f"sigma{k}"][rock] for k in (1, 2, 3)]
    e = [arrays[f"sigma{k}_direction"][rock] for k in (1, 2, 3)]
    t = stress[rock]
    n = int(rock.sum())
    check(n > 100, f"{what}: only {n} points in rock")
    check(np.all(s[0] >= s[1]) and np.all(s[1] >= s[2]), f"{what}: principal stresses out of order")
    handed = np.einsum("ij,ij->i", np.cross(e[0], e[1]), e[2])
    right = int((handed > 1 - 1e-9).sum())
    print(f"{what}: {n} points, {100.0 * right / n:.1f}% right-handed triads")
    check(right == n, f"{what}: {n - right} of {n} triads are not right-handed")
    for k in (0, 1):
        x, y, z = e[k][:, 0], e[k][:, 1], e[k][:, 2]
        level = np.abs(z) <= HORIZONTAL
        ok = (z < -HORIZONTAL) | (level & (y > HORIZONTAL)) | (level & (np.abs(y) <= HORIZONTAL) & (x > 0))
        check(ok.all(), f"{what}: {int((~ok).sum())} sigma{k + 1} directions break the sign rule")
    # Symmetric tensors in VTK's order xx, yy, zz, xy, yz, xz.
    rebuilt = sum(s[k][:, None, None] * e[k][:, :, None] * e[k][:, None, :] for k in range(3))
    full = np.stack([t[:, [0, 3, 5]], t[:, [3, 1, 4]], t[:, [5, 4, 2]]], axis=1)
    scale = np.abs(full).max(axis=(1, 2))
    error = (np.abs(rebuilt - full).max(axis=(1, 2)) / scale).max()
    print(f"{what}: R diag(s) R^T rebuilds the tensor to {error:.2g} of its largest entry")
    check(error <= 1e-12, f"{what}: the eigen-decomposition rebuilds the tensor only to {error:.2g}")
    for k in (1, 2, 3):
        name = f"sigma{k}_plunge"
        if name in arrays:
            check(np.all(arrays[name][rock] >= 0) and np.all(arrays[name][rock] <= 90), f"{what}: {name} outside [0, 90]")


def solve_and_check(adit, model, out, label):
    result = subprocess.run([adit, "solve", model, "--out", out], capture_output=True, text=True)
    if result.returncode != 0:
        print(result.stdout, result.stderr)
        sys.exit(f"adit solve {model} failed with exit code {result.returncode}")
    check_triads(read(os.path.join(out, "walls.vtu")), f"{label} walls")
    check_triads(read(os.path.join(out, "box.vti")), f"{label} grid")


def main():
    adit, model, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    solve_and_check(adit, model, os.path.join(work, "own"), "axis-aligned field:")
    # The same opening in a general far field (the model makes the axes
    # exactly perpendicular, keeping sigma1's).
    with open(model) as f:
        general = json.load(f)
    folder = os.path.dirname(os.path.abspath(model))
    for e in general["excavations"]:
        e["surface"] = os.path.join(folder, e["surface"])
    general["field_stress"] = {"sigma1": {"magnitude": 30.0, "trend": 35.0, "plunge": 20.0},
                               "sigma2": {"magnitude": 20.0, "trend": 125.0, "plunge": 0.0},
                               "sigma3": {"magnitude": 12.0, "trend": 215.0, "plunge": 70.0}}
    general["grids"] = [g for g in general["grids"] if g["name"] == "box"]
    path = os.path.join(work, "general.adit")
    with open(path, "w") as f:
        json.dump(general, f)
    solve_and_check(adit, path, os.path.join(work, "general"), "general field:")
    finish()
    print("all checks passed")


main()
