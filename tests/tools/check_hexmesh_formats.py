#!/usr/bin/env python3
"""`flexhex hexmesh` output read by meshio (an independent VTK reader): the binary legacy .vtk
(the default), the ASCII .vtk (--ascii) and the .vtu must hold the same points, hexahedra and
cell fields, and the binary files must be smaller than the ASCII one.

Usage: check_hexmesh_formats.py FLEXHEX. Exit 0 on success, 1 on a mismatch, 77 (ctest's skip
code) if meshio or numpy cannot be imported."""
import os
import subprocess
import sys
import tempfile

try:
    import meshio
    import numpy as np
except ImportError as e:  # the Debian package python3-meshio brings both
    print(f"skip: {e}")
    sys.exit(77)


def run(*args):
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)


def main():
    flexhex = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        src = os.path.join(work, "pair.hexex")
        run(flexhex, "generate", "pair", "--pair", "3", "5", "--walls", "--features", "-o", src)
        paths = {k: os.path.join(work, f"m_{k}.{ext}")
                 for k, ext in (("binary", "vtk"), ("ascii", "vtk"), ("vtu", "vtu"))}
        for kind, path in paths.items():
            extra = ["--ascii"] if kind == "ascii" else []
            run(flexhex, "hexmesh", src, "--target", "2000", "--mode", "flexible", "-o", path,
                *extra)
        meshes = {k: meshio.read(p) for k, p in paths.items()}
        ref = meshes["ascii"]
        failures = []
        for kind, m in meshes.items():
            if len(m.cells) != 1 or m.cells[0].type != "hexahedron":
                failures.append(f"{kind}: cells {[c.type for c in m.cells]}")
                continue
            if not np.array_equal(m.points, ref.points):
                failures.append(f"{kind}: points differ")
            if not np.array_equal(m.cells[0].data, ref.cells[0].data):
                failures.append(f"{kind}: hexahedra differ")
            if sorted(m.cell_data) != ["scaled_jacobian", "tag"]:
                failures.append(f"{kind}: cell data {sorted(m.cell_data)}")
                continue
            for name in m.cell_data:
                a = np.asarray(m.cell_data[name][0]).ravel()
                b = np.asarray(ref.cell_data[name][0]).ravel()
                if not np.array_equal(a, b):
                    failures.append(f"{kind}: field {name} differs")
            print(f"{kind}: {len(m.points)} points, {len(m.cells[0].data)} hexes, "
                  f"{os.path.getsize(paths[kind])} bytes")
        if len(ref.cells[0].data) < 1000:
            failures.append(f"only {len(ref.cells[0].data)} hexes")
        for kind in ("binary", "vtu"):
            if os.path.getsize(paths[kind]) >= os.path.getsize(paths["ascii"]):
                failures.append(f"{kind} is not smaller than ASCII")
        for f in failures:
            print("FAIL:", f)
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
