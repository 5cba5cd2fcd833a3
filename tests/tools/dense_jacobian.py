#!/usr/bin/env python3
"""Independent check of hex validity by dense sampling: reads a hex mesh with meshio (.vtk
binary or ASCII, .vtu), evaluates the trilinear map's Jacobian determinant on an N³ grid of
every hex (corners included) and prints how many hexes have det J <= 0 somewhere, how many at
a corner, and how many only inside. Compare with `hexmesh --json`'s jacobian_certificate.

Usage: dense_jacobian.py MESH [N=11]. Needs python3-meshio (and numpy)."""
import sys

import meshio
import numpy as np

OFFSETS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                    [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]])  # VTK_HEXAHEDRON


def main():
    mesh = meshio.read(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 11
    corners = mesh.points[mesh.cells_dict["hexahedron"]]  # (hexes, 8, 3)
    g = np.linspace(0, 1, n)
    t = [x.ravel() for x in np.meshgrid(g, g, g, indexing="ij")]
    derivs = []
    for a in range(3):  # d x / d t_a = sum_c p_c * d/dt_a prod_b (t_b or 1 - t_b)
        w = np.ones((8, t[0].size))
        for c in range(8):
            for b in range(3):
                if b == a:
                    w[c] *= 1 if OFFSETS[c][b] else -1
                else:
                    w[c] *= t[b] if OFFSETS[c][b] else 1 - t[b]
        derivs.append(np.einsum("cs,nck->nsk", w, corners))
    det = np.einsum("nsk,nsk->ns", np.cross(derivs[0], derivs[1]), derivs[2])
    at_corner = np.isin(t[0], (0, 1)) & np.isin(t[1], (0, 1)) & np.isin(t[2], (0, 1))
    anywhere = det.min(axis=1) <= 0
    corner = det[:, at_corner].min(axis=1) <= 0
    print(f"{sys.argv[1]}: {len(corners)} hexes, det J <= 0 somewhere: {anywhere.sum()}, "
          f"at a corner: {corner.sum()}, only inside: {(anywhere & ~corner).sum()} ({n}^3 samples)")


if __name__ == "__main__":
    main()
