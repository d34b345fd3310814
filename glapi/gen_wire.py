#!/usr/bin/env python3
"""Generates the wire protocol's per-command code from the API model and the annotations.

Inputs: gl.xml and glapi/glstream.xml (the same API model gen_glapi.py reads, in the same
order), glapi/annotations/wire.toml (classes, sizes, pname tables) and
glapi/annotations/opcodes.txt (the stable, append-only opcode table, kept in git).

Outputs, in OUT_DIR (the build tree; nothing generated is committed):
  glstream/wire_model.h     opcodes, classes, the opcode-table hash
  wire_model.cpp            per-function class/opcode/reason table, opcode -> function id
  glstream/wire_sizes.h     one size function per variable-size parameter (packer AND unpacker)
  wire_pack.cpp             the packing dispatch table's filler
  wire_pack_part<k>.cpp     pack functions, reply decoders and the packing dispatch entries,
                            spread over --pack-parts files
  glstream/wire_pack_records.h  declarations of the pack functions
  wire_unpack.cpp           the decoder's opcode -> function tables
  wire_unpack_part<k>.cpp   the bounds-checked record decoders, one function per opcode,
                            spread over --unpack-parts files
  wire_test_cases.inc       tests: recorder entries and random-argument calls per opcode

--update appends commands missing from opcodes.txt to it (CMake target update-opcodes).
Without it, a table whose entries were renumbered or removed is refused (exit 1, naming
the command), and commands without an opcode are classified unsupported.

Standard library only (Python 3.11: tomllib); CMake runs it at build time.
"""
import argparse
import fnmatch
import hashlib
import os
import re
import sys
import tomllib
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_glapi as model  # noqa: E402  (the one parser of gl.xml)
import wire_names_out  # noqa: E402  (which query outputs are object names)

CLASSES = ["sink", "get", "client", "create", "sync", "map", "unsupported"]
# Opcodes 1..RESERVED are transport records (docs/wire-protocol.md §3); GL commands follow.
TRANSPORT = ["wire.Nop", "wire.Blob", "wire.Chunk", "wire.Token", "wire.Hello", "wire.HelloReply",
             "wire.Error", "wire.Reply", "wire.Run", "wire.Reserved10", "wire.Reserved11",
             "wire.Reserved12", "wire.Reserved13", "wire.Reserved14", "wire.Reserved15", "wire.Reserved16"]
NULL_MARK = 0xFFFFFFFF

KIND_SIZE = {
    "GLS_KIND_BOOLEAN": 1, "GLS_KIND_INT8": 1, "GLS_KIND_UINT8": 1,
    "GLS_KIND_INT16": 2, "GLS_KIND_UINT16": 2,
    "GLS_KIND_INT32": 4, "GLS_KIND_UINT32": 4, "GLS_KIND_ENUM": 4, "GLS_KIND_BITFIELD": 4,
    "GLS_KIND_FLOAT": 4,
    "GLS_KIND_INT64": 8, "GLS_KIND_UINT64": 8, "GLS_KIND_DOUBLE": 8,
}


def fail(msg):
    sys.exit(f"gen_wire: error: {msg}")


# ---------------------------------------------------------------- opcode table
def read_opcodes(path):
    """opcodes.txt: line k is "k NAME" (k = opcode, from 1). Returns the names in order."""
    names = []
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            parts = line.split()
            if len(parts) != 2 or not parts[0].isdigit():
                fail(f"{path}:{lineno}: expected 'OPCODE NAME', got {line.strip()!r}")
            number, name = int(parts[0]), parts[1]
            if number != lineno:
                fail(f"{path}:{lineno}: {name} has opcode {number} but sits on line {lineno}: opcodes are "
                     f"append-only; an entry was removed, inserted or renumbered. Restore the table "
                     f"(git checkout glapi/annotations/opcodes.txt) and add new commands with the "
                     f"update-opcodes target only")
            names.append(name)
    return names


def check_and_update_opcodes(path, commands, update):
    names = read_opcodes(path) if os.path.exists(path) else []
    if not names and not update:
        fail(f"{path} is missing or empty; create it with the update-opcodes target")
    for i, t in enumerate(TRANSPORT):
        if i < len(names) and names[i] != t:
            fail(f"{path}:{i + 1}: the reserved transport opcode {i + 1} must be {t}, found {names[i]}")
    seen = {}
    for i, n in enumerate(names):
        if n in seen:
            fail(f"{path}:{i + 1}: {n} appears twice (first on line {seen[n]})")
        seen[n] = i + 1
    model_names = {c.name for c in commands}
    for i, n in enumerate(names):
        if n.startswith("wire.") or n.startswith("retired."):
            continue
        if n not in model_names:
            fail(f"{path}:{i + 1}: {n} has opcode {i + 1} but is no longer in the API model; its number may "
                 f"never be reused: rename the line to 'retired.{n}' (keeping its number)")
    missing = [c.name for c in commands if c.name not in seen]
    if update:
        new = list(names) or []
        if not new:
            new = list(TRANSPORT)
        new += [n for n in missing if n not in new]
        if new != names:
            with open(path, "w") as f:
                for i, n in enumerate(new):
                    f.write(f"{i + 1} {n}\n")
            print(f"gen_wire: {path}: appended {len(new) - len(names)} opcodes")
        names = new
        missing = []
    elif missing:
        print(f"gen_wire: warning: {len(missing)} commands have no opcode (first: {missing[0]}); they are "
              f"unsupported until the update-opcodes target appends them", file=sys.stderr)
    return {n: i + 1 for i, n in enumerate(names)}, names


# ---------------------------------------------------------------- sizes
class Size:
    """How many elements a pointer parameter points at. kind: const, param, table, strlen,
    label, attribs; factor/param/table describe the expression."""

    def __init__(self, kind, const=1, param=None, table=None, key=None, lengths=None, key2=None, counts=()):
        self.kind, self.const, self.param, self.table, self.key = kind, const, param, table, key
        self.lengths = lengths  # strings(N, L): the const GLint* L of per-string lengths
        self.key2 = key2        # pixel(F, T): key is the format, key2 the type
        self.counts = list(counts)  # map(T, stride, order[, vstride, vorder]): strides and orders

    def params_used(self):
        return [p for p in (self.param, self.key, self.key2) if p] + self.counts


# Sizes computed by a size function (an element count from the scalars), as opposed to
# strings, labels and attribute lists, whose length the data itself says.
COUNTED = ("const", "param", "table", "pixel", "map")
# pixel(F, T): the bytes of ONE pixel of format F and type T (glClearBufferData,
# glClearTexImage): components(F) x bytes(T), or the whole pixel for a packed type.
PIXEL_TABLES = ("PixelFormatComponents", "PixelTypeBytes", "PixelTypePacked")


def parse_size(expr, cmd, tables, where):
    names = {p.name for p in cmd.params}
    e = expr.replace(" ", "")
    if e in ("strlen", "attribs"):
        return Size(e)
    m = re.fullmatch(r"strings\((\w+)(?:,(\w+))?\)", e)
    if m and m.group(1) in names and (m.group(2) is None or m.group(2) in names):
        return Size("strings", param=m.group(1), lengths=m.group(2))
    m = re.fullmatch(r"pixel\((\w+),(\w+)\)", e)
    if m and m.group(1) in names and m.group(2) in names:
        missing = [t for t in PIXEL_TABLES if t not in tables]
        if missing:
            fail(f"{where}: pixel() needs the tables {', '.join(missing)} in wire.toml")
        return Size("pixel", key=m.group(1), key2=m.group(2))
    m = re.fullmatch(r"map\((\w+),(\w+),(\w+)(?:,(\w+),(\w+))?\)", e)
    if m and all(g in names for g in m.groups() if g):
        if "MapComponents" not in tables:
            fail(f"{where}: map() needs the table MapComponents in wire.toml")
        return Size("map", key=m.group(1), counts=[g for g in m.groups()[1:] if g])
    m = re.fullmatch(r"label\((\w+)\)", e)
    if m and m.group(1) in names:
        return Size("label", param=m.group(1))
    if e.isdigit():
        return Size("const", const=int(e))
    if e in names:
        return Size("param", param=e)
    m = re.fullmatch(r"(\w+)\*(\d+)", e) or re.fullmatch(r"(\d+)\*(\w+)", e)
    if m:
        a, b = m.groups()
        p, n = (a, b) if b.isdigit() else (b, a)
        if p in names:
            return Size("param", param=p, const=int(n))
    m = re.fullmatch(r"(?:(\w+)\*)?(\w+)\((\w+)\)", e)
    if m and m.group(2) in tables and m.group(3) in names and (m.group(1) is None or m.group(1) in names):
        return Size("table", param=m.group(1), table=m.group(2), key=m.group(3))
    return None if where is None else fail(f"{where}: cannot read size expression {expr!r}")


# ---------------------------------------------------------------- classification
class Wire:
    """What the generator knows about one command on the wire."""

    def __init__(self, cmd):
        self.cmd = cmd
        self.cls = None
        self.reason = ""
        self.opcode = 0
        self.sizes = {}  # param name -> Size
        self.packable = False
        # create class: ("array", type, param) for glGen*(n, names), ("ret", type) for a
        # returned GLuint name, ("sync",) for glFenceSync; extra: the field that carries
        # a returned name (the client's choice) in the record.
        self.create = None
        self.extra = None
        self.names_out = []  # wire_names_out.NameOutput: outputs the server translates back


class ExtraParam:
    """A record field that is not a GL parameter: the name a create command returns."""

    def __init__(self, name, base):
        self.name, self.base, self.ctype = name, base, base
        self.pointer = self.const = False
        self.length = self.group = ""


CLIENT_RE = re.compile(r"^gl(?!Get)\w*Pointer(v|Ext)?(ARB|EXT|NV|ATI|IBM|INTEL|APPLE|SUN|OES)?$")
MAP_RE = re.compile(r"^gl(Map|Unmap)(Named)?Buffer|^glFlushMapped(Named)?BufferRange")


def base_kind(p):
    return model.SCALAR_KINDS.get(p.base)


# Queries that return a string the client must keep (docs §5): the reply is the string.
RETURNED_STRINGS = {"glGetString", "glGetStringi"}
QUERY_CLASSES = ("get", "sync")
# Probed queries (docs §3a, glstream/wire_written.h): the server runs them into outputs
# pre-filled with a pattern (twice when needed) and the reply says which units GL wrote,
# so a query GL refuses leaves the application's memory as it was. Every `get` with an
# output is probed: glGet*/glIs*/glAre* have no effect but the error GL raises, which a
# second run raises again while GL still holds the first. Not probed, run once, every
# output copied whole: `sync` commands (they act: glRenderMode, glDeletePerfMonitorsAMD),
# glstream's own queries that say what they wrote themselves (a `written` output), and
# the queries below.
PROBE_EXCLUDED = {
    # They remove the messages they return from the log: a second run would lose them.
    "glGetDebugMessageLog", "glGetDebugMessageLogARB", "glGetDebugMessageLogAMD",
}
# Probed with each output one unit (GL writes all of it or nothing; these may be
# megabytes, whose one bit per byte would cost a second run whenever any byte is 0xAA).
PROBE_WHOLE = {"glGetBufferSubData", "glGetBufferSubDataARB", "glGetNamedBufferSubData"}
# A glstream query that is an application's query with a translated argument.
PROBE_OWN = {"glsGetObjectPtrLabel"}


