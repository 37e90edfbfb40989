#!/usr/bin/python3
"""Reads a ParaView collection (.pvd) and the PolyData files (.vtp) it lists with the standard
library's XML parser, as an independent check of dem_ref's vtk_output (dem_restart_test), and
prints them as text:

    dataset TIME PART FILE
    piece FILE POINTS VERTS POLYS
    array FILE SECTION NAME COMPONENTS VALUE...

Floats are printed with repr (the shortest text that reads back exactly). Exits with status 1
and a message on anything malformed: not well-formed XML, another file type, an array whose
length is not its entity count times its components, a missing file.

Usage: read_vtp.py COLLECTION.pvd
"""
import os
import sys
import xml.etree.ElementTree as ET


def fail(message):
    print("read_vtp.py: " + message, file=sys.stderr)
    sys.exit(1)


def values(array):
    kind = array.get("type")
    if array.get("format") != "ascii":
        fail("array %s is not ascii" % array.get("Name"))
    words = (array.text or "").split()
    return [float(w) for w in words] if kind.startswith("Float") else [int(w) for w in words]


def read_piece(directory, name):
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        fail("listed file %s does not exist" % path)
    root = ET.parse(path).getroot()
    if root.tag != "VTKFile" or root.get("type") != "PolyData":
        fail("%s is not a VTK PolyData file" % name)
    pieces = root.findall("./PolyData/Piece")
    if len(pieces) != 1:
        fail("%s has %d pieces, expected 1" % (name, len(pieces)))
    piece = pieces[0]
    counts = {key: int(piece.get("NumberOf" + key, "0")) for key in ("Points", "Verts", "Polys")}
    print("piece", name, counts["Points"], counts["Verts"], counts["Polys"])
    cells = counts["Verts"] + counts["Polys"]
    for section, entities in (("PointData", counts["Points"]), ("CellData", cells), ("Points", counts["Points"]),
                              ("Verts", None), ("Polys", None)):
        for array in piece.findall("./%s/DataArray" % section):
            data = values(array)
            components = int(array.get("NumberOfComponents", "1"))
            if entities is not None and len(data) != entities * components:
                fail("%s: %s/%s has %d values, expected %d x %d" % (name, section, array.get("Name"), len(data),
                                                                    entities, components))
            print("array", name, section, array.get("Name"), components, *[repr(v) for v in data])
    for section, count in (("Verts", counts["Verts"]), ("Polys", counts["Polys"])):
        arrays = {a.get("Name"): values(a) for a in piece.findall("./%s/DataArray" % section)}
        if count and (len(arrays.get("offsets", [])) != count or
                      arrays["offsets"][-1] != len(arrays.get("connectivity", []))):
            fail("%s: %s offsets do not match its %d cells and their connectivity" % (name, section, count))


def main():
    if len(sys.argv) != 2:
        fail("usage: read_vtp.py COLLECTION.pvd")
    collection = sys.argv[1]
    root = ET.parse(collection).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        fail("%s is not a VTK collection file" % collection)
    directory = os.path.dirname(collection)
    for dataset in root.findall("./Collection/DataSet"):
        print("dataset", repr(float(dataset.get("timestep"))), dataset.get("part", "0"), dataset.get("file"))
        read_piece(directory, dataset.get("file"))


if __name__ == "__main__":
    main()
