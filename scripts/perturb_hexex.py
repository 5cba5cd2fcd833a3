#!/usr/bin/env python3
"""Write a perturbed copy of a .hexex seamless map: the input a user of a floating-point
parametrization tool would have (issue #9, acceptance "Perturbed input").

Every corner parameter p becomes the double p * (1 + e) with e uniform in [-noise, noise]
(relative noise; an exact 0 stays 0), printed with 17 significant digits. The wall section is
emptied ("0", so the file has no walls) unless --keep-walls; feature markers are kept (they are
what a user would have). Object coordinates are copied unchanged.

    scripts/perturb_hexex.py IN OUT [--noise 1e-9] [--seed S] [--keep-walls]

Plain python3, no third-party modules.
"""
import argparse
import random
import sys
from fractions import Fraction


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--noise", type=float, default=1e-9, help="relative noise bound (default 1e-9)")
    ap.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    ap.add_argument("--keep-walls", action="store_true", help="copy the wall facets unchanged")
    args = ap.parse_args()
    if not args.noise >= 0:
        ap.error("--noise must be >= 0")
    rng = random.Random(args.seed)

    with open(args.input) as f:
        tokens = f.read().split()
    pos = 0

    def take(n=1):
        nonlocal pos
        if pos + n > len(tokens):
            sys.exit(f"{args.input}: truncated file")
        out = tokens[pos:pos + n]
        pos += n
        return out

    out = []
    n = int(take()[0])
    out.append(str(n))
    for _ in range(n):
        out.append(" ".join(take(3)))
    m = int(take()[0])
    out.append(str(m))
    for _ in range(m):
        t = take(16)
        params = []
        for tok in t[4:]:
            p = float(Fraction(tok))
            if p != 0.0:
                p *= 1.0 + rng.uniform(-args.noise, args.noise)
            params.append("%.17g" % p)
        out.append(" ".join(t[:4] + params))
    if pos < len(tokens):
        w = int(take()[0])
        walls = [" ".join(take(4)) for _ in range(w)]
        if args.keep_walls:
            out.append(str(w))
            out.extend(walls)
        else:
            out.append("0")
        if pos < len(tokens):
            fv, fe, ff = (int(x) for x in take(3))
            out.append(f"{fv} {fe} {ff}")
            out.extend(" ".join(take(1)) for _ in range(fv))
            out.extend(" ".join(take(2)) for _ in range(fe))
            out.extend(" ".join(take(3)) for _ in range(ff))
        else:
            out.append("0 0 0")
    with open(args.output, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