def is_output(p):
    return p.pointer and not p.const


def probed(w):
    """Whether the query's reply carries a written map (PROBE_* above)."""
    c = w.cmd
    if w.cls not in QUERY_CLASSES or c.name in RETURNED_STRINGS or not any(is_output(p) for p in c.params):
        return False
    return (w.cls == "get" and c.name not in PROBE_EXCLUDED) or c.name in PROBE_OWN


def unsized_output(w, p):
    """A probed query's output sized by a table's answer for an enum (a glGet pname): an
    enum the table lacks travels as kUnsizedMark rather than being refused, and GL's
    answer, up to kUnsizedOutputBytes, comes back with the written map (docs §3a), so GL
    decides what an unknown pname means (its error, or its values)."""
    return probed(w) and wire_out(w, p) and w.sizes[p.name].kind == "table"


def probe_unit_expr(w, p):
    """The bytes of one unit of output p in the written map (0: the whole output)."""
    return "0" if w.cmd.name in PROBE_WHOLE else elem_size_expr(p)


def find_size(cmd, p, ann, tables):
    for pattern, expr in ann.get("size", {}).items():
        cglob, _, pname = pattern.partition(".")
        if pname == p.name and fnmatch.fnmatchcase(cmd.name, cglob):
            return parse_size(expr, cmd, tables, f"wire.toml [size] {pattern!r} for {cmd.name}")
    L = p.length
    if L and not L.startswith("COMPSIZE") and L != p.name:
        return parse_size(L, cmd, tables, None)
    if not L and p.base in ("GLchar", "GLcharARB") and p.const:
        return Size("strlen")
    return None


def classify(cmd, ann, tables, origin):
    w = Wire(cmd)
    name = cmd.name
    returns = cmd.ret != "void"
    outputs = [p for p in cmd.params if is_output(p)]
    if name in ann.get("class", {}):
        w.cls = ann["class"][name]
        if w.cls not in CLASSES:
            fail(f"wire.toml [class] {name} = {w.cls!r}: not one of {', '.join(CLASSES)}")
    elif MAP_RE.search(name):
        w.cls = "map"
    elif CLIENT_RE.match(name):
        w.cls = "client"
    elif (name.startswith("glGen") or name.startswith("glCreate")) and (returns or outputs):
        w.cls = "create"
    elif returns or outputs:
        w.cls = "get" if re.match(r"^gl(Get|Is|Are)", name) else "sync"
    else:
        w.cls = "sink"
    if w.cls == "create":
        shape = create_shape(cmd, outputs, returns)
        if isinstance(shape, str):
            w.reason = shape
            return w
        w.create = shape
        if shape[0] == "ret":
            w.extra = ExtraParam("gls_name", "GLuint")
        elif shape[0] == "sync":
            w.extra = ExtraParam("gls_sync", "GLuint64")
    elif w.cls not in ("sink",) + QUERY_CLASSES:
        w.reason = f"class {w.cls}: not packed yet"
        return w
    query = w.cls in QUERY_CLASSES
    for pattern, reason in ann.get("unsupported", {}).items():
        if fnmatch.fnmatchcase(name, pattern):
            return cannot(w, reason)
    if query and returns:
        if cmd.ret_pointer:
            if name not in RETURNED_STRINGS:
                return cannot(w, f"returns a pointer ({cmd.ret})")
        elif model.SCALAR_KINDS.get(cmd.ret_base) not in KIND_SIZE:
            return cannot(w, f"returns {cmd.ret}, an opaque handle (needs name translation)")
    # Packable when every parameter can travel by value and every array has a size.
    for p in cmd.params:
        where = f"{name}.{p.name}"
        if not p.pointer:
            if base_kind(p) not in KIND_SIZE and not is_sync(p):
                return cannot(w, f"{p.name}: {p.ctype} is an opaque handle (needs name translation)")
            continue
        size = find_size(cmd, p, ann, tables)
        if p.ctype.count("*") > 1 and not (size and size.kind == "strings"):
            return cannot(w, f"{p.name}: pointer to pointers ({p.ctype}) not packed yet")
        if size and size.kind == "strings" and (p.base not in ("GLchar", "GLcharARB") or not p.const):
            fail(f"{where}: a strings size needs const GLchar* const*, not {p.ctype}")
        if p.base != "void" and base_kind(p) not in KIND_SIZE:
            return cannot(w, f"{p.name}: points at {p.base}")
        if size is None:
            what = "output " if is_output(p) else ""
            return cannot(w, f"{what}{p.name}: len {p.length or '(none)'!r} not sized yet")
        if is_output(p) and size.kind not in COUNTED:
            return cannot(w, f"output {p.name}: a {size.kind} size cannot bound what GL writes")
        if size.kind in ("strlen", "label") and p.base not in ("GLchar", "GLcharARB", "GLubyte", "void"):
            fail(f"{where}: {size.kind} size on a non-character pointer")
        if size.kind == "attribs" and p.base != "GLint":
            fail(f"{where}: attribs size on a non-GLint pointer")
        for used in size.params_used():
            q = next(q for q in cmd.params if q.name == used)
            if q.pointer or base_kind(q) not in KIND_SIZE:
                return cannot(w, f"{p.name}: size from {used}, which is not a scalar")
        w.sizes[p.name] = size
    w.packable = True
    return w


# gl.xml's class= attribute on names -> NameType (packer/include/glstream/wire_names.h).
NAME_TYPES = {
    "texture": "kTexture", "buffer": "kBuffer", "renderbuffer": "kRenderbuffer", "sampler": "kSampler",
    "shader": "kShaderProgram", "program": "kShaderProgram", "sync": "kSync", "display list": "kDisplayList",
    "framebuffer": "kFramebuffer", "vertex array": "kVertexArray", "query": "kQuery",
    "transform feedback": "kTransformFeedback", "program pipeline": "kProgramPipeline",
}


def name_type(cmd, p):
    """The NameType of a parameter that holds object names, or None."""
    cls = getattr(cmd, "param_classes", {}).get(p.name)
    return NAME_TYPES.get(cls) if cls else None


def is_sync(p):
    return p.base == "GLsync" and not p.pointer


def create_shape(cmd, outputs, returns):
    """How a create command travels, or the reason it cannot yet."""
    if returns:
        if outputs:
            return "create: returns a name and writes outputs (not packed yet)"
        if cmd.ret_base == "GLsync":
            return ("sync",)
        t = NAME_TYPES.get(getattr(cmd, "ret_class", None) or "")
        if cmd.ret_base == "GLuint" and not cmd.ret_pointer and t:
            return ("ret", t)
        return f"create: returns {cmd.ret} (no name class in gl.xml)"
    if len(outputs) == 1 and outputs[0].base == "GLuint" and outputs[0].ctype.count("*") == 1:
        t = name_type(cmd, outputs[0])
        if t:
            return ("array", t, outputs[0].name)
    return "create: writes no single array of named objects (not packed yet)"


def cannot(w, reason):
    """Not packable: a sink becomes `unsupported`; a query keeps its class (get/sync) and
    is listed as not packed, with the reason."""
    if w.cls == "sink":
        w.cls = "unsupported"
    w.reason = reason
    return w


# ---------------------------------------------------------------- layout
def align(n, a):
    return (n + a - 1) // a * a


def wire_params(w):
    """The record's fields: the command's parameters, then a create's returned name."""
    return list(w.cmd.params) + ([w.extra] if w.extra else [])


def wire_out(w, p):
    """An output on the wire (capacity in the record, bytes in the reply). A create's
    names array is written by the client and travels as an input."""
    return is_output(p) and not (w.create and w.create[0] == "array" and p.name == w.create[2])


def layout(w):
    """Offsets of each scalar and each pointer's u32 byte-count word, from the record start
    (the 8-byte header comes first). Returns (fields, fixed_size)."""
    off = 8
    fields = []
    for p in wire_params(w):
        size = 4 if p.pointer else 8 if is_sync(p) else KIND_SIZE[base_kind(p)]
        off = align(off, size)
        fields.append((p, off, size))
        off += size
    return fields, align(off, 8)


# The widest argument block a wire.Run may hold: kMaxRunBlockBytes in
# packer/include/glstream/wire_run.h (the generated packer checks that they agree).
MAX_RUN_BLOCK = 120


def run_block(w):
    """E, the bytes of one call's argument block in a wire.Run (docs/wire-protocol.md §2a),
    or 0 when the command's calls never form runs: only packable sinks whose parameters
    are all scalars (no pointers, no GLsync, no return value, no created name), and at
    least one, since anything else has arrays, a reply, a created name or nothing to carry.
    A block holds the plain record's fields from its offset 8 on, at the same offsets, and
    is padded to a multiple of its widest field (at least 4), so that every field of every
    block of a run (whose blocks start 8-aligned) stays naturally aligned."""
    c = w.cmd
    if not w.packable or w.cls != "sink" or c.ret != "void" or w.create or w.extra or not c.params:
        return 0
    if any(p.pointer or is_sync(p) for p in c.params):
        return 0
    fields, _ = layout(w)
    end = max(off + size for _, off, size in fields) - 8
    e = align(end, max([4] + [size for _, _, size in fields]))
    return e if e <= MAX_RUN_BLOCK else 0


def elem_size_expr(p):
    return "1" if p.base == "void" else f"sizeof({p.base})"


def c_ident(s):
    return re.sub(r"\W", "_", s)


