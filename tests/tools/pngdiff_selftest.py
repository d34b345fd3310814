#!/usr/bin/env python3
"""Self-test of the image oracle: pngdiff must report equal images as equal and
every kind of difference as different, with the documented exit codes.

usage: pngdiff_selftest.py PNGDIFF PNGSTAT
"""
import struct
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path


def write_png(path, width, height, pixel, colour_type=6):
    """Writes a PNG; pixel(x, y) gives an RGBA tuple. colour_type 2 writes RGB."""
    channels = 4 if colour_type == 6 else 3
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # filter: none
        for x in range(width):
            raw.extend(pixel(x, y)[:channels])

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                           chunk(b"IDAT", zlib.compress(bytes(raw))) + chunk(b"IEND", b""))


failures = []


def check(name, command, want_rc, want_text=None):
    result = subprocess.run(command, capture_output=True, text=True, timeout=20)
    output = result.stdout + result.stderr
    ok = result.returncode == want_rc and (want_text is None or want_text in output)
    print(f"{'ok  ' if ok else 'FAIL'} {name}: rc={result.returncode} (want {want_rc}) {output.strip()}")
    if not ok:
        failures.append(name)


def main():
    pngdiff, pngstat = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        base = lambda x, y: (x * 20 % 256, y * 30 % 256, 77, 255)
        write_png(t / "a.png", 7, 5, base)
        write_png(t / "a_rgb.png", 7, 5, base, colour_type=2)  # same pixels, RGB file
        write_png(t / "b.png", 7, 5, lambda x, y: (base(x, y)[0] + (3 if (x, y) == (4, 2) else 0),) + base(x, y)[1:])
        write_png(t / "c.png", 7, 5, lambda x, y: base(x, y)[:3] + (254 if (x, y) == (6, 4) else 255,))
        write_png(t / "small.png", 6, 5, base)
        write_png(t / "black.png", 4, 4, lambda x, y: (0, 0, 0, 255))
        (t / "broken.png").write_bytes(b"not a png")

        check("identical", [pngdiff, t / "a.png", t / "a.png"], 0, "equal")
        check("same pixels, RGB file", [pngdiff, t / "a.png", t / "a_rgb.png"], 0, "equal")
        check("one pixel off by 3", [pngdiff, t / "a.png", t / "b.png"], 1, "1 of 35 pixels differ")
        check("first difference named", [pngdiff, t / "a.png", t / "b.png"], 1, "(4,2)")
        check("max delta named", [pngdiff, t / "a.png", t / "b.png"], 1, "max channel delta 3")
        check("within tolerance 3", [pngdiff, t / "a.png", t / "b.png", "--tolerance", "3"], 0)
        check("beyond tolerance 2", [pngdiff, t / "a.png", t / "b.png", "--tolerance", "2"], 1)
        check("alpha difference", [pngdiff, t / "a.png", t / "c.png"], 1, "(6,4)")
        check("sizes differ", [pngdiff, t / "a.png", t / "small.png"], 1, "7x5")
        check("unreadable file named", [pngdiff, t / "a.png", t / "broken.png"], 2, "broken.png")
        check("missing file named", [pngdiff, t / "missing.png", t / "a.png"], 2, "missing.png")
        check("diff image written", [pngdiff, t / "a.png", t / "b.png", "--diff", t / "d.png"], 1)
        check("diff image readable", [pngstat, t / "d.png"], 0, "7x5, 35 non-black")
        check("pngstat black", [pngstat, t / "black.png", "--require-nonblack"], 1, "entirely black")
        check("pngstat nonblack", [pngstat, t / "a.png", "--require-nonblack"], 0, "35 non-black")
    if failures:
        print(f"{len(failures)} check(s) failed: {', '.join(failures)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
