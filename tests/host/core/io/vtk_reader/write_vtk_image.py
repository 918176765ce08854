"""Writes images at mine coordinates with VTK's own writer (python3-vtk9)
in every data mode VTK has: velocity = 5000.125 + 10 i + 100 j + 1000 k
and confidence = (i + j + k) / 6 at node (i, j, k), origin (500000,
6000000, -800), spacing (10, 20, 5); 4 x 3 x 2 nodes in FOLDER/small, and
41 x 30 x 20 in FOLDER/large (each array then spans several of VTK's
32 KiB compression blocks, the last one partial).

usage: write_vtk_image.py FOLDER

Writes default.vti (the writer as it comes: appended base64, zlib, UInt32
headers), ascii.vti and LAYOUT-COMPRESSOR-HEADER.vti in each, for
LAYOUT appended-raw (EncodeAppendedDataOff, as Adit writes), appended-base64
(VTK's default) or inline-base64 (SetDataModeToBinary), COMPRESSOR zlib or
none, HEADER UInt32 (VTK's default) or UInt64.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk



def image_of(nx, ny, nz):
    image = vtk.vtkImageData()
    image.SetOrigin(500000.0, 6000000.0, -800.0)
    image.SetSpacing(10.0, 20.0, 5.0)
    image.SetDimensions(nx, ny, nz)
    node = np.arange(nx * ny * nz)  # VTK order: i fastest, then j, then k
    i, j, k = node % nx, (node // nx) % ny, node // (nx * ny)
    for name, values in (("velocity", 5000.125 + 10 * i + 100 * j + 1000 * k), ("confidence", (i + j + k) / 6.0)):
        array = numpy_to_vtk(values.astype(np.float64), deep=1)
        array.SetName(name)
        image.GetPointData().AddArray(array)
    return image


def write(image, folder, file, configure):
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(os.path.join(folder, file))
    configure(writer)
    if writer.Write() != 1:
        sys.exit(f"VTK could not write {file}")


def configured(layout, compressor, header):
    def configure(w):
        if layout == "inline-base64":
            w.SetDataModeToBinary()
        else:
            w.SetDataModeToAppended()
            w.SetEncodeAppendedData(layout == "appended-base64")
        if compressor == "zlib":
            w.SetCompressorTypeToZLib()
        else:
            w.SetCompressorTypeToNone()
        if header == "UInt64":
            w.SetHeaderTypeToUInt64()
        else:
            w.SetHeaderTypeToUInt32()
    return configure


for size, dims in (("small", (4, 3, 2)), ("large", (41, 30, 20))):
    image = image_of(*dims)
    folder = os.path.join(sys.argv[1], size)
    os.makedirs(folder, exist_ok=True)
    write(image, folder, "default.vti", lambda w: None)
    write(image, folder, "ascii.vti", lambda w: w.SetDataModeToAscii())
    for layout in ("appended-raw", "appended-base64", "inline-base64"):
        for compressor in ("zlib", "none"):
            for header in ("UInt32", "UInt64"):
                write(image, folder, f"{layout}-{compressor}-{header}.vti", configured(layout, compressor, header))
