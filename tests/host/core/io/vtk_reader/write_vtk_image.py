"""Writes a 4 x 3 x 2 image at mine coordinates with VTK's own writer
(python3-vtk9): velocity = 5000.125 + 10 i + 100 j + 1000 k and confidence
= (i + j + k) / 6 at node (i, j, k), origin (500000, 6000000, -800),
spacing (10, 20, 5).

usage: write_vtk_image.py OUT.vti binary|binary-uint32|raw-uint32|ascii

binary: appended raw, zlib, UInt64 block headers (as Adit writes them);
binary-uint32: the same with VTK's default UInt32 headers;
raw-uint32: appended raw, uncompressed, UInt32 headers.
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

out, mode = sys.argv[1:3]
image = vtk.vtkImageData()
image.SetOrigin(500000.0, 6000000.0, -800.0)
image.SetSpacing(10.0, 20.0, 5.0)
image.SetDimensions(4, 3, 2)
node = np.arange(24)  # VTK order: i fastest, then j, then k
i, j, k = node % 4, (node // 4) % 3, node // 12
for name, values in (("velocity", 5000.125 + 10 * i + 100 * j + 1000 * k), ("confidence", (i + j + k) / 6.0)):
    array = numpy_to_vtk(values.astype(np.float64), deep=1)
    array.SetName(name)
    image.GetPointData().AddArray(array)
writer = vtk.vtkXMLImageDataWriter()
writer.SetInputData(image)
writer.SetFileName(out)
if mode == "ascii":
    writer.SetDataModeToAscii()
else:  # appended raw, zlib-compressed
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    if mode == "raw-uint32":
        writer.SetCompressorTypeToNone()
    else:
        writer.SetCompressorTypeToZLib()
    if mode == "binary":
        writer.SetHeaderTypeToUInt64()
    else:
        writer.SetHeaderTypeToUInt32()
sys.exit(0 if writer.Write() == 1 else 1)
