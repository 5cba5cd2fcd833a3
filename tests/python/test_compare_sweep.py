"""scripts/compare_sweep.py on a hand-made sweep of one model: the §6.4 accuracy gains, the
distortion ratio and the ceiling line, each worked out by hand in the comments."""

import csv
import pathlib
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "compare_sweep.py"
FIELDS = ["file", "objective", "mode", "target", "hexes", "status", "verified", "d_feature"]


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow(dict(zip(FIELDS, r)))


def test_gains_ratios_and_ceiling(tmp_path):
    # arc,fixed reaches 8 hexes at best, so its reference at V_l = 1 is 8 (error 0); at 10 it
    # is 10 (12 hexes: error 0.2); at 1000 error 0.1. feature,flexible: 2 at V_l = 1 (its
    # own minimum, error 0), 11 at 10 (0.1), 1000 at 1000 (0). Gains 0, 0.1, 0.1: all 6.7%,
    # coarse 5.0%, fine 10.0%. Ceiling = arc,fixed's errors 0, 0.2, 0.1: 10.0 / 10.0 / 10.0%.
    # d_feature 4 against 2 everywhere: ratio 2.
    arc = tmp_path / "arc.csv"
    feat = tmp_path / "feat.csv"
    write(arc, [("m", "arc", "fixed", t, h, "ok", "true", 4) for t, h in
                (("1", 8), ("10", 12), ("1000", 1100))])
    write(feat, [("m", "feature", "flexible", t, h, "ok", "true", 2) for t, h in
                 (("1", 2), ("10", 11), ("1000", 1000))])
    out = subprocess.run([sys.executable, str(SCRIPT), str(feat), str(arc), "--markdown"],
                         check=True, capture_output=True, text=True).stdout
    row = next(l for l in out.splitlines() if l.startswith("| q_feat,flex vs q_arc,fix | +17%"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[2].startswith("+6.7%")
    assert cells[3].startswith("+5.0%")
    assert cells[4].startswith("+10.0%")
    assert cells[5] == "2 / 1 / 0"
    assert cells[7].startswith("2.00×")
    assert cells[10] == "3 (0)"
    ceiling = next(l for l in out.splitlines()
                   if l.startswith("| q_feat,flex vs q_arc,fix | +10.0%"))
    assert ceiling == "| q_feat,flex vs q_arc,fix | +10.0% | +10.0% | +10.0% |"
