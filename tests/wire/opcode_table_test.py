#!/usr/bin/env python3
"""The opcode table is append-only: gen_wire.py must refuse a table with an entry
removed or renumbered (naming the command) and accept the committed one.
Usage: opcode_table_test.py GEN_WIRE GL_XML OWN_XML ANNOTATIONS OPCODES"""
import os
import subprocess
import sys
import tempfile

gen, gl_xml, own_xml, annotations, opcodes = sys.argv[1:6]


def run(table_lines, tmp):
    path = os.path.join(tmp, "opcodes.txt")
    with open(path, "w") as f:
        f.writelines(table_lines)
    return subprocess.run([sys.executable, gen, "--gl-xml", gl_xml, "--own-xml", own_xml, "--annotations", annotations,
                           "--opcodes", path, "--out-dir", os.path.join(tmp, "out")], capture_output=True, text=True)


with open(opcodes) as f:
    lines = f.readlines()
failures = []
with tempfile.TemporaryDirectory() as tmp:
    r = run(lines, tmp)
    if r.returncode != 0:
        failures.append(f"the committed table is refused: {r.stderr}")
    victim = lines[100].split()[1]
    removed = lines[:100] + lines[101:]
    r = run(removed, tmp)
    if r.returncode == 0 or lines[101].split()[1] not in r.stderr:
        failures.append(f"removing {victim} was not refused by name: rc={r.returncode} {r.stderr}")
    swapped = list(lines)
    a, b = swapped[200].split()[1], swapped[201].split()[1]
    swapped[200], swapped[201] = f"202 {b}\n", f"201 {a}\n"
    r = run(swapped, tmp)
    if r.returncode == 0 or b not in r.stderr:
        failures.append(f"renumbering {b} was not refused by name: rc={r.returncode} {r.stderr}")
    gone = list(lines)
    gone[300] = gone[300].split()[0] + " glNoSuchCommandEver\n"
    r = run(gone, tmp)
    if r.returncode == 0 or "glNoSuchCommandEver" not in r.stderr:
        failures.append(f"an entry not in the model was not refused: rc={r.returncode} {r.stderr}")
# Swapping two names while keeping the numbers cannot be seen in the file alone: compare
# with the committed table, of which the working table must be an extension.
repo = os.path.dirname(os.path.dirname(os.path.abspath(opcodes)))
rel = os.path.relpath(opcodes, os.path.dirname(repo))
git = subprocess.run(["git", "-C", os.path.dirname(repo), "show", f"HEAD:{rel}"], capture_output=True, text=True)
if git.returncode == 0:
    committed = git.stdout.splitlines(keepends=True)

    # A reserved transport slot may be given its meaning (wire.Reserved9 -> wire.Run): the
    # number was never used by anything else, so no peer can misread it. A command that
    # left the model keeps its number as retired.NAME (glapi/annotations/README.md).
    def same_entry(now, then):
        number, name = then.split()[0], then.split()[1]
        return now == then or now == f"{number} retired.{name}\n" or (
            name == f"wire.Reserved{number}" and now.split()[0] == number and now.split()[1].startswith("wire."))
    if len(lines) < len(committed) or not all(same_entry(x, y) for x, y in zip(lines, committed)):
        first = next((i for i, (x, y) in enumerate(zip(lines, committed)) if not same_entry(x, y)), len(lines))
        failures.append(f"{opcodes}: line {first + 1} differs from the committed table: opcodes are append-only")
else:
    print("note: no committed opcode table to compare with (not in git yet)")
for f in failures:
    print("FAIL:", f)
print("opcode table checks:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
