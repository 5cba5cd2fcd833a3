#!/usr/bin/env python3
"""README.md and `flexhex CMD --help` list the same options (issue #14 item 5).

Usage: check_readme_options.py FLEXHEX README.md

For every command of the README's commands table (rows "| `flexhex CMD ...` | ... |"):
- every long option that `flexhex CMD --help` prints appears in the command's README row(s)
  (a row whose synopsis says "quantize options" also takes the quantize rows' options; `-o`
  stands for -o/--output);
- every long option in the synopsis (the first cell) of a command's row is in its --help.
Exit 0 if both hold, 1 with a list of differences otherwise.
"""
import re
import subprocess
import sys

OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")
SHORT_OUTPUT = re.compile(r"(?<![\w-])-o\b")  # README writes -o for -o/--output
IGNORED = {"--help", "--version"}


def help_options(flexhex, command):
    out = subprocess.run([flexhex, command, "--help"], capture_output=True, text=True, check=True)
    options = set()
    for line in out.stdout.splitlines():
        # Option lines start with the option names ("  -o,--output TEXT ..."); description
        # lines are indented further and may mention other options.
        m = re.match(r"^  (-\w,)?(--[a-z][a-z0-9-]*(,!?--[a-z][a-z0-9-]*)*)", line)
        if m:
            for name in m.group(2).split(","):
                options.add(name.lstrip("!"))
    return options - IGNORED


def options_in(text):
    found = set(OPTION.findall(text))
    if SHORT_OUTPUT.search(text):
        found.add("--output")
    return found


def readme_rows(readme):
    rows = {}
    for line in open(readme, encoding="utf-8"):
        m = re.match(r"^\| `flexhex ([a-z]+)\b", line)
        if not m:
            continue
        cells = line.split(" | ")
        rows.setdefault(m.group(1), []).append((cells[0], line))
    return rows


def main():
    flexhex, readme = sys.argv[1], sys.argv[2]
    rows = readme_rows(readme)
    problems = []
    if len(rows) < 9:
        problems.append(f"only {len(rows)} commands found in the README table: {sorted(rows)}")
    for command, entries in sorted(rows.items()):
        documented = set()
        for synopsis, line in entries:
            documented |= options_in(line)
            if "quantize options" in synopsis:
                for _, qline in rows.get("quantize", []):
                    documented |= options_in(qline)
        helped = help_options(flexhex, command)
        for option in sorted(helped - documented):
            problems.append(f"{command}: {option} is in --help but not in README.md")
        for synopsis, _ in entries:
            for option in sorted(options_in(synopsis) - helped - IGNORED):
                problems.append(f"{command}: README.md lists {option}, which --help does not have")
    for p in problems:
        print("FAIL:", p)
    print(f"{len(rows)} commands checked, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
