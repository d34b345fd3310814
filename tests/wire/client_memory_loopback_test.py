#!/usr/bin/env python3
"""Runs a test app through configs/loopback.toml and fails if the loopback SPU reports a
client-memory command (client arrays, draws, pixel transfers and pixel store, buffer
maps) as "not packed": those must all be on the wire (packer/client_memory). Whether the
picture equals native is integration.loopback.APP's job; this checks the stderr.

usage: client_memory_loopback_test.py GLSTREAM CONFIG -- APP ARGS...   (under with-xvfb)
"""
import re
import subprocess
import sys

CLIENT_MEMORY = re.compile(
    r"^gl(\w*Pointer\w*|EnableClientState|DisableClientState|ClientActiveTexture\w*|InterleavedArrays|"
    r"ArrayElement\w*|Draw\w*|MultiDraw\w*|PixelStore[if]|(Compressed)?Tex(Sub)?Image[123]D|DrawPixels|Bitmap|"
    r"PolygonStipple|ReadPixels|GetTexImage|PixelMap\w+|(Map|Unmap)(Named)?Buffer\w*|FlushMapped\w*|"
    r"(Named)?Buffer(Sub)?Data\w*|(Named)?BufferStorage|(Push|Pop)ClientAttrib|(Enable|Disable)VertexAttribArray\w*|"
    r"VertexAttribDivisor\w*|BindBuffer\w*|BindVertexArray)$")
NOT_PACKED = re.compile(r"\[loopback\]: (\w+) is not packed")


def main():
    if "--" not in sys.argv or sys.argv.index("--") != 3:
        sys.exit(__doc__)
    glstream, config = sys.argv[1], sys.argv[2]
    app = sys.argv[4:]
    run = subprocess.run([glstream, "run", config, "--"] + app, capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        print(run.stdout + run.stderr)
        sys.exit(f"client_memory_loopback_test: {' '.join(app)} exited with {run.returncode}")
    reported = [m.group(1) for m in NOT_PACKED.finditer(run.stderr)]
    offending = [name for name in reported if CLIENT_MEMORY.match(name)]
    if offending:
        print(run.stderr)
        sys.exit("client_memory_loopback_test: client-memory commands passed unpacked: " + ", ".join(offending))
    errors = [line for line in run.stderr.splitlines() if "glstream error" in line]
    if errors:
        print(run.stderr)
        sys.exit("client_memory_loopback_test: errors on stderr")
    # Proof that the check looks at real output: the run reported something else or nothing.
    print(f"client_memory_loopback_test: {app[0]}: no client-memory command unpacked "
          f"({len(reported)} other commands reported: {', '.join(sorted(set(reported))) or 'none'})")


if __name__ == "__main__":
    main()
