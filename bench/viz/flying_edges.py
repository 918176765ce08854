#!/usr/bin/env python3
"""Times VTK's vtkFlyingEdges3D on a raw float32 volume (x fastest), single
threaded, for bench_viz's side-by-side figure.

usage: flying_edges.py FILE NX NY NZ ISO  -> prints "ms triangles"
"""
import sys
import time

import vtk


def main():
    path, nx, ny, nz, iso = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
    vtk.vtkSMPTools.SetBackend("Sequential")
    vtk.vtkSMPTools.Initialize(1)
    reader = vtk.vtkImageReader()
    reader.SetFileName(path)
    reader.SetDataScalarTypeToFloat()
    reader.SetDataByteOrderToLittleEndian()
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, nx - 1, 0, ny - 1, 0, nz - 1)
    reader.SetNumberOfScalarComponents(1)
    reader.Update()
    image = reader.GetOutput()
    best = float("inf")
    triangles = 0
    for _ in range(5):
        fe = vtk.vtkFlyingEdges3D()
        fe.SetInputData(image)
        fe.SetValue(0, iso)
        fe.ComputeNormalsOn()
        fe.ComputeGradientsOff()
        fe.ComputeScalarsOff()
        t0 = time.perf_counter()
        fe.Update()
        best = min(best, (time.perf_counter() - t0) * 1000)
        triangles = fe.GetOutput().GetNumberOfCells()
    print(f"{best:.2f} {triangles}")


if __name__ == "__main__":
    main()
