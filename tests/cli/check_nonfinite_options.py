#!/usr/bin/env python3
"""Every numeric option of every command refuses NaN and infinity (issue #14 item 10).

Usage: check_nonfinite_options.py FLEXHEX

Reads the numeric options (type FLOAT, INT or EPS, with their arity "x N") from
`flexhex CMD --help` for every command and runs each with "nan", "inf" and "-inf": every run
must exit 1 (usage error) with a message that says the value is not a (finite) number, and
write no output file. A new floating option without the validator fails here.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

OPTION_LINE = re.compile(
    r"^  (?:-\w,)?(--[a-z][a-z0-9-]*)(?:,--[a-z-]+)* (FLOAT|INT|EPS)\S*(?: x (\d+))?")


def main():
    flexhex = sys.argv[1]
    work = tempfile.mkdtemp(prefix="flexhex-nonfinite.")
    box = os.path.join(work, "box.hexex")
    subprocess.run([flexhex, "generate", "box", "--size", "2", "2", "2", "--walls", "-o", box],
                   check=True, capture_output=True)
    out = os.path.join(work, "out")
    base = {
        "info": [box], "sanitize": [box, "-o", out + ".hexex"], "tmesh": [box],
        "trace": [box, "-o", out + ".hexex"], "quantize": [box], "subdivide": [box, "-o", out],
        "hexmesh": [box, "-o", out + ".vtk"], "bench": [box, "-o", out + ".csv"],
        "generate": ["box", "-o", out + ".hexex"],
    }
    failures, runs = [], 0
    for command, args in base.items():
        text = subprocess.run([flexhex, command, "--help"], capture_output=True, text=True,
                              check=True).stdout
        options = [(m.group(1), int(m.group(3) or 1))
                   for m in map(OPTION_LINE.match, text.splitlines()) if m]
        if not options and command != "info":
            failures.append(f"{command}: no numeric options found in --help")
        for option, arity in options:
            # CLI11 reads "-inf" after a multi-valued option as the next option's name
            # ("--index-bounds -inf -inf": "at least 2 required"); still exit 1, but not
            # this message, so only nan and inf are tried there.
            for value in ("nan", "inf", "-inf") if arity == 1 else ("nan", "inf"):
                argv = [flexhex, command, *args, option, *([value] * arity)]
                r = subprocess.run(argv, capture_output=True, text=True)
                runs += 1
                said = re.search(r"not a (finite )?number|[Cc]ould not convert", r.stderr)
                written = [f for f in os.listdir(work) if f.startswith("out")]
                if r.returncode != 1 or not said or written:
                    failures.append(f"{' '.join(argv[1:])}: exit {r.returncode}, "
                                    f"written {written}, stderr {r.stderr.strip()[:160]!r}")
                for f in written:
                    os.remove(os.path.join(work, f))
    shutil.rmtree(work)
    for f in failures:
        print("FAIL:", f)
    print(f"{runs} runs, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
