#!/usr/bin/env bash
# tests/vtk.sh -- part of `make check`: the ParaView output read back by VTK's own reader
# (tests/vtk_check.py), with the Python that has Debian's python3-vtk9 (the system's
# /usr/bin/python3 first: another python3 earlier in PATH may lack it).
cd "$(dirname "$0")/.."
for python in /usr/bin/python3 python3; do
    if "$python" -c 'import vtk' 2> /dev/null; then exec "$python" tests/vtk_check.py build; fi
done
echo "vtk: FAILED: no Python with VTK (Debian: apt-get install python3-vtk9, or make deps as root)"
exit 1
