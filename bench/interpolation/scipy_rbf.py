#!/usr/bin/env python3
"""SciPy's peer of the localized multiquadric, for bench_interpolation.

usage: scipy_rbf.py POINTS.csv N EPSILON
Reads x,y,z,value rows, interpolates onto the N^3 grid over [0,1]^3 with
RBFInterpolator(kernel='multiquadric', neighbors=50, epsilon=EPSILON,
degree=1) and prints "seconds rms peak_mb" (RMS against Franke's 3D
function, the same formula as the C++ side)."""
import resource
import sys
import time

import numpy as np
from scipy.interpolate import RBFInterpolator


def franke3d(p):
    x, y, z = 9 * p[:, 0], 9 * p[:, 1], 9 * p[:, 2]
    return (0.75 * np.exp(-((x - 2) ** 2 + (y - 2) ** 2 + (z - 2) ** 2) / 4)
            + 0.75 * np.exp(-(x + 1) ** 2 / 49 - (y + 1) / 10 - (z + 1) / 10)
            + 0.5 * np.exp(-((x - 7) ** 2 + (y - 3) ** 2 + (z - 5) ** 2) / 4)
            - 0.2 * np.exp(-(x - 4) ** 2 - (y - 7) ** 2 - (z - 5) ** 2))


def main():
    data = np.loadtxt(sys.argv[1], delimiter=",")
    n = int(sys.argv[2])
    epsilon = float(sys.argv[3])
    axis = np.linspace(0.0, 1.0, n)
    grid = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.perf_counter()
    rbf = RBFInterpolator(data[:, :3], data[:, 3], kernel="multiquadric", neighbors=50, epsilon=epsilon, degree=1)
    values = rbf(grid)
    seconds = time.perf_counter() - start
    peak_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024.0
    rms = float(np.sqrt(np.mean((values - franke3d(grid)) ** 2)))
    print(f"{seconds:.3f} {rms:.6e} {peak_mb:.1f}")


if __name__ == "__main__":
    main()