# ---------------------------------------------------------------- emitters
def emit_sizes(wires, tables, enum_values):
    out = ["/* Generated by glapi/gen_wire.py. Do not edit.",
           " * One size function per variable-size parameter, used by the packer AND the unpacker:",
           " * the element count (bytes for void*), or -1 when an enum that decides it is unknown. */",
           "#pragma once", "#include <stdint.h>", '#include "glstream/gl_api.h"', ""]
    for tname, entries in tables.items():
        out.append(f"static inline int64_t gls_wire_table_{tname}(uint32_t e) {{")
        out.append("  switch (e) {")
        by_value = {}
        for ename, count in entries.items():
            if ename not in enum_values:
                fail(f"wire.toml [tables.{tname}]: unknown enum {ename}")
            v = enum_values[ename]
            if v in by_value and by_value[v][1] != count:
                fail(f"wire.toml [tables.{tname}]: {ename} and {by_value[v][0]} share value 0x{v:X} but differ")
            by_value[v] = (ename, count)
        for v, (ename, count) in sorted(by_value.items()):
            out.append(f"    case 0x{v:X}u: return {count}; /* {ename} */")
        out.append("    default: return -1;\n  }\n}")
    if all(t in tables for t in PIXEL_TABLES):
        out.append("/* Bytes of one pixel of (format, type): a packed type is the whole pixel. */")
        out.append("static inline int64_t gls_wire_pixel_bytes(uint32_t format, uint32_t type) {")
        out.append("  if (gls_wire_table_PixelTypePacked(type) > 0) return gls_wire_table_PixelTypeBytes(type);")
        out.append("  int64_t gls_c = gls_wire_table_PixelFormatComponents(format), gls_b = gls_wire_table_PixelTypeBytes(type);")
        out.append("  return gls_c < 0 || gls_b < 0 ? -1 : gls_c * gls_b;")
        out.append("}")
    if "MapComponents" in tables:
        out.append("/* Elements an evaluator map reads: control point (i, j) at i*ustride + j*vstride, k")
        out.append(" * components each. An order outside 1..64 or a stride below k is GL's INVALID_VALUE and")
        out.append(" * reads nothing (64: above every GL_MAX_EVAL_ORDER we know; Mesa's is 30). */")
        out.append("static inline int64_t gls_wire_map_points(int64_t k, int64_t us, int64_t uo, int64_t vs, int64_t vo) {")
        out.append("  if (k < 0) return -1;")
        out.append("  if (uo < 1 || vo < 1 || uo > 64 || vo > 64 || us < k || vs < k) return 0;")
        out.append("  return (uo - 1) * us + (vo - 1) * vs + k;")
        out.append("}")
    for w in wires:
        if not w.packable:
            continue
        for pname, s in w.sizes.items():
            if s.kind not in COUNTED:
                continue
            args = ", ".join(f"{p.ctype} {p.name}" for p in w.cmd.params if not p.pointer) or "void"
            out.append(f"static inline int64_t gls_wire_count_{w.cmd.name}_{pname}({args}) {{")
            for p in w.cmd.params:
                if not p.pointer:
                    out.append(f"  (void){p.name};")
            if s.kind == "const":
                out.append(f"  return {s.const};")
            elif s.kind == "pixel":
                out.append(f"  return gls_wire_pixel_bytes((uint32_t){s.key}, (uint32_t){s.key2});")
            elif s.kind == "map":
                out.append(f"  const int64_t gls_k = gls_wire_table_MapComponents((uint32_t){s.key});")
                us, uo = s.counts[0], s.counts[1]
                vs, vo = (s.counts[2], s.counts[3]) if len(s.counts) == 4 else ("gls_k", "1")
                out.append(f"  return gls_wire_map_points(gls_k, {us}, {uo}, {vs}, {vo});")
            else:
                factor = "1"
                if s.param:
                    out.append(f"  int64_t gls_n = (int64_t){s.param};")
                    out.append("  if (gls_n < 0) gls_n = 0; /* GL raises INVALID_VALUE and reads nothing */")
                    factor = "gls_n"
                if s.kind == "param":
                    out.append(f"  return {factor} * {s.const};")
                else:
                    out.append(f"  int64_t gls_per = gls_wire_table_{s.table}((uint32_t){s.key});")
                    out.append("  if (gls_per < 0) return -1;")
                    out.append(f"  return {factor} * gls_per;")
            out.append("}")
    return "\n".join(out) + "\n"


def scalar_args(w):
    return ", ".join(p.name for p in w.cmd.params if not p.pointer)


def blob_param(idx, p):
    """Large arrays of this parameter may travel as a blob (a separate message part):
    void* inputs only (images, buffer data), so a receiver needs no alignment."""
    return p.pointer and p.const and p.base == "void" and idx < 32


def ret_info(w):
    """(C type, bytes) of a query's scalar return value in the reply; None if it has none
    (void, or a returned string, whose reply is the string)."""
    c = w.cmd
    if c.ret == "void" or c.ret_pointer or w.create:
        return None
    return c.ret_base, KIND_SIZE[model.SCALAR_KINDS[c.ret_base]]


def counted_bytes(w, p, target, on_fail, indent):
    """Code that sets `target` to the byte count of array p from its size function."""
    return [f"{indent}{{ int64_t gls_n = gls_wire_count_{w.cmd.name}_{p.name}({scalar_args(w)});",
            f"{indent}  if (gls_n < 0 || !checked_bytes(gls_n, {elem_size_expr(p)}, &{target})) {on_fail} }}"]


def emit_run_append(w, o):
    """append_<command>: the call's argument block written straight into the open wire.Run
    of its calls (Writer::run_block), false when there is none with room. Inlined into the
    packing entry and the pack function: the per-call fast path of immediate mode."""
    c = w.cmd
    block = run_block(w)
    fields, _ = layout(w)
    o.append(f"[[gnu::always_inline]] static inline bool append_{c.name}(Writer& gls_w{''.join(', ' + p.ctype + ' ' + p.name for p in c.params)}) {{")
    o.append(f"  uint8_t* gls_b = gls_w.run_block(OP_{c.name}, {block});")
    o.append("  if (!gls_b) return false;")
    covered = sum(size for _, _, size in fields)
    if covered != block:  # gaps between fields or after the last: zero, never stale bytes
        o.append(f"  std::memset(gls_b, 0, {block});")
    for p, off, size in fields:
        o.append(f"  std::memcpy(gls_b + {off - 8}, &{p.name}, {size});")
    o.append("  return true;")
    o.append("}")


def emit_pack_function(w, o):
    c = w.cmd
    fields, fixed = layout(w)
    if run_block(w):
        emit_run_append(w, o)
    o.append(f"bool pack_{c.name}(Writer& gls_w{''.join(', ' + p.ctype + ' ' + p.name for p in wire_params(w))}) {{")
    if run_block(w):
        o.append(f"  if (append_{c.name}(gls_w, {', '.join(p.name for p in c.params)})) return true;")
    o.append(f"  uint64_t gls_total = {fixed};")
    for idx, (p, off, _) in enumerate(fields):
        if not p.pointer:
            continue
        s = w.sizes[p.name]
        o.append(f"  uint64_t gls_bytes_{p.name} = 0;")
        if blob_param(idx, p):
            o.append(f"  bool gls_blob_{p.name} = false;")
        o.append(f"  if ({p.name}) {{")
        if unsized_output(w, p):
            o += [f"    {{ int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});",
                  f"      if (gls_n < 0) gls_bytes_{p.name} = kUnsizedMark;  // GL decides (§3a)",
                  f"      else if (!checked_bytes(gls_n, {elem_size_expr(p)}, &gls_bytes_{p.name}) || gls_bytes_{p.name} >= kUnsizedMark) return false; }}"]
        elif s.kind in COUNTED:
            o += counted_bytes(w, p, f"gls_bytes_{p.name}", "return false;", "    ")
        elif s.kind == "strlen":
            o.append(f"    gls_bytes_{p.name} = std::strlen(reinterpret_cast<const char*>({p.name})) + 1;")
        elif s.kind == "label":
            o.append(f"    gls_bytes_{p.name} = {s.param} < 0 ? std::strlen(reinterpret_cast<const char*>({p.name})) + 1 : (uint64_t){s.param};")
        elif s.kind == "attribs":
            o.append(f"    int64_t gls_n = attrib_list_count({p.name});")
            o.append("    if (gls_n < 0) return false;")
            o.append(f"    gls_bytes_{p.name} = (uint64_t)gls_n * sizeof(GLint);")
        elif s.kind == "strings":
            L = s.lengths or "nullptr"
            o.append(f"    gls_bytes_{p.name} = strings_bytes({p.name}, {s.param}, {L});")
        o.append(f"    if (gls_bytes_{p.name} >= kNullMark) return false;")
        if wire_out(w, p):
            pass  # the record carries the capacity only; the reply brings the bytes
        elif blob_param(idx, p):
            o.append(f"    if (gls_bytes_{p.name} >= gls_w.blob_threshold) gls_blob_{p.name} = true;")
            o.append(f"    else gls_total = align8(gls_total) + gls_bytes_{p.name};")
        else:
            o.append(f"    gls_total = align8(gls_total) + gls_bytes_{p.name};")
        o.append("  }")
    o.append("  gls_total = align8(gls_total);")
    o.append("  if (gls_total > gls_w.max_record_bytes) return false;")
    for idx, (p, off, _) in enumerate(fields):
        if blob_param(idx, p):
            o.append(f"  if (gls_blob_{p.name}) put_blob_record(gls_w, {idx}, {p.name}, gls_bytes_{p.name});")
    o.append(f"  uint8_t* gls_r = gls_w.reserve(gls_total);")
    o.append(f"  put_header(gls_r, OP_{c.name}, (uint32_t)gls_total);")
    for p, off, size in fields:
        if p.pointer:
            o.append(f"  put_u32(gls_r + {off}, {p.name} ? (uint32_t)gls_bytes_{p.name} : kNullMark);")
        else:
            o.append(f"  std::memcpy(gls_r + {off}, &{p.name}, {size});")
    o.append(f"  uint64_t gls_at = {fixed};")
    for idx, (p, off, _) in enumerate(fields):
        if p.pointer and not wire_out(w, p) and w.sizes[p.name].kind == "strings":
            L = w.sizes[p.name].lengths or "nullptr"
            o.append(f"  if ({p.name}) {{ gls_at = align8(gls_at); put_strings(gls_r + gls_at, {p.name}, {w.sizes[p.name].param}, {L}); gls_at += gls_bytes_{p.name}; }}")
        elif p.pointer and not wire_out(w, p):
            cond = f"{p.name} && !gls_blob_{p.name}" if blob_param(idx, p) else p.name
            o.append(f"  if ({cond}) {{ gls_at = align8(gls_at); std::memcpy(gls_r + gls_at, {p.name}, gls_bytes_{p.name}); gls_at += gls_bytes_{p.name}; }}")
    o.append("  (void)gls_at;")
    if run_block(w):
        o.append("  gls_w.finish_record();  // the next call may append to the run in place")
    o.append("  return true;")
    o.append("}")
    o.append("")


def emit_reply_functions(w, o):
    """Client side of a query: copy a reply into the outputs (false when its size is not
    what the arguments need), and zero the outputs after a failure."""
    c = w.cmd
    outs = [p for p in c.params if is_output(p)]
    ri = ret_info(w)
    decl = "".join(f", {p.ctype} {p.name}" for p in c.params)
    ret_decl = f", {ri[0]}* gls_ret" if ri else ""
    o.append(f"bool reply_{c.name}(std::span<const uint8_t> gls_rep{ret_decl}{decl}) {{")
    o.append(f"  uint64_t gls_at = {ri[1] if ri else 0};")
    for p in outs:
        o.append(f"  uint64_t gls_off_{p.name} = 0, gls_bytes_{p.name} = 0;")
        o.append(f"  if ({p.name}) {{")
        if unsized_output(w, p):
            o += [f"    {{ int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});",
                  f"      if (gls_n < 0) gls_bytes_{p.name} = kUnsizedOutputBytes;",
                  f"      else if (!checked_bytes(gls_n, {elem_size_expr(p)}, &gls_bytes_{p.name})) return false; }}"]
        else:
            o += counted_bytes(w, p, f"gls_bytes_{p.name}", "return false;", "    ")
        o.append(f"    gls_off_{p.name} = gls_at = align8(gls_at);")
        o.append(f"    gls_at += gls_bytes_{p.name};")
        o.append("  }")
    if probed(w):
        # The written map (wire_written.h) follows the outputs, 8-aligned; it is checked
        # whole before anything is copied.
        o.append("  uint64_t gls_map_bytes = 0;")
        for p in outs:
            o.append(f"  if ({p.name}) gls_map_bytes += written_map_bytes(gls_bytes_{p.name}, {probe_unit_expr(w, p)});")
        o.append("  uint64_t gls_map = gls_map_bytes ? align8(gls_at) : gls_at;")
        o.append("  if (gls_map + gls_map_bytes != gls_rep.size()) return false;")
        for p in outs:
            o.append(f"  const uint8_t* gls_map_{p.name} = gls_rep.data() + gls_map;")
            o.append(f"  if ({p.name}) {{")
            o.append(f"    if (!written_map_valid(gls_map_{p.name}, gls_bytes_{p.name}, {probe_unit_expr(w, p)})) return false;")
            o.append(f"    gls_map += written_map_bytes(gls_bytes_{p.name}, {probe_unit_expr(w, p)});")
            o.append("  }")
    else:
        o.append("  if (gls_at != gls_rep.size()) return false;")
    if ri:
        o.append(f"  std::memcpy(gls_ret, gls_rep.data(), {ri[1]});")
    for p in outs:
        if probed(w):
            o.append(f"  if ({p.name}) copy_written({p.name}, gls_rep.data() + gls_off_{p.name}, gls_bytes_{p.name}, {probe_unit_expr(w, p)}, gls_map_{p.name});")
        else:
            o.append(f"  if ({p.name}) std::memcpy({p.name}, gls_rep.data() + gls_off_{p.name}, gls_bytes_{p.name});")
    o.append("  return true;")
    o.append("}")
    o.append(f"void zero_{c.name}({', '.join(f'{p.ctype} {p.name}' for p in c.params) or 'void'}) {{")
    for p in c.params:
        if not p.pointer:
            o.append(f"  (void){p.name};")
    for p in outs:
        o.append(f"  if ({p.name}) {{ uint64_t gls_b = 0;")
        o += counted_bytes(w, p, "gls_b", "gls_b = 0;", "    ")
        o.append(f"    std::memset({p.name}, 0, gls_b); }}")
    o.append("}")


