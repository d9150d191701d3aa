#!/usr/bin/python3
"""Reads .vtp files and .pvd indices with VTK's own XML reader (python3-vtk9) and compares what it
finds with the expectations in a JSON file written by the C++ test that produced them.

Usage: check_with_vtk.py EXPECTED.json. Exit status 0: all match; 77: VTK not installed (the test
is skipped); 1: a mismatch or a reader error (printed)."""
import json
import os
import sys
import xml.etree.ElementTree as ET

try:
    import numpy as np
    from vtkmodules.util import vtkConstants
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as e:
    print(f"skipped: VTK for Python not available ({e})")
    sys.exit(77)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def read_polydata(path):
    """The reader's output and the errors and warnings it reported."""
    messages = []

    @calldata_type(vtkConstants.VTK_STRING)
    def on_message(obj, event, text):
        messages.append(f"{event}: {text}")

    reader = vtkXMLPolyDataReader()
    reader.AddObserver(vtkCommand.ErrorEvent, on_message)
    reader.AddObserver(vtkCommand.WarningEvent, on_message)
    check(reader.CanReadFile(path) == 1, f"{path}: VTK does not recognise the file")
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: reader error code {reader.GetErrorCode()}")
    check(not messages, f"{path}: reader messages {messages}")
    return reader.GetOutput()


def compare(path, what, got, want, float32):
    want = np.asarray(want, dtype=np.float64)
    if float32:
        want = want.astype(np.float32).astype(np.float64)
    got = np.asarray(got, dtype=np.float64).reshape(-1)
    if got.shape != want.shape:
        check(False, f"{path}: {what}: {got.size} values, expected {want.size}")
        return
    # Exact: the file holds the very bits the writer was given (or their float32 rounding).
    bad = np.nonzero(got != want)[0]
    check(bad.size == 0, f"{path}: {what}: {bad.size} values differ, first at {bad[:1]}")


def check_cells(path, name, cells, want):
    if want is None:
        check(cells.GetNumberOfCells() == 0, f"{path}: unexpected {name}")
        return
    conn = vtk_to_numpy(cells.GetConnectivityArray())
    offs = vtk_to_numpy(cells.GetOffsetsArray())  # in memory with a leading 0
    check(list(conn) == want["connectivity"], f"{path}: {name} connectivity")
    check(list(offs) == [0] + want["offsets"], f"{path}: {name} offsets")


def check_vtp(e):
    path = e["file"]
    pd = read_polydata(path)
    float32 = e["float32"]
    check(pd.GetNumberOfPoints() == e["points"], f"{path}: {pd.GetNumberOfPoints()} points")
    check(pd.GetNumberOfVerts() == e["verts"], f"{path}: {pd.GetNumberOfVerts()} verts")
    check(pd.GetNumberOfPolys() == e["polys"], f"{path}: {pd.GetNumberOfPolys()} polys")
    if e["points"] > 0 and pd.GetPoints() is None:
        check(False, f"{path}: no points read")
    elif e["points"] > 0:
        data = pd.GetPoints().GetData()
        want_type = vtkConstants.VTK_FLOAT if float32 else vtkConstants.VTK_DOUBLE
        check(data.GetDataType() == want_type,
              f"{path}: point coordinate type {data.GetDataTypeAsString()}")
        compare(path, "Points", vtk_to_numpy(data), e["coordinates"], float32)
    for kind, attributes in (("point_arrays", pd.GetPointData()),
                             ("cell_arrays", pd.GetCellData())):
        names = [attributes.GetArrayName(k) for k in range(attributes.GetNumberOfArrays())]
        check(names == [a["name"] for a in e[kind]], f"{path}: {kind} {names}")
        for a in e[kind]:
            arr = attributes.GetArray(a["name"])
            if arr is None:
                continue
            check(arr.GetNumberOfComponents() == a["components"],
                  f"{path}: {a['name']}: {arr.GetNumberOfComponents()} components")
            compare(path, a["name"], vtk_to_numpy(arr), a["values"], float32)
    check_cells(path, "verts", pd.GetVerts(), e.get("vert_cells"))
    check_cells(path, "polys", pd.GetPolys(), e.get("poly_cells"))


def check_pvd(e):
    path = e["file"]
    root = ET.parse(path).getroot()  # raises on malformed XML
    check(root.tag == "VTKFile" and root.get("type") == "Collection", f"{path}: root element")
    collections = root.findall("Collection")
    check(len(collections) == 1, f"{path}: one Collection element")
    data_sets = collections[0].findall("DataSet") if collections else []
    check(len(data_sets) == len(e["entries"]), f"{path}: {len(data_sets)} data sets")
    for got, want in zip(data_sets, e["entries"]):
        check(float(got.get("timestep")) == want["timestep"],
              f"{path}: timestep {got.get('timestep')}")
        check(int(got.get("part")) == want["part"], f"{path}: part {got.get('part')}")
        check(got.get("file") == want["file"], f"{path}: file {got.get('file')}")
        target = os.path.join(os.path.dirname(path), got.get("file"))
        check(os.path.isfile(target), f"{path}: {target} missing")
        if os.path.isfile(target):
            read_polydata(target)


def main():
    with open(sys.argv[1]) as f:
        expected = json.load(f)
    for e in expected.get("vtp", []):
        check_vtp(e)
    for e in expected.get("pvd", []):
        check_pvd(e)
    for f in failures:
        print("FAIL:", f)
    checked = len(expected.get("vtp", [])) + len(expected.get("pvd", []))
    print(f"{checked} files checked with VTK, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
