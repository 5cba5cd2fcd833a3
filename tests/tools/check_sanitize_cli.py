#!/usr/bin/env python3
"""End-to-end check of scripts/perturb_hexex.py and `flexhex sanitize` on one input:

1. perturb (noise 1e-9, walls removed) -> sanitize --json: `sanitized` is true, and `info` on
   the result reports an exactly seamless, aligned map with the same singular-edge counts
   (by kind and index) as the original;
2. perturb with noise 3e-3 -> sanitize exits 4 naming a face and writes nothing (or exits 3
   when the noise already inverted a tet, which the reader refuses as `info` does).

    check_sanitize_cli.py FLEXHEX INPUT
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PERTURB = os.path.join(HERE, "..", "..", "scripts", "perturb_hexex.py")


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def info(flexhex, path):
    r = run([flexhex, "info", path, "--json"])
    if r.returncode != 0:
        sys.exit(f"info {path} failed ({r.returncode}): {r.stderr}")
    return json.loads(r.stdout)


def main():
    flexhex, src = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        noisy = os.path.join(tmp, "noisy.hexex")
        out = os.path.join(tmp, "exact.hexex")
        r = run([sys.executable, PERTURB, src, noisy, "--noise", "1e-9", "--seed", "5"])
        if r.returncode != 0:
            sys.exit(f"perturb failed: {r.stderr}")
        r = run([flexhex, "sanitize", noisy, "-o", out, "--json"])
        if r.returncode != 0:
            sys.exit(f"sanitize failed ({r.returncode}): {r.stderr}")
        report = json.loads(r.stdout)
        if report["sanitized"] is not True or report["residual_after"] != 0:
            sys.exit(f"unexpected report: {report}")
        a, b = info(flexhex, src), info(flexhex, out)
        if not (b["exactly_seamless"] and b["aligned"]):
            sys.exit("sanitized map is not exactly seamless and aligned")
        if a["singular_edges"] != b["singular_edges"]:
            sys.exit(f"singular edges differ: {a['singular_edges']} vs {b['singular_edges']}")
        if b["wall_facets"] != 0:
            sys.exit("walls were not removed")

        bad = os.path.join(tmp, "bad.hexex")
        bad_out = os.path.join(tmp, "bad_out.hexex")
        run([sys.executable, PERTURB, src, bad, "--noise", "3e-3", "--seed", "5"])
        r = run([flexhex, "sanitize", bad, "-o", bad_out])
        if os.path.exists(bad_out):
            sys.exit("large noise: output written")
        if r.returncode == 3:
            if run([flexhex, "info", bad]).returncode != 3:
                sys.exit("large noise: exit 3 from sanitize but the reader accepts the file")
        elif r.returncode != 4 or "face (" not in r.stderr:
            sys.exit(f"large noise: exit {r.returncode}: {r.stderr}")
    print("ok", src, a["singular_edges"])


if __name__ == "__main__":
    main()
