#!/usr/bin/env python3
"""Frames per second of real GL programs, native against glstream, in the same run.

Runs each case alternately natively and through `glstream run CONFIG`, ROUNDS times, and
prints the median fps of each and their ratio. Needs an X display (run it under
tests/harness/with-xvfb when there is none).

  bench/fps_compare.py --glstream build/bin/glstream --config configs/local.toml [--rounds 3]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

GEARS_SECONDS = 11  # glxgears reports every 5 s; two reports per run


def gears(cmd_prefix, size):
    cmd = cmd_prefix + ["glxgears", "-geometry", size]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=GEARS_SECONDS,
                             env=bench_env()).stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
    fps = [float(x) for x in re.findall(r"= ([0-9.]+) FPS", out)]
    return fps[-1] if fps else None


def glmark2(cmd_prefix, size, scene):
    w, h = size.split("x")
    cmd = cmd_prefix + ["glmark2", "-s", f"{w}x{h}", "-b", f"{scene}:duration=4"]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=bench_env()).stdout
    m = re.search(r"FPS: ([0-9.]+)", out)
    return float(m.group(1)) if m else None


def bench_env():
    env = dict(os.environ)
    env["vblank_mode"] = "0"  # Mesa: no vsync for the native runs
    return env


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--glstream", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--size", default="1024x768")
    ap.add_argument("--scenes", default="build:use-vbo=true,texture:texture-filter=linear")
    args = ap.parse_args()

    through = [args.glstream, "run", args.config, "--"]
    cases = [("glxgears", lambda p: gears(p, args.size))]
    for scene in args.scenes.split(","):
        cases.append((f"glmark2 {scene}", lambda p, s=scene: glmark2(p, args.size, s)))

    print(f"{'case':40} {'native fps':>11} {'glstream fps':>13} {'ratio':>7}")
    failed = False
    for name, run in cases:
        native, ours = [], []
        for _ in range(args.rounds):
            n = run([])
            g = run(through)
            if n is None or g is None:
                print(f"{name}: a run printed no fps (native={n}, glstream={g})", file=sys.stderr)
                failed = True
                continue
            native.append(n)
            ours.append(g)
        if native:
            mn, mg = statistics.median(native), statistics.median(ours)
            print(f"{name:40} {mn:11.1f} {mg:13.1f} {mg / mn:7.3f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
