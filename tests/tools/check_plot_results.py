#!/usr/bin/env python3
"""Smoke test of scripts/plot_results.py (issue #14 item 8): a tiny bench CSV and index.tsv,
written here, plotted into a temporary folder. Every kind must write a PNG and an SVG that are
what they claim to be; a kind the rows cannot support must refuse (exit 1) and write nothing.
Usage: check_plot_results.py (run by ctest; needs matplotlib)."""
import csv
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot_results.py")

HEADER = ("row,grid_rows,file,mode,objective,target,hexes,objective_value,seconds,peak_memory_mb,"
          "status,solver,solver_status,lazy_iterations,constraints,zero_arcs,arcs,verified,d_feature,"
          "d_arc,placed_min_sj,placed_non_positive,min_sj,mean_sj,below_min_quality,valid_mesh,"
          "improve_seconds,certified_hexes,uncertified_hexes,negative_hexes,prepare_seconds,"
          "quantize_seconds,verify_seconds,place_seconds,certify_seconds,write_seconds,message").split(",")


def bench_rows(hexmesh):
    rows = []
    files = ["a.hexex", "b.hexex", "c.hexex"]
    grid = [(f, m, t) for f in files for m in ("fixed", "flexible") for t in ("coarsest", "1", "100", "1000")]
    for i, (f, m, t) in enumerate(grid):
        base = {"coarsest": 4, "1": 6, "100": 90, "1000": 1100}[t] + files.index(f)
        hexes = base - (2 if m == "flexible" and t in ("coarsest", "1") else 0)
        r = dict.fromkeys(HEADER, "")
        r.update(row=i, grid_rows=len(grid), file=f, mode=m, objective="arc", target=t, hexes=hexes,
                 objective_value=1.5, seconds=0.5 + i / 10, peak_memory_mb=30, status="ok",
                 solver="auto", solver_status="optimal", verified="true", d_feature=0.1 * (i + 1),
                 d_arc=0.2 * (i + 1), prepare_seconds=0.01, quantize_seconds=0.02 * (i + 1),
                 verify_seconds=0.001)
        if hexmesh:
            r.update(min_sj=-0.1 if i == 3 else 0.3 + i / 100, mean_sj=0.8, valid_mesh="false" if i == 3 else "true",
                     improve_seconds=0.05, place_seconds=0.003, certify_seconds=0.002, write_seconds=0.004)
        rows.append(r)
    rows[5]["status"] = "timeout"  # must be left out, not crash the plots
    rows[5]["hexes"] = ""
    return rows


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=HEADER)
        w.writeheader()
        w.writerows(rows)


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def main():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("matplotlib missing: skipped")
        return 77
    failures = 0

    def check(cond, what):
        nonlocal failures
        print(("ok:   " if cond else "FAIL: ") + what)
        failures += 0 if cond else 1

    with tempfile.TemporaryDirectory() as tmp:
        hexmesh_csv = os.path.join(tmp, "tiny.csv")
        quantize_csv = os.path.join(tmp, "q.csv")
        write_csv(hexmesh_csv, bench_rows(hexmesh=True))
        write_csv(quantize_csv, bench_rows(hexmesh=False))
        index = os.path.join(tmp, "index.tsv")
        with open(index, "w") as f:
            f.write("file\ttets\tx\ty\tz\tw\tpaper_model\tpaper_v_fix_min\tpaper_v_flex_min\tpaper_v_pad_min\n")
            f.write("a.hexex\t1\t0\t0\t0\t0\tA\t4\t3\t4\n")
            f.write("b.hexex\t1\t0\t0\t0\t0\tB\t6\t2\t6\n")  # c.hexex: no paper figure
        out = os.path.join(tmp, "img")
        p = run("all", hexmesh_csv, "--index", index, "--out", out)
        check(p.returncode == 0, f"all: exit {p.returncode} {p.stderr.strip()}")
        for kind in ("coarsest-vs-paper", "accuracy", "distortion", "stages", "quality"):
            png, svg = (os.path.join(out, f"tiny-{kind}.{e}") for e in ("png", "svg"))
            check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n",
                  f"{kind}: a PNG")
            check(os.path.exists(svg) and "<svg" in open(svg).read(4000), f"{kind}: an SVG")
        listed = p.stdout.split()
        check(len(listed) == 10 and all(os.path.getsize(x) > 1000 for x in listed),
              f"all: 10 files listed and non-trivial ({len(listed)})")

        # Kinds the rows do not support refuse and write nothing.
        out2 = os.path.join(tmp, "img2")
        p = run("coarsest", hexmesh_csv, "--out", out2)
        check(p.returncode == 1 and "needs --index" in p.stderr and not os.path.exists(out2),
              "coarsest without --index: refused, nothing written")
        p = run("quality", quantize_csv, "--out", out2)
        check(p.returncode == 1 and "min_sj" in p.stderr and not os.path.exists(out2),
              "quality on quantize rows: refused, nothing written")
        # all on quantize rows: writes what it can, says what it skipped.
        p = run("all", quantize_csv, "--index", index, "--out", out2, "--name", "q")
        check(p.returncode == 0 and "quality: skipped" in p.stderr
              and os.path.exists(os.path.join(out2, "q-accuracy.svg"))
              and not os.path.exists(os.path.join(out2, "q-quality.png")),
              "all on quantize rows: quality skipped, the rest written")
    print(f"{failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
