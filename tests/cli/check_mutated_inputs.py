#!/usr/bin/env python3
"""Damaged maps fail cleanly at every stage (README "Exit codes"; the brief: bad input gets a
clear error with file/line and never a crash).

    check_mutated_inputs.py FLEXHEX_CLI [--seeds N] [--keep DIR]

Generates small maps with `flexhex generate`, damages each in one of the ways a broken or
foreign tool would (parameters changed, rounded to floats, walls removed, indices swapped or
out of range, a tet's chart rotated or translated, vertices moved or merged, huge numbers,
features dropped) and runs `tmesh --validate` and `hexmesh --target 100 --mode flexible` on
it. Every run must end in 0 (with a mesh file written by hexmesh) or in 3, 4, 5 or 6 with a
`flexhex: ...` message on stderr; never a signal, never exit 7 (internal error) or 8. A 3 must
name the file. The parser's own fuzz target (tests/fuzz) covers byte-level damage; this covers
damage that parses and reaches analysis, sanitization, tracing, the T-mesh, quantization and the
hex mesh.
"""
import argparse
import os
import random
import subprocess
import sys
import tempfile
from fractions import Fraction

KINDS = ["param", "param_nudge", "param_huge", "param_collapse", "float_params", "float_no_walls",
         "rotate_tet", "translate_tet", "swap_indices", "repeat_index", "flip_tet", "move_vertex",
         "merge_vertices", "wall_index", "drop_walls", "drop_features", "scale_params"]


def sections(lines):
    nv = int(lines[0])
    nt = int(lines[1 + nv])
    return nv, nt, 2 + nv, 2 + nv + nt  # vertices, tets, first tet line, first line after


def floats(tokens, rng, noise):
    return [repr(float(Fraction(x)) * (1 + rng.uniform(-noise, noise))) for x in tokens]


