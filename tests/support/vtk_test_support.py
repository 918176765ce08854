"""What the Python tests that read Adit's files with VTK (python3-vtk9)
share: a list of failed checks, running a program that must succeed, and
reading a VTK XML file with the reader its extension names.

A test puts tests/support on sys.path, imports these, calls check() for
each expectation and finish() at the end.
"""
import os
import subprocess
import sys

import vtk

failures = []

READERS = {".vti": vtk.vtkXMLImageDataReader, ".vtu": vtk.vtkXMLUnstructuredGridReader,
           ".vtp": vtk.vtkXMLPolyDataReader}


def check(condition, message):
    """Records and prints a failed expectation; returns the condition."""
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def run(*args):
    """Runs a program; exits the test with its output if it fails."""
    result = subprocess.run(list(args), capture_output=True, text=True)
    if result.returncode != 0:
        print(result.stdout, result.stderr)
        sys.exit(f"{' '.join(args)} failed with exit code {result.returncode}")
    return result


def read(path):
    """The dataset in a .vti, .vtu or .vtp file; a reader error is a failed check."""
    reader = READERS[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK reports an error")
    return reader.GetOutput()


def finish():
    """Exits non-zero when any check failed."""
    if failures:
        sys.exit(f"{len(failures)} checks failed")
