#!/bin/sh
# glxgears through the interposer and a render-only chain on BACKEND: 50 frames, the last
# saved; the PNG must show all three gears (red, green and blue pixels), as glxgears does
# natively. Usage: glxgears_frames.sh GLSTREAM_BINARY CONFIG BACKEND OUT_DIR
set -eu
glstream=$1 config=$2 backend=$3 out=$4
rm -rf "$out"
timeout 60 "$glstream" run "$config" --set "render.backend=\"$backend\"" --set render.exit_after_frames=50 \
  --set "render.save_frames=\"$out/f-%03d.png\"" --set 'render.save_which="last"' -- glxgears
python3 - "$out/f-049.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
width, height, depth, kind = struct.unpack(">IIBB", data[16:26])
assert (depth, kind) == (8, 6), "expected RGBA8"
idat, i = b"", 8
while i < len(data):
    n = struct.unpack(">I", data[i:i + 4])[0]
    if data[i + 4:i + 8] == b"IDAT":
        idat += data[i + 8:i + 8 + n]
    i += 12 + n
raw, stride = zlib.decompress(idat), width * 4
rows, prev = [], bytearray(stride)
for y in range(height):  # undo PNG row filters
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - 4] if x >= 4 else 0
        b, c = prev[x], prev[x - 4] if x >= 4 else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line)
    prev = line
count = {"red": 0, "green": 0, "blue": 0}
for line in rows:
    for x in range(0, stride, 4):
        r, g, b, alpha = line[x:x + 4]
        if r > 120 and g < 60 and b < 60: count["red"] += 1
        if g > 120 and r < 60 and b < 60: count["green"] += 1
        if b > 120 and r < 60 and g < 60: count["blue"] += 1
total = width * height
for colour, n in count.items():
    if n < total // 50: sys.exit(f"{sys.argv[1]}: only {n} {colour} pixels of {total}: no {colour} gear")
print(f"{sys.argv[1]}: {width}x{height}, gears present {count}")
PY