def emit_run_entry(w, o):
    """The entry of a command that may form runs: the fast path (append to the open run,
    record_packed) and nothing else, so that it needs no stack frame and its calls are
    tail calls; the plain record and the fallback are in slow_<command>."""
    c = w.cmd
    decl = ", ".join(f"{p.ctype} {p.name}" for p in c.params)
    names = ", ".join(p.name for p in c.params)
    o.append(f"[[gnu::noinline]] void slow_{c.name}(PackContext& gls_ctx, {decl}) {{")
    o.append(f"  if (pack_{c.name}(gls_ctx.writer, {names})) gls_ctx.record_packed();")
    o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); gls_ctx.fallback->{c.name}({c.args()}); }}")
    o.append("}")
    o.append(f"void GLAPIENTRY entry_{c.name}({decl}) {{")
    o.append("  PackContext& gls_ctx = current_pack_context();")
    o.append(f"  if (append_{c.name}(gls_ctx.writer, {names})) [[likely]] return gls_ctx.record_packed();")
    o.append(f"  return slow_{c.name}(gls_ctx, {names});")
    o.append("}")


# Sinks whose entry does more than pack (glsContextCreate, glsMakeCurrent): the plain form.
ENTRY_HOOKS = ("glsContextCreate", "glsMakeCurrent")


def emit_entry(w, o):
    c = w.cmd
    if run_block(w) and c.name not in ENTRY_HOOKS:
        emit_run_entry(w, o)
        return
    decl = ", ".join(f"{p.ctype} {p.name}" for p in c.params) or "void"
    args = ", ".join(["gls_ctx.writer"] + [p.name for p in c.params])
    o.append(f"{c.ret} GLAPIENTRY entry_{c.name}({decl}) {{")
    o.append("  PackContext& gls_ctx = current_pack_context();")
    if w.create:
        emit_create_entry(w, o)
        return
    if w.cls not in QUERY_CLASSES:
        if c.name == "glsContextCreate":
            o.append("  ClientNames::process().groups().context_created(context, shareContext);")
        o.append(f"  if (pack_{c.name}({args})) gls_ctx.record_packed();")
        o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); gls_ctx.fallback->{c.name}({c.args()}); }}")
        if c.name == "glsMakeCurrent":
            o.append("  gls_ctx.current_context = context;")
        o.append("}")
        return
    fallback = f"{{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); return gls_ctx.fallback->{c.name}({c.args()}); }}"
    if c.name in RETURNED_STRINGS:
        key = " + \"/\" + ".join(["std::to_string(gls_ctx.current_context)", f"std::to_string(OP_{c.name})"] +
                                 [f"std::to_string({p.name})" for p in c.params])
        o.append(f"  const std::string gls_key = {key};")
        o.append("  if (const GLubyte* gls_s = cached_string(gls_ctx, gls_key)) return gls_s;")
        o.append(f"  if (!gls_ctx.round_trip || !pack_{c.name}({args})) {fallback}")
        o.append("  auto gls_rep = gls_ctx.round_trip(gls_ctx);")
        o.append("  if (!gls_rep) { gls_ctx.transport_failed(gls_ctx, gls_rep.error()); return nullptr; }")
        o.append("  if (gls_rep->empty()) return nullptr;  // GL answered NULL (and recorded an error)")
        o.append("  if (std::memchr(gls_rep->data(), 0, gls_rep->size()) != gls_rep->data() + gls_rep->size() - 1) {")
        o.append(f"    gls_ctx.transport_failed(gls_ctx, Error{{\"wire: the reply to {c.name} is not one NUL-terminated string\"}});")
        o.append("    return nullptr;")
        o.append("  }")
        o.append("  return remember_string(gls_ctx, gls_key, *gls_rep);")
        o.append("}")
        return
    ri = ret_info(w)
    o.append(f"  if (!gls_ctx.round_trip || !pack_{c.name}({args})) {fallback}")
    o.append("  auto gls_rep = gls_ctx.round_trip(gls_ctx);")
    call_args = ", ".join(p.name for p in c.params)
    if ri:
        o.append(f"  {ri[0]} gls_ret{{}};")
        o.append(f"  if (gls_rep && reply_{c.name}(*gls_rep, &gls_ret{', ' + call_args if call_args else ''})) return gls_ret;")
    else:
        o.append(f"  if (gls_rep && reply_{c.name}(*gls_rep{', ' + call_args if call_args else ''})) return;")
    o.append(f"  zero_{c.name}({call_args});")
    o.append(f"  gls_ctx.transport_failed(gls_ctx, gls_rep ? Error{{\"wire: the reply to {c.name} does not have the size its arguments need\"}} : gls_rep.error());")
    if ri:
        o.append(f"  return {ri[0]}{{}};")
    o.append("}")


def emit_pack_declarations(wires):
    o = ["/* Generated by glapi/gen_wire.py. Do not edit.",
         " * The record encoders behind the packing entries: pack_<command>(writer, args...)",
         " * appends the command's record (and its blobs) to the writer; false, writing nothing,",
         " * when the call cannot be encoded (an enum the size tables lack, over the limit).",
         " * For tests and for hand-written entries that wrap the generated ones. */",
         "#pragma once", '#include "glstream/wire_pack.h"', "", "namespace gls::wire {"]
    for w in wires:
        if w.packable:
            o.append(f"bool pack_{w.cmd.name}(Writer& gls_w{''.join(', ' + p.ctype + ' ' + p.name for p in wire_params(w))});")
    o.append("}  // namespace gls::wire")
    return "\n".join(o) + "\n"


def emit_create_entry(w, o):
    """The client chooses the names (ClientNames), returns/writes them at once, and sends
    them in the record: no round trip."""
    c = w.cmd
    kind = w.create[0]
    fallback_call = f"gls_ctx.fallback->{c.name}({c.args()})"
    if kind == "array":
        arr = w.create[2]
        count = f"gls_wire_count_{c.name}_{arr}({scalar_args(w)})"
        o.append(f"  if ({arr}) {{")
        o.append(f"    const int64_t gls_n = {count};")
        o.append(f"    const GLuint gls_first = ClientNames::process().allocate(gls_ctx.current_context, NameType::{w.create[1]}, gls_n);")
        o.append(f"    for (int64_t gls_i = 0; gls_i < gls_n; ++gls_i) {arr}[gls_i] = gls_first ? gls_first + (GLuint)gls_i : 0;")
        o.append("  }")
        args = ", ".join(["gls_ctx.writer"] + [p.name for p in c.params])
        o.append(f"  if (pack_{c.name}({args})) gls_ctx.record_packed();")
        o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); {fallback_call}; }}")
        o.append("}")
        return
    if kind == "ret":
        # glGenLists(range) reserves `range` names; glCreateShader/Program one.
        n = "range" if c.name == "glGenLists" else "1"
        o.append(f"  const GLuint gls_name = ClientNames::process().allocate(gls_ctx.current_context, NameType::{w.create[1]}, {n});")
        args = ", ".join(["gls_ctx.writer"] + [p.name for p in c.params] + ["gls_name"])
        o.append(f"  if (pack_{c.name}({args})) gls_ctx.record_packed();")
        o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); return {fallback_call}; }}")
        o.append("  return gls_name;")
        o.append("}")
        return
    o.append("  const GLuint64 gls_sync = ClientNames::process().allocate_sync();")
    args = ", ".join(["gls_ctx.writer"] + [p.name for p in c.params] + ["gls_sync"])
    o.append(f"  if (pack_{c.name}({args})) gls_ctx.record_packed();")
    o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); return {fallback_call}; }}")
    o.append("  return reinterpret_cast<GLsync>(static_cast<uintptr_t>(gls_sync));")
    o.append("}")


def emit_pack(wires, parts):
    """The packer as files: wire_pack_part<k>.cpp, each the pack functions, reply decoders
    and packing dispatch entries of a slice of the commands with its own table filler, and
    wire_pack.cpp, whose fill_pack_dispatch runs them all. Several files build in
    parallel: as one file it was, with the decoder, the longest compile of every build."""
    pieces = []  # (wire, pack functions, entry and its reply functions)
    for w in wires:
        if not w.packable:
            continue
        pack, entry = [], []
        emit_pack_function(w, pack)
        # Packing dispatch entries: pack into the thread's Writer, or hand the call to the
        # fallback; queries wait for their reply through ctx.round_trip.
        if w.cls in QUERY_CLASSES and w.cmd.name not in RETURNED_STRINGS:
            emit_reply_functions(w, entry)
        emit_entry(w, entry)
        pieces.append((w, pack, entry))
    files = {}
    for k, part in enumerate(split_evenly(pieces, lambda p: len(p[1]) + len(p[2]), parts)):
        o = ["/* Generated by glapi/gen_wire.py. Do not edit.",
             f" * Part {k} of {parts} of the packer: pack functions and packing dispatch entries. */",
             '#include "glstream/wire_names.h"', '#include "glstream/wire_pack_records.h"',
             '#include "glstream/wire_sizes.h"', "#include <cstring>", "#include <span>", "#include <string>",
             '#include "glstream/wire_run.h"', '#include "glstream/wire_written.h"', "", "namespace gls::wire {", ""]
        for _, pack, _ in part:
            o += pack
        o.append("namespace {")
        for _, _, entry in part:
            o += entry
        o += ["}  // namespace", "", f"size_t fill_pack_dispatch_part{k}(GlsDispatch* d) {{"]
        o += [f"  d->{w.cmd.name} = entry_{w.cmd.name};" for w, _, _ in part]
        o += [f"  return {len(part)};", "}", "", "}  // namespace gls::wire"]
        files[f"wire_pack_part{k}.cpp"] = "\n".join(o) + "\n"
    o = ["/* Generated by glapi/gen_wire.py. Do not edit.",
         " * The packing dispatch table, filled by every part (wire_pack_part*.cpp). */",
         '#include "glstream/wire_pack.h"', '#include "glstream/wire_run.h"', "", "namespace gls::wire {", "",
         f"static_assert(kMaxRunBlockBytes == {MAX_RUN_BLOCK}, \"gen_wire.py's MAX_RUN_BLOCK and wire_run.h disagree\");", ""]
    o += [f"size_t fill_pack_dispatch_part{k}(GlsDispatch* d);" for k in range(parts)]
    o += ["", "size_t fill_pack_dispatch(GlsDispatch* d) {", "  size_t n = 0;"]
    o += [f"  n += fill_pack_dispatch_part{k}(d);" for k in range(parts)]
    o += ["  return n;", "}", "", "}  // namespace gls::wire"]
    files["wire_pack.cpp"] = "\n".join(o) + "\n"
    return files


