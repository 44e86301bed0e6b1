#!/usr/bin/env python3
"""tests/vtk_check.py BUILD_DIR -- part of `make check`: the ParaView output read back with VTK's
own readers (Debian's python3-vtk9). Three runs with vtk=true (Sod 1-D, the 2-D blast, a small
disruption in 3-D with damage and stress) into a temporary directory; for each, snapshots.pvd
lists every snapshot with the time of its text snapshot, and vtkXMLPolyDataReader reads each
snap_NNNN.vtp: its points and every array equal the text snapshot's columns to their ten
digits, the velocity is one 3-component vector, the stress one 9-component symmetric tensor,
and no text column is left out. Exit 1 on the first difference."""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import vtk

RUNS = [("sod", "N=96 t_end=0.02 dt_out=0.01"),
        ("sedov", "dim=2 N=16 t_end=0.02 dt_out=0.01"),
        ("disruption", "resolution=4 t_end=40 dt_out=20 quiet=true")]


def text_snapshot(path):
    """The snapshot's time, its column names (without units) and its rows."""
    names, rows, time = [], [], None
    with open(path) as f:
        for line in f:
            if line.startswith("# time = "):
                time = float(line.split()[3])
            elif line.startswith("# ["):
                names = [part.split()[1] for part in line[2:].strip().strip("[]").split("] [")]
            elif not line.startswith("#"):
                rows.append([float(x) for x in line.split()])
    return time, names, rows


def close(a, b):
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-300


def check_snapshot(vtp, dat):
    time, names, rows = text_snapshot(dat)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    poly = reader.GetOutput()
    n = len(rows)
    assert poly.GetNumberOfPoints() == n, f"{vtp}: {poly.GetNumberOfPoints()} points, text {n}"
    assert poly.GetNumberOfVerts() == n, f"{vtp}: {poly.GetNumberOfVerts()} vertices"
    tv = poly.GetFieldData().GetArray("TimeValue")
    assert tv is not None and close(tv.GetValue(0), time), f"{vtp}: TimeValue, text {time}"
    column = {name: k for k, name in enumerate(names)}
    used = set()
    axes = [a for a in "xyz" if a in column]
    for i in range(n):
        p = poly.GetPoint(i)
        for d, a in enumerate("xyz"):
            want = rows[i][column[a]] if a in column else 0.0
            assert close(p[d], want), f"{vtp}: point {i} {a} = {p[d]}, text {want}"
    used.update(column[a] for a in axes)
    data = poly.GetPointData()
    for k in range(data.GetNumberOfArrays()):
        array = data.GetArray(k)
        name, components = array.GetName(), array.GetNumberOfComponents()
        if components == 1:
            cols = [column[name]]
        elif components == 3:
            cols = [column.get(f"{name}_{a}") for a in "xyz"]
        elif components == 9:
            comps = [f"{name}_{index_name}" for index_name in
                     ("xx", "xy", "xz", "xy", "yy", "yz", "xz", "yz", "zz")]
            cols = [column[c] for c in comps]
        else:
            raise AssertionError(f"{vtp}: {name} has {components} components")
        for i in range(n):
            t = array.GetTuple(i)
            for c, col in enumerate(cols):
                want = rows[i][col] if col is not None else 0.0
                assert close(t[c], want), f"{vtp}: {name}[{c}] of point {i} = {t[c]}, text {want}"
        used.update(c for c in cols if c is not None)
    left = [names[k] for k in range(len(names)) if k not in used]
    assert not left, f"{vtp}: text columns not in the VTK file: {left}"
    return time, data.GetNumberOfArrays()


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    with tempfile.TemporaryDirectory() as tmp:
        for problem, args in RUNS:
            out = os.path.join(tmp, problem)
            subprocess.run([os.path.join(build, problem), *args.split(), "vtk=true", "out=" + out],
                           check=True, stdout=subprocess.DEVNULL)
            collection = ET.parse(os.path.join(out, "snapshots.pvd")).getroot().find("Collection")
            datasets = collection.findall("DataSet")
            snapshots = sorted(f for f in os.listdir(out) if f.endswith(".dat") and f.startswith("snap_"))
            assert len(datasets) == len(snapshots) > 1, f"{problem}: {len(datasets)} in the pvd, {len(snapshots)} snapshots"
            for entry, dat in zip(datasets, snapshots):
                vtp = os.path.join(out, entry.get("file"))
                assert entry.get("file") == dat.replace(".dat", ".vtp"), f"{problem}: {entry.get('file')} for {dat}"
                time, arrays = check_snapshot(vtp, os.path.join(out, dat))
                assert close(float(entry.get("timestep")), time), f"{vtp}: pvd time {entry.get('timestep')}, text {time}"
            print(f"vtk: {problem} ({args}): {len(datasets)} snapshots in snapshots.pvd, {arrays} arrays each, "
                  f"read by vtkXMLPolyDataReader {vtk.vtkVersion.GetVTKVersion()}: every column equal")
    print("vtk: ok")


if __name__ == "__main__":
    try:
        main()
    except (AssertionError, subprocess.CalledProcessError, KeyError) as e:
        print(f"vtk: FAILED: {e}")
        sys.exit(1)
