#!/usr/bin/env python3
"""Generates the wire protocol's per-command code from the API model and the annotations.

Inputs: gl.xml and glapi/glstream.xml (the same API model gen_glapi.py reads, in the same
order), glapi/annotations/wire.toml (classes, sizes, pname tables) and
glapi/annotations/opcodes.txt (the stable, append-only opcode table, kept in git).

Outputs, in OUT_DIR (the build tree; nothing generated is committed):
  glstream/wire_model.h     opcodes, classes, the opcode-table hash
  wire_model.cpp            per-function class/opcode/reason table, opcode -> function id
  glstream/wire_sizes.h     one size function per variable-size parameter (packer AND unpacker)
  wire_pack.cpp             pack functions and the packing dispatch entries
  wire_unpack.cpp           the bounds-checked record decoder (one case per opcode)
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

CLASSES = ["sink", "get", "client", "create", "sync", "map", "unsupported"]
# Opcodes 1..RESERVED are transport records (docs/wire-protocol.md §3); GL commands follow.
TRANSPORT = ["wire.Nop", "wire.Blob", "wire.Chunk", "wire.Token", "wire.Hello", "wire.HelloReply",
             "wire.Error", "wire.Reserved8", "wire.Reserved9", "wire.Reserved10", "wire.Reserved11",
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

    def __init__(self, kind, const=1, param=None, table=None, key=None):
        self.kind, self.const, self.param, self.table, self.key = kind, const, param, table, key

    def params_used(self):
        return [p for p in (self.param, self.key) if p]


def parse_size(expr, cmd, tables, where):
    names = {p.name for p in cmd.params}
    e = expr.replace(" ", "")
    if e in ("strlen", "attribs"):
        return Size(e)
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


CLIENT_RE = re.compile(r"^gl(?!Get)\w*Pointer(v|Ext)?(ARB|EXT|NV|ATI|IBM|INTEL|APPLE|SUN|OES)?$")
MAP_RE = re.compile(r"^gl(Map|Unmap)(Named)?Buffer|^glFlushMapped(Named)?BufferRange")


def base_kind(p):
    return model.SCALAR_KINDS.get(p.base)


def classify(cmd, ann, tables, origin):
    w = Wire(cmd)
    name = cmd.name
    returns = cmd.ret != "void"
    outputs = [p for p in cmd.params if p.pointer and not p.const]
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
    if w.cls != "sink":
        w.reason = f"class {w.cls}: not packed yet"
        return w
    for pattern, reason in ann.get("unsupported", {}).items():
        if fnmatch.fnmatchcase(name, pattern):
            return unsupported(w, reason)
    # A sink is packable when every parameter can travel by value.
    for p in cmd.params:
        where = f"{name}.{p.name}"
        if not p.pointer:
            if base_kind(p) not in KIND_SIZE:
                return unsupported(w, f"{p.name}: {p.ctype} is an opaque handle (needs name translation)")
            continue
        if p.ctype.count("*") > 1:
            return unsupported(w, f"{p.name}: pointer to pointers ({p.ctype}) not packed yet")
        if p.base != "void" and base_kind(p) not in KIND_SIZE:
            return unsupported(w, f"{p.name}: points at {p.base}")
        size = None
        for pattern, expr in ann.get("size", {}).items():
            cglob, _, pname = pattern.partition(".")
            if pname == p.name and fnmatch.fnmatchcase(name, cglob):
                size = parse_size(expr, cmd, tables, f"wire.toml [size] {pattern!r} for {name}")
                break
        if size is None:
            L = p.length
            if L and not L.startswith("COMPSIZE") and L != p.name:
                size = parse_size(L, cmd, tables, None)
            elif not L and p.base in ("GLchar", "GLcharARB") and p.const:
                size = Size("strlen")
        if size is None:
            return unsupported(w, f"{p.name}: len {p.length or '(none)'!r} not sized yet")
        if size.kind in ("strlen", "label") and p.base not in ("GLchar", "GLcharARB", "GLubyte", "void"):
            fail(f"{where}: {size.kind} size on a non-character pointer")
        if size.kind == "attribs" and p.base != "GLint":
            fail(f"{where}: attribs size on a non-GLint pointer")
        for used in size.params_used():
            q = next(q for q in cmd.params if q.name == used)
            if q.pointer or base_kind(q) not in KIND_SIZE:
                return unsupported(w, f"{p.name}: size from {used}, which is not a scalar")
        w.sizes[p.name] = size
    w.packable = True
    return w


def unsupported(w, reason):
    w.cls = "unsupported"
    w.reason = reason
    return w


# ---------------------------------------------------------------- layout
def align(n, a):
    return (n + a - 1) // a * a


def layout(w):
    """Offsets of each scalar and each pointer's u32 byte-count word, from the record start
    (the 8-byte header comes first). Returns (fields, fixed_size)."""
    off = 8
    fields = []
    for p in w.cmd.params:
        size = 4 if p.pointer else KIND_SIZE[base_kind(p)]
        off = align(off, size)
        fields.append((p, off, size))
        off += size
    return fields, align(off, 8)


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
    for w in wires:
        if not w.packable:
            continue
        for pname, s in w.sizes.items():
            if s.kind not in ("const", "param", "table"):
                continue
            args = ", ".join(f"{p.ctype} {p.name}" for p in w.cmd.params if not p.pointer) or "void"
            out.append(f"static inline int64_t gls_wire_count_{w.cmd.name}_{pname}({args}) {{")
            for p in w.cmd.params:
                if not p.pointer:
                    out.append(f"  (void){p.name};")
            if s.kind == "const":
                out.append(f"  return {s.const};")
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


def emit_pack(wires):
    o = ["/* Generated by glapi/gen_wire.py. Do not edit. */",
         '#include "glstream/wire_pack.h"', '#include "glstream/wire_sizes.h"', "#include <cstring>", "",
         "namespace gls::wire {", ""]
    for w in wires:
        if not w.packable:
            continue
        c = w.cmd
        fields, fixed = layout(w)
        o.append(f"bool pack_{c.name}(Writer& gls_w{''.join(', ' + p.ctype + ' ' + p.name for p in c.params)}) {{")
        o.append(f"  uint64_t gls_total = {fixed};")
        for p, off, _ in fields:
            if not p.pointer:
                continue
            s = w.sizes[p.name]
            o.append(f"  uint64_t gls_bytes_{p.name} = 0;")
            o.append(f"  if ({p.name}) {{")
            if s.kind in ("const", "param", "table"):
                o.append(f"    int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
                o.append("    if (gls_n < 0) return false;")
                o.append(f"    if (!checked_bytes(gls_n, {elem_size_expr(p)}, &gls_bytes_{p.name})) return false;")
            elif s.kind == "strlen":
                o.append(f"    gls_bytes_{p.name} = std::strlen(reinterpret_cast<const char*>({p.name})) + 1;")
            elif s.kind == "label":
                o.append(f"    gls_bytes_{p.name} = {s.param} < 0 ? std::strlen(reinterpret_cast<const char*>({p.name})) + 1 : (uint64_t){s.param};")
            elif s.kind == "attribs":
                o.append(f"    int64_t gls_n = attrib_list_count({p.name});")
                o.append("    if (gls_n < 0) return false;")
                o.append(f"    gls_bytes_{p.name} = (uint64_t)gls_n * sizeof(GLint);")
            o.append(f"    if (gls_bytes_{p.name} >= kNullMark) return false;")
            o.append(f"    gls_total = align8(gls_total) + gls_bytes_{p.name};")
            o.append("  }")
        o.append("  gls_total = align8(gls_total);")
        o.append("  if (gls_total > gls_w.max_record_bytes) return false;")
        o.append(f"  uint8_t* gls_r = gls_w.reserve(gls_total);")
        o.append(f"  put_header(gls_r, OP_{c.name}, (uint32_t)gls_total);")
        for p, off, size in fields:
            if p.pointer:
                o.append(f"  put_u32(gls_r + {off}, {p.name} ? (uint32_t)gls_bytes_{p.name} : kNullMark);")
            else:
                o.append(f"  std::memcpy(gls_r + {off}, &{p.name}, {size});")
        o.append(f"  uint64_t gls_at = {fixed};")
        for p, off, _ in fields:
            if p.pointer:
                o.append(f"  if ({p.name}) {{ gls_at = align8(gls_at); std::memcpy(gls_r + gls_at, {p.name}, gls_bytes_{p.name}); gls_at += gls_bytes_{p.name}; }}")
        o.append("  (void)gls_at;")
        o.append("  return true;")
        o.append("}")
        o.append("")
    # Packing dispatch entries: pack into the thread's Writer, or hand the call to the fallback.
    o.append("namespace {")
    for w in wires:
        if not w.packable:
            continue
        c = w.cmd
        decl = ", ".join(f"{p.ctype} {p.name}" for p in c.params) or "void"
        args = ", ".join(["gls_ctx.writer"] + [p.name for p in c.params])
        o.append(f"void GLAPIENTRY entry_{c.name}({decl}) {{")
        o.append("  PackContext& gls_ctx = current_pack_context();")
        o.append(f"  if (pack_{c.name}({args})) gls_ctx.record_done(gls_ctx);")
        o.append(f"  else {{ gls_ctx.unpackable(gls_ctx, GLS_FN_{c.name}); gls_ctx.fallback->{c.name}({c.args()}); }}")
        o.append("}")
    o.append("}  // namespace")
    o.append("")
    o.append("size_t fill_pack_dispatch(GlsDispatch* d) {")
    n = 0
    for w in wires:
        if w.packable:
            o.append(f"  d->{w.cmd.name} = entry_{w.cmd.name};")
            n += 1
    o.append(f"  return {n};")
    o.append("}")
    o.append("")
    o.append("}  // namespace gls::wire")
    return "\n".join(o) + "\n"


def emit_unpack(wires):
    o = ["/* Generated by glapi/gen_wire.py. Do not edit.",
         " * One case per packable opcode: check the record's length against the fixed part,",
         " * recompute every array's size from the decoded scalars with the shared size function",
         " * (overflow-checked), reject any mismatch, then call the table. Never reads past len. */",
         '#include "glstream/wire_unpack.h"', '#include "glstream/wire_sizes.h"', '#include "unpack_helpers.h"',
         "#include <cstring>", "", "namespace gls::wire {", "",
         "DecodeStatus decode_record(uint32_t gls_op, const uint8_t* gls_r, uint32_t gls_len, const GlsDispatch& gls_d) {",
         "  switch (gls_op) {"]
    for w in wires:
        if not w.packable:
            continue
        c = w.cmd
        fields, fixed = layout(w)
        o.append(f"    case OP_{c.name}: {{")
        o.append(f"      if (gls_len < {fixed}) return short_record(\"{c.name}\", gls_len, {fixed});")
        for p, off, size in fields:
            if p.pointer:
                o.append(f"      const uint32_t gls_bytes_{p.name} = get_u32(gls_r + {off});")
            else:
                o.append(f"      {p.base} {p.name}; std::memcpy(&{p.name}, gls_r + {off}, {size});")
        o.append(f"      uint64_t gls_at = {fixed};")
        for p, off, _ in fields:
            if not p.pointer:
                continue
            s = w.sizes[p.name]
            cptr = f"const {p.base}*"
            o.append(f"      {cptr} {p.name} = nullptr;")
            o.append(f"      if (gls_bytes_{p.name} != kNullMark) {{")
            o.append(f"        gls_at = align8(gls_at);")
            o.append(f"        if (gls_bytes_{p.name} > gls_len - gls_at) return overrun(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_len - gls_at);")
            if s.kind in ("const", "param", "table"):
                o.append(f"        int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)});")
                o.append(f"        if (gls_n < 0) return bad_size_enum(\"{c.name}\", \"{p.name}\", \"{s.key}\", (uint32_t){s.key or 0});")
                o.append(f"        uint64_t gls_want;")
                o.append(f"        if (!checked_bytes(gls_n, {elem_size_expr(p)}, &gls_want)) return size_overflow(\"{c.name}\", \"{p.name}\");")
                o.append(f"        if (gls_want != gls_bytes_{p.name}) return size_mismatch(\"{c.name}\", \"{p.name}\", gls_bytes_{p.name}, gls_want);")
            elif s.kind == "strlen":
                o.append(f"        if (!is_c_string(gls_r + gls_at, gls_bytes_{p.name})) return bad_string(\"{c.name}\", \"{p.name}\");")
            elif s.kind == "label":
                o.append(f"        if ({s.param} >= 0 ? gls_bytes_{p.name} != (uint64_t){s.param} : !is_c_string(gls_r + gls_at, gls_bytes_{p.name}))")
                o.append(f"          return bad_string(\"{c.name}\", \"{p.name}\");")
            elif s.kind == "attribs":
                o.append(f"        if (!is_attrib_list(gls_r + gls_at, gls_bytes_{p.name})) return bad_attribs(\"{c.name}\", \"{p.name}\");")
            o.append(f"        {p.name} = reinterpret_cast<{cptr}>(gls_r + gls_at);")
            o.append(f"        gls_at += gls_bytes_{p.name};")
            o.append("      }")
        o.append(f"      if (align8(gls_at) != gls_len) return trailing(\"{c.name}\", gls_len, align8(gls_at));")
        o.append(f"      gls_d.{c.name}({c.args()});")
        o.append("      return {};")
        o.append("    }")
    o.append("    default: return not_decodable(gls_op);")
    o.append("  }")
    o.append("}")
    o.append("")
    o.append("}  // namespace gls::wire")
    return "\n".join(o) + "\n"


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
    c.append("const char* const gls_wire_class_names[] = {" + ", ".join(f'"{x}"' for x in CLASSES) + "};")
    c.append(f'const char gls_wire_opcode_table_hash_text[] = "{table_hash}";')
    c.append("}")
    return "\n".join(h) + "\n", "\n".join(c) + "\n"


def emit_tests(wires, tables, enum_values):
    """Recorder entries (record every scalar and every array byte the size functions name)
    and random-argument calls, for the round-trip test and the fuzzer."""
    o = ["/* Generated by glapi/gen_wire.py. Do not edit. Included by tests/wire. Needs",
         " * wire_test_support.h (Recorder, Rng) and glstream/wire_sizes.h. */"]
    for tname, entries in tables.items():
        vals = sorted({enum_values[e] for e in entries})
        o.append(f"static const uint32_t gls_test_keys_{tname}[] = {{{', '.join(f'0x{v:X}u' for v in vals)}}};")
    o.append("namespace {")
    for w in wires:
        if not w.packable:
            continue
        c = w.cmd
        decl = ", ".join(f"{p.ctype} {p.name}" for p in c.params) or "void"
        o.append(f"void GLAPIENTRY rec_{c.name}({decl}) {{")
        o.append(f"  Recorder& gls_rec = recorder(); gls_rec.begin(gls::wire::OP_{c.name});")
        for p in c.params:
            if not p.pointer:
                o.append(f"  gls_rec.scalar({p.name});")
                continue
            s = w.sizes[p.name]
            if s.kind in ("const", "param", "table"):
                o.append(f"  {{ int64_t gls_n = gls_wire_count_{c.name}_{p.name}({scalar_args(w)}); gls_rec.array({p.name}, gls_n < 0 ? -1 : gls_n * (int64_t){elem_size_expr(p)}); }}")
            elif s.kind == "strlen":
                o.append(f"  gls_rec.array({p.name}, {p.name} ? (int64_t)std::strlen((const char*){p.name}) + 1 : 0);")
            elif s.kind == "label":
                o.append(f"  gls_rec.array({p.name}, !{p.name} ? 0 : {s.param} < 0 ? (int64_t)std::strlen((const char*){p.name}) + 1 : (int64_t){s.param});")
            elif s.kind == "attribs":
                o.append(f"  gls_rec.array({p.name}, {p.name} ? gls::wire::attrib_list_count({p.name}) * 4 : 0);")
        o.append("  gls_rec.end();")
        o.append("}")
    o.append("}  // namespace")
    o.append("inline void fill_recorder(GlsDispatch* d) {")
    for w in wires:
        if w.packable:
            o.append(f"  d->{w.cmd.name} = rec_{w.cmd.name};")
    o.append("}")
    # Random calls: the same arguments go to a and b.
    o.append("inline bool random_call(int fn, Rng& gls_rng, const GlsDispatch& gls_a, const GlsDispatch& gls_b) {")
    o.append("  switch (fn) {")
    for i, w in enumerate(wires):
        if not w.packable:
            continue
        c = w.cmd
        used_count = set()
        keyed = {}
        for s in w.sizes.values():
            if s.param:
                used_count.add(s.param)
            if s.key:
                keyed[s.key] = s.table
        o.append(f"    case GLS_FN_{c.name}: {{")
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
        for p in c.params:
            if not p.pointer:
                continue
            s = w.sizes[p.name]
            if s.kind in ("const", "param", "table"):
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
        o.append(f"      gls_a.{c.name}({c.args()});")
        o.append(f"      gls_b.{c.name}({c.args()});")
        o.append("      return true;")
        o.append("    }")
    o.append("    default: return false;")
    o.append("  }")
    o.append("}")
    return "\n".join(o) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", required=True)
    ap.add_argument("--own-xml", required=True)
    ap.add_argument("--annotations", required=True)
    ap.add_argument("--opcodes", required=True)
    ap.add_argument("--out-dir")
    ap.add_argument("--update", action="store_true", help="append missing commands to the opcode table")
    args = ap.parse_args()

    gl = ET.parse(args.gl_xml).getroot()
    own = ET.parse(args.own_xml).getroot()
    by_name = {}
    for elem in gl.find("commands").findall("command"):
        c = model.Command(elem)
        by_name[c.name] = c
    names, core_count = model.gl_command_names(gl)
    commands = [by_name[n] for n in names] + [model.Command(e) for e in own.find("commands").findall("command")]

    opcode_of, opcode_names = check_and_update_opcodes(args.opcodes, commands, args.update)
    if args.update and not args.out_dir:
        return

    with open(args.annotations, "rb") as f:
        ann = tomllib.load(f)
    tables = ann.get("tables", {})
    for cname in ann.get("class", {}):
        if cname not in by_name and not any(c.name == cname for c in commands):
            fail(f"wire.toml [class]: {cname} is not a command of the API model")
    enum_values = {}
    for name, v, groups, bitmask, origin, suffix in model.enum_entries([(gl, "gl"), (own, "gls")]):
        enum_values[name] = v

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
    model.write(os.path.join(out, "wire_pack.cpp"), emit_pack(wires))
    model.write(os.path.join(out, "wire_unpack.cpp"), emit_unpack(wires))
    model.write(os.path.join(out, "wire_test_cases.inc"), emit_tests(wires, tables, enum_values))


if __name__ == "__main__":
    main()
