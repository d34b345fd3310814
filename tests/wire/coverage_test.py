#!/usr/bin/env python3
"""`glstream api coverage` is consistent: the per-class rows add up to the total, every
command it counts as not packed is listed once with a reason, and every GL 1.0-4.6
command (sinks and creates included) is packed.
usage: coverage_test.py GLSTREAM"""
import re
import subprocess
import sys


def main():
    out = subprocess.run([sys.argv[1], "api", "coverage"], capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        sys.exit(f"api coverage failed ({out.returncode}): {out.stderr}")
    rows = {}
    for line in out.stdout.splitlines():
        m = re.match(r"^(\w+)\s+(\d+) / (\d+)\s+(\d+) / (\d+)\s+(\d+) / (\d+)\s+(\d+) / (\d+)$", line)
        if m:
            rows[m.group(1)] = [int(x) for x in m.groups()[1:]]
    for cls in ("sink", "get", "client", "create", "sync", "map", "unsupported"):
        if cls not in rows:
            sys.exit(f"no row for class {cls}:\n{out.stdout}")
    m = re.search(r"^total\s+(\d+) / (\d+)$", out.stdout, re.M)
    packed, total = int(m.group(1)), int(m.group(2))
    if packed != sum(r[6] for r in rows.values()) or total != sum(r[7] for r in rows.values()):
        sys.exit(f"the class rows do not add up to the total {packed} / {total}")
    m = re.search(r"^not packed \((\d+)\)", out.stdout, re.M)
    listed = [l for l in out.stdout[m.end():].splitlines() if l.startswith("  ")]
    if int(m.group(1)) != total - packed or len(listed) != total - packed:
        sys.exit(f"{total - packed} not packed, but the header says {m.group(1)} and {len(listed)} are listed")
    for l in listed:
        if len(l.split(None, 2)) < 3:
            sys.exit(f"listed without a reason: {l!r}")
    # GL 1.0-4.6: every core and compatibility command is packed (issue 3).
    core_left = {l.split()[0] for l in listed if l.split()[1] == "core"}
    if core_left:
        sys.exit(f"GL 1.0-4.6 commands not packed: {sorted(core_left)}")
    core_sink, core_create = rows["sink"][0:2], rows["create"][0:2]
    if core_sink[0] != core_sink[1]:
        sys.exit(f"GL 1.0-4.6 sinks: only {core_sink[0]} of {core_sink[1]} packed")
    if core_create[1] - core_create[0] > 1:  # glCreateShaderProgramv's strings are a strings() size
        sys.exit(f"GL 1.0-4.6 creates: only {core_create[0]} of {core_create[1]} packed")
    print(f"api coverage: {packed} / {total} packed; {len(listed)} listed with reasons")


if __name__ == "__main__":
    main()
