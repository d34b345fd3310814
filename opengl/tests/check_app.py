#!/usr/bin/env python3
"""Runs an app under the interposer on a private Xvfb and checks what reached the chain.

The chain is the opengl_test_counter SPU (counter_spu.cpp); its report lists each GL
function's call count and every window/context protocol call. Checks:
  --count NAME>=N / NAME==N   a call count
  --event REGEX               some protocol event matches
  --stderr-lacks REGEX        the app's stderr never matches
  --stderr-has REGEX          the app's stderr matches
  --stderr-once REGEX         the app's stderr matches exactly once
Exit status 0 only if the app exited 0 and every check held."""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def preload_first():
    """In sanitizer builds, ASan's runtime must come before the instrumented interposer."""
    runtime = os.environ.get("GLS_SANITIZER_PRELOAD", "")
    return runtime + ":" if runtime else ""


def start_xvfb():
    read_fd, write_fd = os.pipe()
    xvfb = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write_fd), "-noreset", "-screen", "0", "1280x1024x24", "+extension", "GLX"],
        pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    number = b""
    with os.fdopen(read_fd, "rb") as f:  # Xvfb writes the display number when it is ready
        while not number.endswith(b"\n"):
            chunk = f.read(1)
            if not chunk:
                raise SystemExit("Xvfb exited before reporting its display")
            number += chunk
    return xvfb, ":" + number.decode().strip()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--interposer", required=True)
    p.add_argument("--spu-dir", required=True)
    p.add_argument("--exit-after-swaps", type=int, default=0)
    p.add_argument("--count", action="append", default=[])
    p.add_argument("--event", action="append", default=[])
    p.add_argument("--stderr-lacks", action="append", default=[])
    p.add_argument("--stderr-has", action="append", default=[])
    p.add_argument("--stderr-once", action="append", default=[])
    p.add_argument("--timeout", type=float, default=120)
    p.add_argument("--config", help="use this config instead of the counter chain")
    p.add_argument("--expect-rc", type=int, default=0)
    p.add_argument("--native", action="store_true", help="run without the interposer (the oracle)")
    p.add_argument("--shim", help="deliver through this folder on LD_LIBRARY_PATH instead of LD_PRELOAD")
    p.add_argument("command", nargs=argparse.REMAINDER)
    a = p.parse_args()
    command = a.command[1:] if a.command and a.command[0] == "--" else a.command

    with tempfile.TemporaryDirectory() as tmp:
        report = os.path.join(tmp, "report.txt")
        config = os.path.join(tmp, "counter.toml")
        with open(config, "w") as f:
            f.write('[[nodes]]\nname = "app"\nkind = "app"\n  [[nodes.spus]]\n  spu = "opengl_test_counter"\n'
                    f'  output = "{report}"\n  exit_after_swaps = {a.exit_after_swaps}\n')
        xvfb, display = start_xvfb()
        try:
            env = dict(os.environ, DISPLAY=display, LD_PRELOAD=preload_first() + os.path.abspath(a.interposer),
                       GLSTREAM_CONFIG=a.config or config, GLSTREAM_SPU_PATH=os.path.abspath(a.spu_dir), vblank_mode="0")
            if a.native:
                del env["LD_PRELOAD"]
            elif a.shim:
                env["LD_PRELOAD"] = preload_first().rstrip(":")
                if not env["LD_PRELOAD"]:
                    del env["LD_PRELOAD"]
                env["LD_LIBRARY_PATH"] = os.path.abspath(a.shim)
            run = subprocess.run(command, env=env, capture_output=True, text=True, timeout=a.timeout)
        finally:
            xvfb.terminate()
            xvfb.wait(timeout=30)
        sys.stdout.write(run.stdout[-4000:])
        sys.stderr.write(run.stderr[-4000:])
        failures = []
        if run.returncode != a.expect_rc:
            failures.append(f"{command[0]} exited with {run.returncode}, want {a.expect_rc}")
        counts, events = {}, []
        if os.path.exists(report):
            for line in open(report):
                kind, _, rest = line.rstrip("\n").partition(" ")
                if kind == "count":
                    name, n = rest.split()
                    counts[name] = int(n)
                elif kind == "event":
                    events.append(rest)
        elif a.count or a.event:
            failures.append("no report from the counter SPU (did the chain get built?)")
        for check in a.count:
            m = re.fullmatch(r"(\w+)(>=|==)(\d+)", check)
            name, op, n = m.group(1), m.group(2), int(m.group(3))
            have = counts.get(name, 0)
            if not (have >= n if op == ">=" else have == n):
                failures.append(f"count {name} is {have}, want {op}{n}")
        for regex in a.event:
            if not any(re.search(regex, e) for e in events):
                failures.append(f"no event matches /{regex}/; events: {events[:20]}")
        for regex in a.stderr_lacks:
            if re.search(regex, run.stderr, re.M):
                failures.append(f"stderr matches /{regex}/")
        for regex in a.stderr_has:
            if not re.search(regex, run.stderr, re.M):
                failures.append(f"stderr lacks /{regex}/")
        for regex in a.stderr_once:
            n = len(re.findall(regex, run.stderr, re.M))
            if n != 1:
                failures.append(f"stderr matches /{regex}/ {n} times, want once")
        interesting = ["glClear", "glXSwapBuffers", "glsSwapBuffers", "glsWindowCreate", "glsContextCreate",
                       "glDrawArrays", "glCallList", "glsWindowSize"]
        print("counts:", {k: counts[k] for k in interesting if k in counts})
        print("events:", events[:12])
        for f in failures:
            print("FAIL:", f)
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
