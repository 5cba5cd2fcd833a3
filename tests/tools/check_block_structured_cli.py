#!/usr/bin/env python3
"""`flexhex hexmesh --block-structured` end to end (issue #11 item 3), from the written files.

Usage: check_block_structured_cli.py FLEXHEX [INPUT.hexex]

Without INPUT a generated valence-3 prism is used. Runs the block-structured job in flexible
mode at layout target 1 and fine target 3000, writing Gmsh .msh files (ASCII), and checks from
the files alone: every hex's `block` is a layout hex, the distinct ids are exactly the layout's
hex count (= JSON layout_blocks = the hexes of --layout-output), the fine hex count is near the
target, and every corner of every hex has a positive Jacobian determinant (recomputed from the
coordinates). Then the usage errors: no --target, a bad layout target, --coarsest with it,
--layout-output without it (exit 1 each).
"""
import json
import os
import subprocess
import sys
import tempfile

CORNER_NEIGHBOURS = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7),
                     (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]


def read_msh(path):
    """Nodes, hexes (0-based corner lists) and the element data views of a flexhex .msh."""
    lines = open(path).read().split("\n")
    nodes, hexes, views = {}, [], {}
    i = 0
    while i < len(lines):
        line = lines[i]
        if line == "$Nodes":
            _, n, _, _ = map(int, lines[i + 1].split())
            # one block: header, n tags, n coordinates
            tags = [int(lines[i + 3 + k]) for k in range(n)]
            for k, t in enumerate(tags):
                nodes[t] = tuple(map(float, lines[i + 3 + n + k].split()))
            i += 3 + 2 * n
            continue
        if line == "$Elements":
            _, n, _, _ = map(int, lines[i + 1].split())
            for k in range(n):
                parts = list(map(int, lines[i + 3 + k].split()))
                hexes.append([c for c in parts[1:]])
            i += 3 + n
            continue
        if line == "$ElementData":
            name = lines[i + 2].strip('"')
            n = int(lines[i + 8])
            views[name] = [float(lines[i + 9 + k].split()[1]) for k in range(n)]
            i += 9 + n
            continue
        i += 1
    return nodes, hexes, views


def corner_dets(nodes, hexes):
    worst = float("inf")
    for h in hexes:
        p = [nodes[c] for c in h]
        for c, (a, b, d) in enumerate(CORNER_NEIGHBOURS):
            e = [[p[x][k] - p[c][k] for k in range(3)] for x in (a, b, d)]
            det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                   e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                   e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
            worst = min(worst, det)
    return worst


def main():
    flexhex = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as work:
        if len(sys.argv) > 2:
            inp = sys.argv[2]
        else:
            inp = os.path.join(work, "prism.hexex")
            subprocess.run([flexhex, "generate", "prism", "--valence", "3", "--walls",
                            "--features", "-o", inp], check=True, stdout=subprocess.DEVNULL)
        mesh, layout = os.path.join(work, "m.msh"), os.path.join(work, "l.msh")
        run = subprocess.run([flexhex, "hexmesh", inp, "--block-structured", "1", "--target",
                              "3000", "--mode", "flexible", "-o", mesh, "--layout-output", layout,
                              "--json"], capture_output=True, text=True)
        if run.returncode != 0:
            print("FAIL: exit", run.returncode, run.stderr)
            return 1
        j = json.loads(run.stdout)
        nodes, hexes, views = read_msh(mesh)
        lnodes, lhexes, lviews = read_msh(layout)
        blocks = [int(b) for b in views["block"]]
        if len(hexes) != j["hexes"]:
            failures.append(f"{len(hexes)} hexes in the file, JSON says {j['hexes']}")
        if abs(len(hexes) - 3000) > 0.15 * 3000:
            failures.append(f"{len(hexes)} hexes for a target of 3000")
        if len(lhexes) != j["layout_blocks"]:
            failures.append(f"layout file {len(lhexes)} hexes, layout_blocks {j['layout_blocks']}")
        if any(b < 0 or b >= j["layout_blocks"] for b in blocks):
            failures.append("a block id outside the layout")
        if len(set(blocks)) != j["layout_blocks"]:
            failures.append(f"{len(set(blocks))} distinct block ids, {j['layout_blocks']} blocks")
        if not j["valid"] or corner_dets(nodes, hexes) <= 0:
            failures.append("a fine hex corner is not positive")
        if j["layout_valid"] and corner_dets(lnodes, lhexes) <= 0:
            failures.append("a layout hex corner is not positive")
        print(f"ok: {len(hexes)} hexes in {j['layout_blocks']} blocks, {j['sheets']} sheets")

        for args, why in (
                (["--block-structured", "1"], "no --target"),
                (["--block-structured", "abc", "--target", "100"], "bad layout target"),
                (["--block-structured", "0", "--target", "100"], "zero layout target"),
                (["--block-structured", "1", "--coarsest"], "--coarsest"),
                (["--layout-output", layout, "--target", "100"], "--layout-output alone")):
            r = subprocess.run([flexhex, "hexmesh", inp, "-o", mesh] + args,
                               capture_output=True, text=True)
            if r.returncode != 1:
                failures.append(f"{why}: exit {r.returncode}, want 1 ({r.stderr.strip()})")
            else:
                print(f"ok: {why} -> 1")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
