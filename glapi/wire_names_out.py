"""Queries whose outputs are object names: which outputs, of which type (gen_wire.py).

The server's GL answers its own names; the decoder turns them back into the client's
before the reply leaves (docs/decisions.md "Object names", docs/wire-protocol.md §3a).
What is a name comes from data:
  - output arrays of `get` commands that gl.xml marks with class= (glGetAttachedShaders);
  - wire.toml [names_out] "glob.param" = "T(P)": where the enum parameter P is an enum of
    [names_out_tables.T], the output's first value is a name of that table's class (a
    gl.xml class= word), or, for "attached(ENUM)", of the type the same query answers
    for pname ENUM (GL_TEXTURE or GL_RENDERBUFFER: an attachment's object name);
  - every core enum whose name says it is a binding (BINDING_RE) must be in some table
    or in [names_out_not_names] (an index, a level, a count): a binding pname new to
    gl.xml fails the build until it is classified.
An unknown command, parameter, table, enum or class fails the build too.
"""
import fnmatch
import re

BINDING_RE = re.compile(r"_BINDING(_|$)")
ATTACHED_RE = re.compile(r"^attached\((GL_\w+)\)$")
# The output types RecordContext::names_to_client takes.
OUTPUT_TYPES = {"GLint", "GLuint", "GLint64", "GLfloat", "GLdouble"}
# What the "attached" query answers -> the NameType of the attachment's name.
ATTACHED_TYPES = {"GL_TEXTURE": "kTexture", "GL_RENDERBUFFER": "kRenderbuffer"}


class NameOutput:
    """One output of one command that carries names: `type` (a NameType) for a whole
    array; or `table` and `key` (the enum parameter) for a pname-driven output."""

    def __init__(self, param, type=None, table=None, key=None, attached=False):
        self.param, self.type, self.table, self.key = param, type, table, key
        self.attached = attached  # the table has attached(ENUM) entries


def load(ann, wires, enum_values, core_enums, name_types, name_type_of, fail):
    """Sets w.names_out (a list of NameOutput) on every packable `get` wire. Returns the
    tables: {table: {enum value: ("type", NameType) | ("attached", enum name)}}."""
    where = "wire.toml"
    # Display lists travel verbatim and syncs as ids: no answer of theirs is translated.
    name_types = {c: t for c, t in name_types.items() if t not in ("kDisplayList", "kSync")}
    raw_tables = ann.get("names_out_tables", {})
    tables = {}
    for tname, entries in raw_tables.items():
        t = tables[tname] = {}
        for enum, cls in entries.items():
            if enum not in enum_values:
                fail(f"{where} [names_out_tables.{tname}]: {enum} is not an enum of gl.xml")
            m = ATTACHED_RE.match(cls)
            if m:
                if m.group(1) not in enum_values:
                    fail(f"{where} [names_out_tables.{tname}] {enum}: {m.group(1)} is not an enum of gl.xml")
                t[enum_values[enum]] = ("attached", m.group(1))
            elif cls in name_types:
                t[enum_values[enum]] = ("type", name_types[cls])
            else:
                fail(f"{where} [names_out_tables.{tname}] {enum} = {cls!r}: not a gl.xml class "
                     f"({', '.join(sorted(name_types))}) or attached(ENUM)")

    not_names = ann.get("names_out_not_names", {}).get("enums", [])
    for e in not_names:
        if e not in enum_values:
            fail(f"{where} [names_out_not_names]: {e} is not an enum of gl.xml")
    classified = {v for t in tables.values() for v in t} | {enum_values[e] for e in not_names}
    for e in sorted(core_enums):
        if BINDING_RE.search(e) and e in enum_values and enum_values[e] not in classified:
            fail(f"{where}: {e} names a binding but is in no [names_out_tables.*] and not in "
                 "[names_out_not_names]: say whether queries answer an object name for it")

    for w in wires:
        w.names_out = []
        if w.packable and w.cls == "get":
            for p in w.cmd.params:
                t = name_type_of(w.cmd, p)
                if p.pointer and not p.const and t and t != "kDisplayList":
                    if p.base not in OUTPUT_TYPES:
                        fail(f"gl.xml: {w.cmd.name}.{p.name} holds names as {p.base}, which the decoder cannot translate")
                    w.names_out.append(NameOutput(p, type=t))

    attached_tables = {n for n, t in tables.items() if any(kind == "attached" for kind, _ in t.values())}
    for pattern, expr in ann.get("names_out", {}).items():
        cglob, _, pname = pattern.partition(".")
        m = re.match(r"^(\w+)\((\w+)\)$", expr)
        if not m or m.group(1) not in tables:
            fail(f"{where} [names_out] {pattern!r} = {expr!r}: not T(P) with T a [names_out_tables.T]")
        matched = [w for w in wires if fnmatch.fnmatchcase(w.cmd.name, cglob)]
        if not matched:
            fail(f"{where} [names_out] {pattern!r}: no command matches")
        for w in matched:
            out = next((p for p in w.cmd.params if p.name == pname), None)
            key = next((p for p in w.cmd.params if p.name == m.group(2)), None)
            if not out or not key or not out.pointer or out.const or key.pointer or key.base != "GLenum":
                fail(f"{where} [names_out] {pattern!r}: {w.cmd.name} has no output {pname!r} and enum {m.group(2)!r}")
            if m.group(1) in attached_tables and out.base != "GLint":
                fail(f"{where} [names_out] {pattern!r}: {w.cmd.name}.{pname} is {out.base}*: an attachment's type is asked as GLint")
            if out.base not in OUTPUT_TYPES:
                fail(f"{where} [names_out] {pattern!r}: {w.cmd.name}.{pname} is {out.base}*, not one of "
                     f"{', '.join(sorted(OUTPUT_TYPES))}")
            if w.packable and w.cls == "get":
                w.names_out.append(NameOutput(out, table=m.group(1), key=key.name, attached=m.group(1) in attached_tables))
    return tables


