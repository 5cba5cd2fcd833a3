#!/usr/bin/python3
"""Renders hex meshes (.vtk/.vtu written by `flexhex hexmesh`) side by side as PNG/SVG.

    scripts/render_hexmesh.py A.vtk B.vtk --titles "arc" "feature" -o fig.png [--elev 25 --azim 35]

Draws the boundary quads (faces of exactly one hex) with flat Lambert shading and their edges,
so the spacing of hex layers along the surface and the features is visible; each panel is
titled with its hex count. Uses Debian's python3-meshio, numpy and matplotlib (run with
/usr/bin/python3 when another python3 is first on PATH). Meant for figures like the paper's
Fig. 14 (arc vs feature objective at V_l = 1000), not as a general viewer.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

# VTK hexahedron faces, outward for a positively oriented hex.
HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def boundary_quads(hexes):
    seen = {}
    for h in hexes:
        for f in HEX_FACES:
            quad = tuple(int(h[i]) for i in f)
            key = tuple(sorted(quad))
            if key in seen:
                seen[key] = None
            else:
                seen[key] = quad
    return [q for q in seen.values() if q is not None]


def draw(ax, path, title, elev, azim):
    mesh = meshio.read(path)
    hexes = np.concatenate([c.data for c in mesh.cells if c.type == "hexahedron"])
    pts = mesh.points
    quads = boundary_quads(hexes)
    polys = pts[np.array(quads)]
    # Lambert shading from a light at the viewer's upper left.
    n = np.cross(polys[:, 2] - polys[:, 0], polys[:, 3] - polys[:, 1])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    e, a = np.radians(elev + 20), np.radians(azim - 30)
    light = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    shade = 0.35 + 0.65 * np.clip(n @ light, 0, 1)
    colors = np.outer(shade, np.array([0.55, 0.72, 0.95]))
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colors, edgecolors=(0.1, 0.1, 0.1),
                                         linewidths=0.3))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1), zoom=1.1)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    ax.set_title(f"{title}\n{len(hexes)} hexes", fontsize=10)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("meshes", nargs="+")
    ap.add_argument("--titles", nargs="+")
    ap.add_argument("-o", "--output", required=True, help=".png or .svg")
    ap.add_argument("--elev", type=float, default=25)
    ap.add_argument("--azim", type=float, default=35)
    ap.add_argument("--suptitle", default="")
    args = ap.parse_args()
    titles = args.titles or args.meshes
    if len(titles) != len(args.meshes):
        sys.exit("render_hexmesh: give one title per mesh")
    fig = plt.figure(figsize=(4.2 * len(args.meshes), 4.4))
    for k, (path, title) in enumerate(zip(args.meshes, titles)):
        draw(fig.add_subplot(1, len(args.meshes), k + 1, projection="3d"), path, title, args.elev,
             args.azim)
    if args.suptitle:
        fig.suptitle(args.suptitle, fontsize=11)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130, bbox_inches="tight")


if __name__ == "__main__":
    main()