def mutate(text, kind, rng):
    lines = text.split("\n")
    nv, nt, ts, te = sections(lines)
    tet_line = rng.randrange(ts, te)
    t = lines[tet_line].split()
    params = t[4:16]
    if kind == "param":
        params[rng.randrange(12)] = rng.choice(["0", "1", "-1", "7", "1/3", "22/7"])
    elif kind == "param_nudge":
        k = rng.randrange(12)
        params[k] = str(Fraction(params[k]) + Fraction(1, 10**7))
    elif kind == "param_huge":
        params[rng.randrange(12)] = "1" + "0" * rng.choice([20, 40, 200])
    elif kind == "param_collapse":
        params = params[0:3] * 4
    elif kind in ("float_params", "float_no_walls", "scale_params"):
        for j in range(ts, te):
            u = lines[j].split()
            if kind == "scale_params":
                u[4:16] = [str(Fraction(x) * 3) for x in u[4:16]]
            else:
                u[4:16] = floats(u[4:16], rng, 1e-10)
            lines[j] = " ".join(u)
        t = lines[tet_line].split()
        params = t[4:16]
        if kind == "float_no_walls" and te < len(lines) and lines[te].strip().isdigit():
            count = int(lines[te])
            del lines[te + 1:te + 1 + count]
            lines[te] = "0"
    elif kind in ("rotate_tet", "translate_tet"):
        p = [Fraction(x) for x in params]
        d = [rng.choice([-2, -1, 1, 2]) for _ in range(3)]
        for c in range(4):
            u, v, w = p[3 * c:3 * c + 3]
            if kind == "rotate_tet":
                u, v = -v, u
            p[3 * c:3 * c + 3] = [u + d[0], v + d[1], w + d[2]]
        params = [str(x) for x in p]
    elif kind == "swap_indices":
        a, b = rng.sample(range(4), 2)
        t[a], t[b] = t[b], t[a]
    elif kind == "repeat_index":
        t[rng.randrange(4)] = t[rng.randrange(4)]
    elif kind == "flip_tet":
        t[0], t[1] = t[1], t[0]
        params = params[3:6] + params[0:3] + params[6:]
    elif kind == "move_vertex":
        j = rng.randrange(1, 1 + nv)
        x = lines[j].split()
        x[rng.randrange(3)] = repr(rng.uniform(-10, 10))
        lines[j] = " ".join(x)
    elif kind == "merge_vertices":
        lines[rng.randrange(1, 1 + nv)] = lines[rng.randrange(1, 1 + nv)]
    elif kind == "wall_index" and te + 1 < len(lines):
        j = rng.randrange(te + 1, len(lines))
        x = lines[j].split()
        if x:
            x[rng.randrange(len(x))] = str(rng.randrange(0, nv + 2))
            lines[j] = " ".join(x)
    elif kind == "drop_walls" and te < len(lines) and lines[te].strip().isdigit():
        count = int(lines[te])
        del lines[te + 1:te + 1 + count]
        lines[te] = "0"
    elif kind == "drop_features" and te < len(lines) and lines[te].strip().isdigit():
        del lines[te + 1 + int(lines[te]):]
    if kind not in ("float_params", "float_no_walls", "scale_params", "move_vertex",
                    "merge_vertices", "wall_index", "drop_walls", "drop_features"):
        t[4:16] = params
        lines[tet_line] = " ".join(t)
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cli")
    ap.add_argument("--seeds", type=int, default=34)
    ap.add_argument("--keep", help="keep the damaged inputs here")
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="flexhex-mutated-")
    os.makedirs(work, exist_ok=True)
    sources = []
    for name, gen in [("prism", ["prism", "--valence", "3"]), ("box", ["box", "--size", "3", "2", "2"])]:
        path = os.path.join(work, f"gen-{name}.hexex")
        subprocess.run([args.cli, "generate", *gen, "--walls", "--features", "-o", path],
                       check=True, capture_output=True)
        sources.append(open(path).read())
    failures, outcomes = [], {}
    for seed in range(args.seeds):
        rng = random.Random(seed)
        kind = KINDS[seed % len(KINDS)]
        path = os.path.join(work, f"m{seed}.hexex")
        with open(path, "w") as f:
            f.write(mutate(sources[seed % len(sources)], kind, rng))
        out = os.path.join(work, f"m{seed}.vtk")
        for job in (["tmesh", path, "--validate"],
                    ["hexmesh", path, "--target", "100", "--mode", "flexible", "-o", out]):
            if os.path.exists(out):
                os.remove(out)
            r = subprocess.run([args.cli, *job, "--quiet"], capture_output=True, text=True,
                               timeout=300)
            rc, err = r.returncode, r.stderr.strip()
            outcomes[(job[0], rc)] = outcomes.get((job[0], rc), 0) + 1
            what = f"seed {seed} ({kind}) {job[0]}: exit {rc}"
            if rc < 0 or rc not in (0, 3, 4, 5, 6):
                failures.append(f"{what}: {err[-300:]}")
            elif rc != 0 and "flexhex:" not in err:
                failures.append(f"{what} without a 'flexhex:' message: {err[-300:]!r}")
            elif rc == 3 and os.path.basename(path) not in err:
                failures.append(f"{what}: the message does not name the file: {err[-300:]}")
            elif rc == 0 and job[0] == "hexmesh" and not (os.path.exists(out) and os.path.getsize(out) > 0):
                failures.append(f"{what} but no mesh written")
    print("outcomes (stage, exit): " + ", ".join(f"{k[0]} {k[1]}: {v}" for k, v in sorted(outcomes.items())))
    # A check that cannot fail is no check: the damage must reach both refusals and successes.
    if not any(rc == 0 for (_, rc) in outcomes) or not any(rc == 3 for (_, rc) in outcomes):
        failures.append("the mutations no longer produce both accepted and refused inputs")
    for f in failures:
        print("FAIL " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