def table_function(tname):
    return f"names_out_{tname}"


def emit_tables(tables, enum_names):
    """The tables as functions (wire_unpack.cpp): 0 for an enum that is not a name;
    else 1 with *type set, or 2 for an attachment (*attached: the pname to ask)."""
    o = ["", "namespace generated {"]
    for tname, t in sorted(tables.items()):
        o.append(f"int {table_function(tname)}(GLenum gls_e, NameType* gls_type, GLenum* gls_attached) {{")
        o.append("  (void)gls_attached;")
        o.append("  switch (gls_e) {")
        for v, (kind, what) in sorted(t.items()):
            if kind == "type":
                o.append(f"    case 0x{v:X}: *gls_type = NameType::{what}; return 1;  // {enum_names.get(v, '')}")
            else:
                o.append(f"    case 0x{v:X}: *gls_attached = {what}; return 2;  // {enum_names.get(v, '')}")
        o += ["    default: return 0;", "  }", "}"]
    o.append("}  // namespace generated")
    return o


def emit_declarations(tables):
    return [f"int {table_function(t)}(GLenum gls_e, NameType* gls_type, GLenum* gls_attached);" for t in sorted(tables)]


def emit_translation(w, indent):
    """Lines that translate w's name outputs in the reply at gls_out (GL's call made, the
    written map done: units GL did not write are 0, which stays 0)."""
    o = []
    for n in w.names_out:
        p = n.param
        ptr = f"gls_names_{p.name}"
        o.append(f"{indent}if ({p.base}* {ptr} = gls_bytes_{p.name} == kNullMark ? nullptr"
                 f" : reinterpret_cast<{p.base}*>(gls_out + gls_off_{p.name})) {{")
        if n.type:
            o.append(f"{indent}  gls_rc.names_to_client(NameType::{n.type}, {ptr}, gls_bytes_{p.name} / sizeof({p.base}));")
        else:
            o.append(f"{indent}  NameType gls_type = NameType::kCount;")
            o.append(f"{indent}  GLenum gls_attached = 0;")
            o.append(f"{indent}  const int gls_kind = {table_function(n.table)}({n.key}, &gls_type, &gls_attached);")
            if not n.attached:
                o.append(f"{indent}  if (gls_kind == 1) gls_rc.names_to_client(gls_type, {ptr}, 1);")
                o.append(f"{indent}}}")
                continue
            o.append(f"{indent}  if (gls_kind == 2 && {ptr}[0] != 0) {{")
            o.append(f"{indent}    // An attachment's name: its type is what GL answers for gls_attached.")
            o.append(f"{indent}    GLint gls_object_type = 0;")
            args = ", ".join("gls_attached" if q.name == n.key else
                             "&gls_object_type" if q.name == p.name else q.name
                             for q in w.cmd.params)
            o.append(f"{indent}    gls_d.{w.cmd.name}({args});")
            choice = " : ".join(f"gls_object_type == {e} ? NameType::{t}" for e, t in sorted(ATTACHED_TYPES.items()))
            o.append(f"{indent}    gls_type = {choice} : NameType::kCount;")
            o.append(f"{indent}  }}")
            o.append(f"{indent}  if (gls_kind == 1 || (gls_kind == 2 && gls_type != NameType::kCount))")
            o.append(f"{indent}    gls_rc.names_to_client(gls_type, {ptr}, 1);")
        o.append(f"{indent}}}")
    return o