def emit_decode_function(w, o):
    c = w.cmd
    fields, fixed = layout(w)
    query = w.cls in QUERY_CLASSES
    o.append(f"DecodeStatus record_{c.name}({RECORD_DECODER_PARAMS}) {{")
    o.append(f"      if (gls_len < {fixed}) return short_record(\"{c.name}\", gls_len, {fixed});")
    blob_mask = sum(1 << i for i, (p, _, _) in enumerate(fields) if blob_param(i, p))
    o.append(f"      if (gls_rc.blob_mask & ~0x{blob_mask:X}u) return stray_blob(\"{c.name}\", gls_rc.blob_mask & ~0x{blob_mask:X}u);")
    o += scalar_loads(w, "gls_r", 0, "      ")
    o.append(f"      uint64_t gls_at = {fixed};")
    ri = ret_info(w)
    if query:
        o.append(f"      uint64_t gls_rep_at = {ri[1] if ri else 0};")
        o.append("      (void)gls_rep_at;")
    for idx, (p, off, _) in enumerate(fields):
        if not p.pointer:
            continue
        s = w.sizes[p.name]
        if wire_out(w, p):
            o.append(f"      uint64_t gls_off_{p.name} = 0;")
            if unsized_output(w, p):
                o.append(f"      uint64_t gls_size_{p.name} = gls_bytes_{p.name};  // kUnsizedOutputBytes for kUnsizedMark")
            o.append(f"      if (gls_bytes_{p.name} != kNullMark) {{")
        elif s.kind == "strings":
            o.append(f"      const {p.base}* const* {p.name} = nullptr;")
            o.append(f"      std::vector<const {p.base}*> gls_ptrs_{p.name};")
            o.append(f"      std::vector<GLint> gls_lens_{p.name};")
            o.append(f"      if (gls_bytes_{p.name} != kNullMark) {{")
            o.append(f"        gls_at = align8(gls_at);")
            o.append(f"        if (gls_bytes_{p.name} > gls_len - gls_at) return overrun(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_len - gls_at);")
            o.append(f"        if (!take_strings(gls_r + gls_at, gls_bytes_{p.name}, {s.param}, &gls_ptrs_{p.name}, &gls_lens_{p.name}))")
            o.append(f"          return bad_strings(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name});")
            o.append(f"        gls_at += gls_bytes_{p.name};")
            o.append(f"        {p.name} = reinterpret_cast<const {p.base}* const*>(gls_ptrs_{p.name}.data());")
            o.append("      }")
            continue
        else:
            o.append(f"      const {p.base}* {p.name} = nullptr;")
            if translated_type(w, p):
                o.append(f"      std::vector<GLuint> gls_tr_{p.name};")
            o.append(f"      if (gls_bytes_{p.name} != kNullMark) {{")
            o.append(f"        const uint8_t* gls_src;")
            if blob_param(idx, p):
                o.append(f"        if (gls_rc.blob_mask & (1u << {idx})) {{")
                o.append(f"          if (gls_rc.blobs[{idx}].size() != gls_bytes_{p.name}) return blob_size(\"{c.name}\", \"{p.name}\", gls_rc.blobs[{idx}].size(), gls_bytes_{p.name});")
                o.append(f"          gls_src = gls_rc.blobs[{idx}].data();")
                o.append(f"          gls_rc.blob_mask &= ~(1u << {idx});")
                o.append("        } else {")
                ind = "          "
            else:
                ind = "        "
            o.append(f"{ind}gls_at = align8(gls_at);")
            o.append(f"{ind}if (gls_bytes_{p.name} > gls_len - gls_at) return overrun(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_len - gls_at);")
            o.append(f"{ind}gls_src = gls_r + gls_at;")
            o.append(f"{ind}gls_at += gls_bytes_{p.name};")
            if blob_param(idx, p):
                o.append("        }")
        if unsized_output(w, p):
            o.append(f"        int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
            o.append(f"        if (gls_n < 0 && gls_bytes_{p.name} != kUnsizedMark) return bad_size_enum(\"{c.name}\", \"{p.name}\", \"{s.key}\", (uint32_t){s.key or 0});")
            o.append(f"        uint64_t gls_want = kUnsizedOutputBytes;")
            o.append(f"        if (gls_n >= 0 && !checked_bytes(gls_n, {elem_size_expr(p)}, &gls_want)) return size_overflow(\"{c.name}\", \"{p.name}\");")
            o.append(f"        if (gls_n >= 0 && gls_want != gls_bytes_{p.name}) return size_mismatch(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_want);")
            o.append(f"        gls_size_{p.name} = gls_want;")
        elif s.kind in COUNTED:
            o.append(f"        int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
            o.append(f"        if (gls_n < 0) return bad_size_enum(\"{c.name}\", \"{p.name}\", \"{s.key}\", (uint32_t){s.key or 0});")
            o.append(f"        uint64_t gls_want;")
            o.append(f"        if (!checked_bytes(gls_n, {elem_size_expr(p)}, &gls_want)) return size_overflow(\"{c.name}\", \"{p.name}\");")
            o.append(f"        if (gls_want != gls_bytes_{p.name}) return size_mismatch(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_want);")
        elif s.kind == "strlen":
            o.append(f"        if (!is_c_string(gls_src, gls_bytes_{p.name})) return bad_string(\"{c.name}\", \"{p.name}\");")
        elif s.kind == "label":
            o.append(f"        if ({s.param} >= 0 ? gls_bytes_{p.name} != (uint64_t){s.param} : !is_c_string(gls_src, gls_bytes_{p.name}))")
            o.append(f"          return bad_string(\"{c.name}\", \"{p.name}\");")
        elif s.kind == "attribs":
            o.append(f"        if (!is_attrib_list(gls_src, gls_bytes_{p.name})) return bad_attribs(\"{c.name}\", \"{p.name}\");")
        if wire_out(w, p):
            o.append(f"        gls_off_{p.name} = gls_rep_at = align8(gls_rep_at);")
            o.append(f"        gls_rep_at += gls_{'size' if unsized_output(w, p) else 'bytes'}_{p.name};")
        else:
            o.append(f"        {p.name} = reinterpret_cast<const {p.base}*>(gls_src);")
            t = translated_type(w, p)
            if t:
                o.append(f"        {p.name} = gls_rc.names_array(NameType::{t}, {p.name}, gls_bytes_{p.name} / sizeof(GLuint), gls_tr_{p.name});")
        o.append("      }")
    o.append(f"      if (align8(gls_at) != gls_len) return trailing(\"{c.name}\", gls_len, align8(gls_at));")
    o.append(f"      if (gls_rc.blob_mask) return stray_blob(\"{c.name}\", gls_rc.blob_mask);")
    for pn, sz in w.sizes.items():
        if sz.kind == "strings" and sz.lengths:
            # The strings travel with their exact lengths; GL gets those.
            o.append(f"      if ({pn}) {sz.lengths} = gls_lens_{pn}.data();")
    if w.create:
        emit_create_call(w, o)
        o.append("      return {};")
        o.append("}")
        return
    if not query:
        o += sink_call(w, "      ")
        o.append("      return {};")
        o.append("}")
        return
    if c.name in RETURNED_STRINGS:
        o.append(f"      const GLubyte* gls_s = gls_d.{c.name}({c.args()});")
        o.append("      const uint64_t gls_n = gls_s ? std::strlen(reinterpret_cast<const char*>(gls_s)) + 1 : 0;")
        o.append("      uint8_t* gls_out = gls_rc.reply_space(gls_n);")
        o.append(f"      if (!gls_out) return reply_too_big(\"{c.name}\", gls_n);")
        o.append("      if (gls_n) std::memcpy(gls_out, gls_s, gls_n);")
        o.append("      gls_rc.send_reply(gls_n);")
        o.append("      return {};")
        o.append("}")
        return
    if probed(w):
        emit_probed_call(w, o)
        return
    o.append("      uint8_t* gls_out = gls_rc.reply_space(gls_rep_at);")
    o.append(f"      if (!gls_out) return reply_too_big(\"{c.name}\", gls_rep_at);")
    for p in c.params:
        if wire_out(w, p):
            o.append(f"      {p.base}* {p.name} = gls_bytes_{p.name} == kNullMark ? nullptr : reinterpret_cast<{p.base}*>(gls_out + gls_off_{p.name});")
    if ri:
        o.append(f"      const {ri[0]} gls_ret = gls_d.{c.name}({c.args()});")
        o.append(f"      std::memcpy(gls_out, &gls_ret, {ri[1]});")
    else:
        o.append(f"      gls_d.{c.name}({c.args()});")
    o += wire_names_out.emit_translation(w, "      ")
    o.append("      gls_rc.send_reply(gls_rep_at);")
    o.append("      return {};")
    o.append("}")


def emit_probed_call(w, o):
    """A probed query's call (PROBE_* above): into the first pattern, once more into the
    second when some unit still holds the first, then the reply with its written map."""
    c = w.cmd
    ri = ret_info(w)
    outs = [p for p in c.params if wire_out(w, p)]
    entries = ", ".join(f"{{gls_off_{p.name}, gls_{'size' if unsized_output(w, p) else 'bytes'}_{p.name}, {probe_unit_expr(w, p)}}}"
                        for p in outs)
    o.append(f"      const ProbedOutput gls_probed[] = {{{entries}}};")
    o.append("      uint8_t* gls_out = gls_rc.probe_space(gls_rep_at, gls_probed);")
    o.append(f"      if (!gls_out) return reply_too_big(\"{c.name}\", gls_rep_at);")
    o.append("      auto gls_call = [&](uint8_t* gls_base) {")
    for p in outs:
        o.append(f"        {p.base}* {p.name} = gls_bytes_{p.name} == kNullMark ? nullptr : reinterpret_cast<{p.base}*>(gls_base + gls_off_{p.name});")
    o.append(f"        return gls_d.{c.name}({c.args()});")
    o.append("      };")
    if ri:
        o.append(f"      const {ri[0]} gls_ret = gls_call(gls_out);")
        o.append(f"      std::memcpy(gls_out, &gls_ret, {ri[1]});")
    else:
        o.append("      gls_call(gls_out);")
    o.append("      if (uint8_t* gls_again = gls_rc.probe_again(gls_probed)) gls_call(gls_again);")
    if w.names_out:
        o.append("      const uint64_t gls_rep_n = gls_rc.finish_probe(gls_rep_at, gls_probed);")
        o += wire_names_out.emit_translation(w, "      ")
        o.append("      gls_rc.send_reply(gls_rep_n);")
    else:
        o.append("      gls_rc.send_probed_reply(gls_rep_at, gls_probed);")
    o.append("      return {};")
    o.append("}")


def scalar_loads(w, base, shift, indent):
    """The record's fields read from `base` (a plain record, or a run's block with shift
    -8: a block holds the fields from the record's offset 8 on), names translated."""
    fields, _ = layout(w)
    o = []
    for p, off, size in fields:
        at = off + shift
        if p.pointer:
            o.append(f"{indent}const uint32_t gls_bytes_{p.name} = get_u32({base} + {at});")
        elif is_sync(p):
            o.append(f"{indent}const GLsync {p.name} = gls_rc.sync(get_u64({base} + {at}));")
        else:
            o.append(f"{indent}{p.base} {p.name}; std::memcpy(&{p.name}, {base} + {at}, {size});")
            t = translated_type(w, p)
            if t:
                o.append(f"{indent}{p.name} = gls_rc.name(NameType::{t}, {p.name});")
    return o


def sink_call(w, indent):
    """A sink's call into the table, and what the decoder must note after it."""
    c = w.cmd
    o = [f"{indent}gls_d.{c.name}({c.args()});"]
    hook = {"glsContextCreate": "gls_rc.context_created(context, shareContext);",
            "glsContextDestroy": "gls_rc.context_destroyed(context);",
            "glsMakeCurrent": "gls_rc.make_current(context);"}.get(c.name)
    if hook:
        o.append(f"{indent}{hook}")
    return o


def emit_run_function(w, o):
    """A wire.Run's calls straight from its blocks: the run's header (count, length, no
    blobs before it) was checked by the Decoder, and a block of only scalars needs no
    other check, so this is the plain record's case without its length checks."""
    c = w.cmd
    block = run_block(w)
    o.append(f"uint32_t run_{c.name}({RUN_DECODER_PARAMS}) {{")
    o.append("      for (uint32_t gls_i = gls_first; gls_i < gls_count; ++gls_i) {")
    o.append(f"        const uint8_t* gls_b = gls_blocks + uint64_t{{gls_i}} * {block};")
    o += scalar_loads(w, "gls_b", -8, "        ")
    o += sink_call(w, "        ")
    o.append("        if (gls_pause) return gls_i + 1;")
    o.append("      }")
    o.append("      return gls_count;")
    o.append("}")


def translated_type(w, p):
    """The NameType whose client names this scalar or input array carries and the decoder
    translates; None for other parameters, display lists (used verbatim) and the names a
    create record brings."""
    if p.base != "GLuint" or (w.create and w.create[0] == "array" and p.name == w.create[2]):
        return None
    if p.pointer and not p.const:
        return None
    t = name_type(w.cmd, p)
    return None if t == "kDisplayList" else t


def emit_create_call(w, o):
    """Server side of a create record: GL makes the objects; the client's names are bound
    to GL's where they differ."""
    c = w.cmd
    kind = w.create[0]
    if kind == "array":
        arr = w.create[2]
        # One spare element: GL gets a real array even for n = 0, as the client passed one.
        o.append(f"      const uint64_t gls_count = {arr} ? gls_bytes_{arr} / sizeof(GLuint) : 0;")
        o.append(f"      std::vector<GLuint> gls_server(gls_count + 1);")
        args = ", ".join(f"({arr} ? gls_server.data() : nullptr)" if p.name == arr else p.name for p in c.params)
        o.append(f"      gls_d.{c.name}({args});")
        o.append(f"      if ({arr}) gls_rc.created(NameType::{w.create[1]}, {arr}, gls_server.data(), gls_count);")
    elif kind == "ret":
        o.append(f"      const GLuint gls_server = gls_d.{c.name}({c.args()});")
        if c.name == "glGenLists":
            o.append("      gls_rc.lists_created(gls_d, gls_name, gls_server, range);")
        else:
            o.append(f"      gls_rc.created(NameType::{w.create[1]}, &gls_name, &gls_server, 1);")
    else:
        o.append(f"      gls_rc.sync_created(gls_sync, gls_d.{c.name}({c.args()}));")


RECORD_DECODER_PARAMS = "const uint8_t* gls_r, uint32_t gls_len, const GlsDispatch& gls_d, RecordContext& gls_rc"
RUN_DECODER_PARAMS = ("const uint8_t* gls_blocks, uint32_t gls_first, uint32_t gls_count, const GlsDispatch& gls_d,"
                      " RecordContext& gls_rc, const bool& gls_pause")


def split_evenly(items, weight, parts):
    """`items` in order, cut into `parts` consecutive slices of about equal total weight
    (the same cut for the same input: the generated files must not change between runs)."""
    total = sum(weight(i) for i in items)
    slices, done = [[] for _ in range(parts)], 0
    for i in items:
        # The slice this item starts in: by the weight before it.
        k = min(parts - 1, done * parts // max(total, 1))
        slices[k].append(i)
        done += weight(i)
    return slices


def opaque_blobs(wires, ann):
    """wire.toml [opaque]: per packable opcode, the mask of blob parameters whose bytes
    neither the decoder nor GL interprets, and for records that carry the application's
    call by opcode ("carried(P)"), P's record offset and the parameters it decides.
    Returns (masks {opcode: (name, mask)}, carried {opcode: (name, offset, mask)},
    opaque_calls {opcode: name}: every command with an [opaque] pointer, packable or not)."""
    masks, carried, opaque_calls = {}, {}, {}
    for pattern, why in ann.get("opaque", {}).items():
        cglob, _, pname = pattern.partition(".")
        m = re.match(r"carried\((\w+)\)", why)
        hits = [w for w in wires if w.opcode and fnmatch.fnmatchcase(w.cmd.name, cglob)
                and any(p.name == pname and p.pointer for p in w.cmd.params)]
        if not hits:
            fail(f"wire.toml [opaque] {pattern!r}: no command with an opcode has a pointer parameter {pname!r}")
        for w in hits:
            if not m:
                opaque_calls[w.opcode] = w.cmd.name
            if not w.packable:
                continue  # its data travels in a glstream record that carries it (carried(P))
            fields, _ = layout(w)
            idx = next(i for i, (p, _, _) in enumerate(fields) if p.name == pname)
            if not blob_param(idx, fields[idx][0]):
                fail(f"wire.toml [opaque] {pattern!r}: {w.cmd.name}.{pname} never travels as a blob")
            if m:
                field = next((f for f in fields if f[0].name == m.group(1)), None)
                if not field or field[0].pointer or field[2] != 4:
                    fail(f"wire.toml [opaque] {pattern!r}: {m.group(1)} is not a 32-bit scalar of {w.cmd.name}")
                carried[w.opcode] = (w.cmd.name, field[1], carried.get(w.opcode, ("", 0, 0))[2] | 1 << idx)
            else:
                masks[w.opcode] = (w.cmd.name, masks.get(w.opcode, ("", 0))[1] | 1 << idx)
    return masks, carried, opaque_calls


def emit_opaque_blobs(wires, ann):
    """opaque_blob_params() for wire_unpack.cpp (declared in unpacker/record_decoders.h)."""
    masks, carried, calls = opaque_blobs(wires, ann)
    o = ["", "namespace {",
         "// The application's calls whose pointer input wire.toml [opaque] lists, for records",
         "// that carry such a call by its opcode.",
         "bool carried_call_is_opaque(uint32_t gls_op) {", "  switch (gls_op) {"]
    o += [f"    case OP_{name}:" for _, name in sorted(calls.items())]
    o += ["      return true;" if calls else "", "    default: return false;", "  }", "}",
          "}  // namespace", "",
          "uint32_t opaque_blob_params(uint32_t gls_op, const uint8_t* gls_r, uint32_t gls_len) {",
          "  switch (gls_op) {"]
    for op, (name, mask) in sorted(masks.items()):
        o.append(f"    case OP_{name}: return 0x{mask:X}u;")
    for op, (name, off, mask) in sorted(carried.items()):
        o.append(f"    case OP_{name}: return gls_len >= {off + 4} && carried_call_is_opaque(get_u32(gls_r + {off})) ? 0x{mask:X}u : 0;")
    o += ["    default: return 0;", "  }", "}"]
    return o


def emit_unpack(wires, opcode_count, parts, ann, names_tables, enum_names):
    """The decoder as files: wire_unpack.cpp, opcode -> decoder tables; and `parts`
    files wire_unpack_part<k>.cpp holding one function per packable opcode (and one per
    command that forms runs). One function per opcode, several files: a single switch of
    ~2,000 cases in one file was the slowest file of every build (over ten minutes with
    clang's fuzzer and ASan instrumentation), and could not use a second core."""
    functions = []  # (wire, lines)
    for w in wires:
        if not w.packable:
            continue
        o = []
        emit_decode_function(w, o)
        if run_block(w):
            emit_run_function(w, o)
        functions.append((w, o))
    head = ["/* Generated by glapi/gen_wire.py. Do not edit."]
    files = {}
    for k, part in enumerate(split_evenly(functions, lambda f: len(f[1]), parts)):
        o = head + [f" * Part {k} of {parts} of the decoder's per-opcode functions (wire_unpack.cpp has the",
                    " * tables). Each checks the record's length against the fixed part, recomputes",
                    " * every array's size from the decoded scalars with the shared size function",
                    " * (overflow-checked), rejects any mismatch, takes void* arrays from blobs where a",
                    " * wire.Blob said so, then calls the table; a query's outputs point into the reply,",
                    " * which is sent after the call. Never reads past len. */",
                    '#include "glstream/wire_unpack.h"', '#include "glstream/wire_sizes.h"',
                    '#include "unpack_helpers.h"', "#include <cstring>", "#include <vector>", "",
                    "namespace gls::wire::generated {", ""]
        o += ["// Which pnames' answers are object names (wire.toml [names_out_tables], wire_unpack.cpp)."]
        o += wire_names_out.emit_declarations(names_tables) + [""]
        for _, lines in part:
            # The emitters indent bodies as switch cases once were; functions need 4 less.
            o += [line[4:] if line.startswith("      ") else line for line in lines]
        o += ["", "}  // namespace gls::wire::generated"]
        files[f"wire_unpack_part{k}.cpp"] = "\n".join(o) + "\n"

    by_opcode = {w.opcode: w for w, _ in functions}
    o = head + [" * The decoder's entry points: a table from opcode to the generated function",
                " * (wire_unpack_part*.cpp) for plain records and one for wire.Run blocks. */",
                '#include "glstream/wire_unpack.h"', '#include "record_decoders.h"', '#include "unpack_helpers.h"', "",
                "namespace gls::wire {", "namespace generated {"]
    for w, _ in functions:
        o.append(f"DecodeStatus record_{w.cmd.name}({RECORD_DECODER_PARAMS});")
        if run_block(w):
            o.append(f"uint32_t run_{w.cmd.name}({RUN_DECODER_PARAMS});")
    o += ["}  // namespace generated", "", "// Indexed by opcode; nullptr: transport, retired or not packable.",
          "const RecordDecoder record_decoders[GLS_WIRE_OPCODE_COUNT] = {"]
    for op in range(opcode_count):
        w = by_opcode.get(op)
        o.append(f"  generated::record_{w.cmd.name}," if w else "  nullptr,")
    o += ["};", "", "namespace {",
          "using RunDecoder = uint32_t (*)(const uint8_t*, uint32_t, uint32_t, const GlsDispatch&, RecordContext&,"
          " const bool&);",
          "constexpr RunDecoder kRunDecoders[GLS_WIRE_OPCODE_COUNT] = {"]
    for op in range(opcode_count):
        w = by_opcode.get(op)
        o.append(f"  generated::run_{w.cmd.name}," if w and run_block(w) else "  nullptr,")
    o += ["};", "}  // namespace", "",
          "DecodeStatus decode_record(uint32_t gls_op, const uint8_t* gls_r, uint32_t gls_len, const GlsDispatch& gls_d,",
          "                           RecordContext& gls_rc) {",
          "  if (gls_op < GLS_WIRE_OPCODE_COUNT && record_decoders[gls_op])",
          "    return record_decoders[gls_op](gls_r, gls_len, gls_d, gls_rc);",
          "  return not_decodable(gls_op);",
          "}", "",
          "uint32_t decode_run_calls(uint32_t gls_op, const uint8_t* gls_blocks, uint32_t gls_first, uint32_t gls_count,",
          "                          const GlsDispatch& gls_d, RecordContext& gls_rc, const bool& gls_pause) {",
          "  if (gls_op < GLS_WIRE_OPCODE_COUNT && kRunDecoders[gls_op])",
          "    return kRunDecoders[gls_op](gls_blocks, gls_first, gls_count, gls_d, gls_rc, gls_pause);",
          "  return gls_first;",
          "}"]
    o += emit_opaque_blobs(wires, ann)
    o += wire_names_out.emit_tables(names_tables, enum_names)
    o += ["", "}  // namespace gls::wire"]
    files["wire_unpack.cpp"] = "\n".join(o) + "\n"
    return files


def emit_model(wires, opcode_names, table_hash):
    h = ["/* Generated by glapi/gen_wire.py. Do not edit. */", "#pragma once", "#include <stdint.h>",
         '#include "glstream/gl_api.h"', "#ifdef __cplusplus", 'extern "C" {', "#endif",
         f"#define GLS_WIRE_OPCODE_COUNT {len(opcode_names) + 1} /* opcodes 1..{len(opcode_names)}; 0 is invalid */",
         f"#define GLS_WIRE_OPCODE_TABLE_HASH 0x{table_hash}ull",
         f"#define GLS_WIRE_TRANSPORT_OPCODES {len(TRANSPORT)}",
         "typedef enum GlsWireClass {"]
    for c in CLASSES:
        h.append(f"  GLS_WIRE_CLASS_{c.upper()},")
    h.append("  GLS_WIRE_CLASS_COUNT")
    h.append("} GlsWireClass;")
    h.append("typedef struct GlsWireFunctionInfo {")
    h.append("  uint32_t opcode;       /* 0: none (not in opcodes.txt) */")
    h.append("  GlsWireClass wire_class;")
    h.append("  int packable;          /* the packer and unpacker handle it */")
    h.append("  const char* reason;    /* why not, when not packable */")
    h.append("} GlsWireFunctionInfo;")
    h.append("/* GLS_FUNCTION_COUNT entries, indexed by GlsFunctionId. */")
    h.append("extern const GlsWireFunctionInfo gls_wire_function_info[];")
    h.append("/* GLS_WIRE_OPCODE_COUNT entries: the function of an opcode, or -1 (transport/retired/none). */")
    h.append("extern const int32_t gls_wire_opcode_function[];")
    h.append("/* GLS_WIRE_OPCODE_COUNT entries: E, the bytes of one call in a wire.Run of the opcode, or 0")
    h.append(" * when its calls never form runs (gen_wire.py run_block; use run_block_bytes()). */")
    h.append("extern const uint8_t gls_wire_run_block_bytes[];")
    h.append("extern const char* const gls_wire_class_names[];")
    h.append("extern const char gls_wire_opcode_table_hash_text[];")
    h.append("#ifdef __cplusplus\n}\n#endif")
    h.append("#ifdef __cplusplus\nnamespace gls::wire {")
    for i, t in enumerate(TRANSPORT):
        h.append(f"constexpr uint32_t OP_{c_ident(t)} = {i + 1};")
    for w in wires:
        if w.opcode:
            h.append(f"constexpr uint32_t OP_{w.cmd.name} = {w.opcode};")
    h.append("}  // namespace gls::wire\n#endif")

    c = ["/* Generated by glapi/gen_wire.py. Do not edit. */", '#include "glstream/wire_model.h"', "",
         'extern "C" {', "const GlsWireFunctionInfo gls_wire_function_info[] = {"]
    for w in wires:
        c.append(f"  {{{w.opcode}, GLS_WIRE_CLASS_{w.cls.upper()}, {1 if w.packable else 0}, {model.c_string(w.reason)}}},"
                 f" /* {w.cmd.name} */")
    c.append("};")
    fn_of = {w.opcode: i for i, w in enumerate(wires) if w.opcode}
    c.append("const int32_t gls_wire_opcode_function[] = {")
    row = ["-1"] + [str(fn_of.get(op, -1)) for op in range(1, len(opcode_names) + 1)]
    for i in range(0, len(row), 16):
        c.append("  " + ", ".join(row[i:i + 16]) + ",")
    c.append("};")
    block_of = {w.opcode: run_block(w) for w in wires if w.opcode}
    c.append("const uint8_t gls_wire_run_block_bytes[] = {")
    row = ["0"] + [str(block_of.get(op, 0)) for op in range(1, len(opcode_names) + 1)]
    for i in range(0, len(row), 32):
        c.append("  " + ", ".join(row[i:i + 32]) + ",")
    c.append("};")
    c.append("const char* const gls_wire_class_names[] = {" + ", ".join(f'"{x}"' for x in CLASSES) + "};")
    c.append(f'const char gls_wire_opcode_table_hash_text[] = "{table_hash}";')
    c.append("}")
    return "\n".join(h) + "\n", "\n".join(c) + "\n"


def emit_tests(wires, tables, enum_values):
    """Recorder entries (record every scalar and every array byte the size functions name;
    a query fills its outputs and return value from a hash of the call) and random-argument
    calls (a query's outputs and return values must come back equal), for the round-trip
    test and the fuzzer."""
    o = ["/* Generated by glapi/gen_wire.py. Do not edit. Included once, by",
         " * tests/wire/wire_test_cases.cpp (Recorder, Rng: wire_test_support.h). One function",
         " * per command, not one switch: a single function of ~2000 cases with their locals",
         " * took minutes to optimise (points-to analysis), longer still under ASan. */"]
    for tname, entries in tables.items():
        vals = sorted({enum_values[e] for e in entries})
        o.append(f"static const uint32_t gls_test_keys_{tname}[] = {{{', '.join(f'0x{v:X}u' for v in vals)}}};")
    o.append("namespace {")
    for w in wires:
        if not w.packable:
            continue
        c = w.cmd
        decl = ", ".join(f"{p.ctype} {p.name}" for p in c.params) or "void"
        o.append(f"{c.ret} GLAPIENTRY rec_{c.name}({decl}) {{")
        o.append(f"  Recorder& gls_rec = recorder(); gls_rec.begin(gls::wire::OP_{c.name});")
        string_lengths = {sz.lengths for sz in w.sizes.values() if sz.kind == "strings" and sz.lengths}
        for p in c.params:
            if not p.pointer:
                o.append(f"  gls_rec.scalar({p.name});")
                continue
            if p.name in string_lengths:
                continue  # recorded as the strings' lengths (GL reads them that way)
            if w.sizes[p.name].kind == "strings":
                sz = w.sizes[p.name]
                o.append(f"  gls_rec.strings({p.name}, {sz.param}, {sz.lengths or 'nullptr'});")
                continue
            if is_output(p):
                o.append(f"  gls_rec.scalar(static_cast<uint8_t>({p.name} != nullptr));")
                continue
            s = w.sizes[p.name]
            if s.kind in COUNTED:
                o.append(f"  {{ int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)}); gls_rec.array({p.name}, gls_n < 0 ? -1 : gls_n * (int64_t){elem_size_expr(p)}); }}")
            elif s.kind == "strlen":
                o.append(f"  gls_rec.array({p.name}, {p.name} ? (int64_t)std::strlen((const char*){p.name}) + 1 : 0);")
            elif s.kind == "label":
                o.append(f"  gls_rec.array({p.name}, !{p.name} ? 0 : {s.param} < 0 ? (int64_t)std::strlen((const char*){p.name}) + 1 : (int64_t){s.param});")
            elif s.kind == "attribs":
                o.append(f"  gls_rec.array({p.name}, {p.name} ? gls::wire::attrib_list_count({p.name}) * 4 : 0);")
        if w.cls not in QUERY_CLASSES and c.ret == "void":
            o.append("  gls_rec.end();")
            o.append("}")
            continue
        o.append("  const uint64_t gls_seed = gls_rec.end();")
        o.append("  (void)gls_seed;")
        for k, p in enumerate(c.params):
            if is_output(p) and w.cls in QUERY_CLASSES:
                # A probed query's outputs are sometimes left alone or written in part, as GL
                # does when it refuses a query: the reply must leave those bytes as they were.
                fill = "gls_rec.fill_probed" if probed(w) else "gls_rec.fill"
                unit = f", {probe_unit_expr(w, p)}" if probed(w) else ""
                o.append(f"  if ({p.name}) {{ int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});"
                         f" {fill}({p.name}, gls_n < 0 ? 0 : gls_n * (int64_t){elem_size_expr(p)}, gls_seed + {k + 1}{unit}); }}")
        if c.name in RETURNED_STRINGS:
            o.append("  return gls_rec.answer_string(gls_seed);")
        elif c.ret != "void":
            o.append(f"  {c.ret} gls_ret; gls_rec.fill(&gls_ret, sizeof gls_ret, gls_seed); return gls_ret;")
        o.append("}")
    o.append("}  // namespace")
    o.append("void fill_recorder(GlsDispatch* d) {")
    for w in wires:
        if w.packable:
            o.append(f"  d->{w.cmd.name} = rec_{w.cmd.name};")
    o.append("}")
    # Random calls: the same arguments go to a and b (each with its own output buffers).
    o.append("namespace {")
    random_calls = []
    for i, w in enumerate(wires):
        if not w.packable:
            continue
        c = w.cmd
        used_count = set()
        keyed = {}
        for s in w.sizes.values():
            if s.param:
                used_count.add(s.param)
            if s.kind == "pixel":
                keyed[s.key], keyed[s.key2] = "PixelFormatComponents", "PixelTypeBytes"
            elif s.kind == "map":
                keyed[s.key] = "MapComponents"
                used_count.update(s.counts)
            elif s.key:
                keyed[s.key] = s.table
        random_calls.append(c.name)
        o.append(f"bool random_{c.name}(Rng& gls_rng, const GlsDispatch& gls_a, const GlsDispatch& gls_b) {{")
        body_start = len(o)
        for p in c.params:
            if p.pointer:
                continue
            if p.name in keyed:
                t = keyed[p.name]
                o.append(f"      {p.base} {p.name} = ({p.base})gls_rng.pick(gls_test_keys_{t});")
            elif p.name in used_count:
                o.append(f"      {p.base} {p.name} = ({p.base})gls_rng.small_count(std::is_signed_v<{p.base}>);")
            else:
                o.append(f"      {p.base} {p.name} = gls_rng.scalar<{p.base}>();")
        string_lengths = {sz.lengths: pn for pn, sz in w.sizes.items() if sz.kind == "strings" and sz.lengths}
        for p in c.params:
            if not p.pointer:
                continue
            s = w.sizes[p.name]
            if s.kind == "strings":
                o.append(f"      auto gls_sv_{p.name} = gls_rng.strings({s.param});")
                o.append(f"      const {p.base}* const* {p.name} = gls_rng.chance(5) ? nullptr : gls_sv_{p.name}.pointers.data();")
                continue
            if p.name in string_lengths:
                o.append(f"      auto gls_lv_{p.name} = gls_sv_{string_lengths[p.name]}.lengths(gls_rng);")
                o.append(f"      const GLint* {p.name} = gls_rng.chance(30) ? nullptr : gls_lv_{p.name}.data();")
                continue
            if is_output(p):
                o.append(f"      int64_t gls_n_{p.name} = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
                o.append(f"      const int64_t gls_size_{p.name} = gls_n_{p.name} < 0 ? 0 : gls_n_{p.name} * (int64_t){elem_size_expr(p)};")
                o.append(f"      auto gls_abuf_{p.name} = gls_rng.bytes(gls_size_{p.name});")
                o.append(f"      auto gls_bbuf_{p.name} = gls_abuf_{p.name};")
                o.append(f"      const bool gls_null_{p.name} = gls_rng.chance(5);")
                for side in "ab":
                    o.append(f"      {p.base}* gls_{side}_{p.name} = gls_null_{p.name} ? nullptr : reinterpret_cast<{p.base}*>(gls_{side}buf_{p.name}.data());")
            elif s.kind in COUNTED:
                o.append(f"      int64_t gls_n_{p.name} = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
                o.append(f"      auto gls_buf_{p.name} = gls_rng.bytes(gls_n_{p.name} < 0 ? 0 : gls_n_{p.name} * (int64_t){elem_size_expr(p)});")
                o.append(f"      const {p.base}* {p.name} = gls_rng.chance(5) ? nullptr : reinterpret_cast<const {p.base}*>(gls_buf_{p.name}.data());")
            elif s.kind in ("strlen", "label"):
                o.append(f"      auto gls_buf_{p.name} = gls_rng.c_string();")
                o.append(f"      const {p.base}* {p.name} = gls_rng.chance(5) ? nullptr : reinterpret_cast<const {p.base}*>(gls_buf_{p.name}.data());")
                if s.kind == "label":
                    o.append(f"      if (!gls_rng.chance(50)) {s.param} = (decltype({s.param}))std::strlen((const char*)gls_buf_{p.name}.data()); else {s.param} = -1;")
            elif s.kind == "attribs":
                o.append(f"      auto gls_buf_{p.name} = gls_rng.attrib_list();")
                o.append(f"      const GLint* {p.name} = gls_rng.chance(5) ? nullptr : reinterpret_cast<const GLint*>(gls_buf_{p.name}.data());")
        if w.cls not in QUERY_CLASSES and w.cls != "create":
            o.append(f"      gls_a.{c.name}({c.args()});")
            o.append(f"      gls_b.{c.name}({c.args()});")
        elif w.cls == "create":
            # The client chooses the names (b) where the recorder made some up (a): only
            # the recorded arguments are compared.
            def side_args(side):
                return ", ".join(f"gls_{side}_{p.name}" if is_output(p) else p.name for p in c.params)
            for side in "ab":
                o.append(f"      {'(void)' if c.ret != 'void' else ''}gls_{side}.{c.name}({side_args(side)});")
        else:
            def side_args(side):
                return ", ".join(f"gls_{side}_{p.name}" if is_output(p) else p.name for p in c.params)
            if c.ret == "void":
                o.append(f"      gls_a.{c.name}({side_args('a')});")
                o.append(f"      gls_b.{c.name}({side_args('b')});")
            else:
                o.append(f"      const auto gls_ra = gls_a.{c.name}({side_args('a')});")
                o.append(f"      const auto gls_rb = gls_b.{c.name}({side_args('b')});")
                if c.name in RETURNED_STRINGS:
                    o.append("      recorder().compare_strings(\"the returned string\", gls_ra, gls_rb);")
                else:
                    o.append("      recorder().compare(\"the return value\", &gls_ra, &gls_rb, sizeof gls_ra);")
            for p in c.params:
                if is_output(p):
                    o.append(f"      if (!gls_null_{p.name}) recorder().compare(\"output {p.name}\", gls_a_{p.name}, gls_b_{p.name}, gls_size_{p.name});")
        o.append("      return true;")
        o[body_start:] = [line[4:] if line.startswith("      ") else line for line in o[body_start:]]
        o.append("}")
    o.append("using RandomCall = bool (*)(Rng&, const GlsDispatch&, const GlsDispatch&);")
    o.append("std::vector<RandomCall> random_calls_by_function() {")
    o.append("  std::vector<RandomCall> calls(GLS_FUNCTION_COUNT);")
    for name in random_calls:
        o.append(f"  calls[GLS_FN_{name}] = random_{name};")
    o.append("  return calls;")
    o.append("}")
    o.append("}  // namespace")
    o.append("bool random_call(int fn, Rng& gls_rng, const GlsDispatch& gls_a, const GlsDispatch& gls_b) {")
    o.append("  static const std::vector<RandomCall> calls = random_calls_by_function();")
    o.append("  if (fn < 0 || fn >= GLS_FUNCTION_COUNT || !calls[fn]) return false;")
    o.append("  return calls[fn](gls_rng, gls_a, gls_b);")
    o.append("}")
    return "\n".join(o) + "\n"


def add_group_defaults(table, tname, d, enum_values, enum_groups):
    """[table_defaults.T] group = G, count = N, except = [...]: every enum of gl.xml group G
    that T does not list (by value) has N elements, except those named (left out, so the
    packer refuses them: their size is not a constant)."""
    where = f"wire.toml [table_defaults.{tname}]"
    if set(d) - {"group", "count", "except"} or "group" not in d or "count" not in d:
        fail(f"{where}: needs group and count (and optionally except), has {sorted(d)}")
    excluded = set(d.get("except", []))
    for e in excluded:
        if e not in enum_values:
            fail(f"{where}: except names unknown enum {e}")
    listed = {enum_values[e] for e in table if e in enum_values}
    members = [e for e, groups in enum_groups.items() if d["group"] in groups]
    if not members:
        fail(f"{where}: gl.xml has no enum in group {d['group']!r}")
    excluded_values = {enum_values[e] for e in excluded}
    for e in sorted(members):
        v = enum_values[e]
        if v in listed or v in excluded_values:
            continue
        table[e] = d["count"]
        listed.add(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", required=True)
    ap.add_argument("--own-xml", required=True)
    ap.add_argument("--annotations", required=True)
    ap.add_argument("--opcodes", required=True)
    ap.add_argument("--out-dir")
    ap.add_argument("--pack-parts", type=int, default=1,
                    help="files the packer's per-command code is spread over (wire_pack_part<k>.cpp)")
    ap.add_argument("--unpack-parts", type=int, default=1,
                    help="files the decoder's per-opcode functions are spread over (wire_unpack_part<k>.cpp)")
    ap.add_argument("--update", action="store_true", help="append missing commands to the opcode table")
    args = ap.parse_args()

    gl = ET.parse(args.gl_xml).getroot()
    own = ET.parse(args.own_xml).getroot()
    by_name = {}
    for elem in gl.find("commands").findall("command"):
        c = model.Command(elem)
        # gl.xml's class= attributes say which parameters hold object names (by position:
        # the model renames C++ keywords).
        c.param_classes = {p.name: e.get("class") for p, e in zip(c.params, elem.findall("param")) if e.get("class")}
        c.ret_class = elem.find("proto").get("class")
        by_name[c.name] = c
    names, core_count = model.gl_command_names(gl)
    own_commands = []
    for elem in own.find("commands").findall("command"):
        c = model.Command(elem)  # glstream.xml uses class= like gl.xml (names to translate)
        c.param_classes = {p.name: e.get("class") for p, e in zip(c.params, elem.findall("param")) if e.get("class")}
        c.ret_class = elem.find("proto").get("class")
        own_commands.append(c)
    commands = [by_name[n] for n in names] + own_commands

    opcode_of, opcode_names = check_and_update_opcodes(args.opcodes, commands, args.update)
    if args.update and not args.out_dir:
        return

    with open(args.annotations, "rb") as f:
        ann = tomllib.load(f)
    enum_values, enum_groups = {}, {}
    for name, v, groups, bitmask, origin, suffix in model.enum_entries([(gl, "gl"), (own, "gls")]):
        enum_values[name] = v
        enum_groups[name] = groups
    tables = ann.get("tables", {})
    for tname, d in ann.get("table_defaults", {}).items():
        add_group_defaults(tables.setdefault(tname, {}), tname, d, enum_values, enum_groups)
    for cname in ann.get("class", {}):
        if cname not in by_name and not any(c.name == cname for c in commands):
            fail(f"wire.toml [class]: {cname} is not a command of the API model")

    wires = []
    for i, cmd in enumerate(commands):
        origin = "core" if i < core_count else ("ext" if i < len(names) else "gls")
        w = classify(cmd, ann, tables, origin)
        w.opcode = opcode_of.get(cmd.name, 0)
        if not w.opcode and w.packable:
            w.packable = False
            w.cls = "unsupported"
            w.reason = "no opcode yet (run the update-opcodes target)"
        wires.append(w)

    table_hash = hashlib.sha256("\n".join(opcode_names).encode()).hexdigest()[:16]
    out = args.out_dir
    os.makedirs(os.path.join(out, "glstream"), exist_ok=True)
    h, c = emit_model(wires, opcode_names, table_hash)
    model.write(os.path.join(out, "glstream", "wire_model.h"), h)
    model.write(os.path.join(out, "wire_model.cpp"), c)
    model.write(os.path.join(out, "glstream", "wire_sizes.h"), emit_sizes(wires, tables, enum_values))
    for name, text in emit_pack(wires, args.pack_parts).items():
        model.write(os.path.join(out, name), text)
    model.write(os.path.join(out, "glstream", "wire_pack_records.h"), emit_pack_declarations(wires))
    names_tables = wire_names_out.load(ann, wires, enum_values, model.core_enum_set(gl), NAME_TYPES, name_type, fail)
    enum_names = {}
    for name in sorted(enum_values, key=lambda n: (bool(model.VENDOR_SUFFIX.search(n)), len(n), n)):
        enum_names.setdefault(enum_values[name], name)
    for name, text in emit_unpack(wires, len(opcode_names) + 1, args.unpack_parts, ann, names_tables, enum_names).items():
        model.write(os.path.join(out, name), text)
    model.write(os.path.join(out, "wire_test_cases.inc"), emit_tests(wires, tables, enum_values))


if __name__ == "__main__":
    main()
