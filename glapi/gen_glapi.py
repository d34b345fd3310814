#!/usr/bin/env python3
"""Generates glstream's per-function API model from the Khronos registry.

Inputs: gl.xml (every command of API "gl": core, compatibility and every GL extension),
glx.xml (GLX prototypes) and glapi/glstream.xml (our own commands, in gl.xml's format).

Outputs, in OUT_DIR (the build tree; nothing generated is committed):
  glstream/gl_api.h        types, enums, function-pointer types, GlsDispatch, function ids
  glstream/gl_functions.inc  X-macro list GLS_FUNCTION(ret, name, (params), (args))
  glstream/glx_functions.inc X-macro list GLS_GLX_FUNCTION(ret, name, (params), (args))
  gl_api_info.c            function, parameter and enum tables (see gl_api_info.h)

Standard library only; CMake runs it at build time.
"""
import argparse
import hashlib
import os
import re
import sys
import xml.etree.ElementTree as ET

CXX_KEYWORDS = {
    "alignas", "alignof", "and", "asm", "auto", "bool", "break", "case", "catch", "char",
    "class", "const", "continue", "default", "delete", "do", "double", "else", "enum",
    "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
    "inline", "int", "long", "mutable", "namespace", "new", "not", "operator", "or",
    "private", "protected", "public", "register", "return", "short", "signed", "sizeof",
    "static", "struct", "switch", "template", "this", "throw", "true", "try", "typedef",
    "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "while",
}

# Scalar kinds as seen by the print SPU and the libffi interception layer.
# Must match GlsValueKind in spu/include/glstream/gl_api_info.h.
SCALAR_KINDS = {
    "GLenum": "GLS_KIND_ENUM", "GLbitfield": "GLS_KIND_BITFIELD",
    "GLboolean": "GLS_KIND_BOOLEAN", "GLbyte": "GLS_KIND_INT8", "GLubyte": "GLS_KIND_UINT8",
    "GLchar": "GLS_KIND_INT8", "GLcharARB": "GLS_KIND_INT8",
    "GLshort": "GLS_KIND_INT16", "GLushort": "GLS_KIND_UINT16",
    "GLhalf": "GLS_KIND_UINT16", "GLhalfARB": "GLS_KIND_UINT16", "GLhalfNV": "GLS_KIND_UINT16",
    "GLint": "GLS_KIND_INT32", "GLsizei": "GLS_KIND_INT32", "GLfixed": "GLS_KIND_INT32",
    "GLclampx": "GLS_KIND_INT32",
    "GLuint": "GLS_KIND_UINT32", "GLhandleARB": "GLS_KIND_UINT32",
    "GLint64": "GLS_KIND_INT64", "GLint64EXT": "GLS_KIND_INT64",
    "GLintptr": "GLS_KIND_INT64", "GLintptrARB": "GLS_KIND_INT64",
    "GLsizeiptr": "GLS_KIND_INT64", "GLsizeiptrARB": "GLS_KIND_INT64",
    "GLvdpauSurfaceNV": "GLS_KIND_INT64",
    "GLuint64": "GLS_KIND_UINT64", "GLuint64EXT": "GLS_KIND_UINT64",
    "GLfloat": "GLS_KIND_FLOAT", "GLclampf": "GLS_KIND_FLOAT",
    "GLdouble": "GLS_KIND_DOUBLE", "GLclampd": "GLS_KIND_DOUBLE",
    "GLsync": "GLS_KIND_POINTER", "GLeglImageOES": "GLS_KIND_POINTER",
    "GLeglClientBufferEXT": "GLS_KIND_POINTER",
    "GLDEBUGPROC": "GLS_KIND_POINTER", "GLDEBUGPROCARB": "GLS_KIND_POINTER",
    "GLDEBUGPROCKHR": "GLS_KIND_POINTER", "GLDEBUGPROCAMD": "GLS_KIND_POINTER",
    "GLVULKANPROCNV": "GLS_KIND_POINTER",
    "void": "GLS_KIND_VOID",
}

GLX_SCALAR_KINDS = {
    "int": "GLS_KIND_INT32", "int32_t": "GLS_KIND_INT32", "Status": "GLS_KIND_INT32", "GLXVideoCaptureDeviceNV": "GLS_KIND_UINT64", "GLXContextID": "GLS_KIND_UINT64", "char": "GLS_KIND_INT8", "unsigned int": "GLS_KIND_UINT32", "Bool": "GLS_KIND_INT32",
    "float": "GLS_KIND_FLOAT", "int64_t": "GLS_KIND_INT64", "unsigned long": "GLS_KIND_UINT64",
    "long": "GLS_KIND_INT64",
    "XID": "GLS_KIND_UINT64", "Window": "GLS_KIND_UINT64", "Pixmap": "GLS_KIND_UINT64",
    "Font": "GLS_KIND_UINT64", "Colormap": "GLS_KIND_UINT64", "GLXDrawable": "GLS_KIND_UINT64",
    "GLXPixmap": "GLS_KIND_UINT64", "GLXWindow": "GLS_KIND_UINT64", "GLXPbuffer": "GLS_KIND_UINT64",
    "GLXContextID": "GLS_KIND_UINT64", "GLXVideoCaptureDeviceNV": "GLS_KIND_UINT64",
    "GLXVideoDeviceNV": "GLS_KIND_UINT32", "GLXVideoSourceSGIX": "GLS_KIND_UINT64",
    "GLXPbufferSGIX": "GLS_KIND_UINT64", "GLXFBConfigIDSGIX": "GLS_KIND_UINT64",
    "GLenum": "GLS_KIND_ENUM", "GLint": "GLS_KIND_INT32", "GLuint": "GLS_KIND_UINT32",
    "GLsizei": "GLS_KIND_INT32", "GLboolean": "GLS_KIND_BOOLEAN", "GLfloat": "GLS_KIND_FLOAT",
    "GLbitfield": "GLS_KIND_BITFIELD", "GLintptr": "GLS_KIND_INT64", "GLsizeiptr": "GLS_KIND_INT64",
    "void": "GLS_KIND_VOID",
}


def text_of(elem):
    """The C text of a <proto> or <param>, with <name> removed."""
    parts = [elem.text or ""]
    for child in elem:
        if child.tag != "name":
            parts.append(child.text or "")
        parts.append(child.tail or "")
    return re.sub(r"\s+", " ", "".join(parts)).strip()


class Param:
    def __init__(self, elem):
        self.name = elem.find("name").text
        if self.name in CXX_KEYWORDS:
            self.name += "_"
        self.ctype = text_of(elem)
        ptype = elem.find("ptype")
        self.base = ptype.text if ptype is not None else re.sub(r"\bconst\b|\*|\bstruct\b", "", self.ctype).strip()
        self.pointer = "*" in self.ctype
        self.const = self.ctype.startswith("const")
        self.group = elem.get("group", "")
        self.length = elem.get("len", "")


class Command:
    def __init__(self, elem):
        proto = elem.find("proto")
        self.name = proto.find("name").text
        self.ret = text_of(proto)
        ptype = proto.find("ptype")
        self.ret_base = ptype.text if ptype is not None else self.ret.replace("*", "").replace("const", "").strip()
        self.ret_pointer = "*" in self.ret
        self.ret_group = proto.get("group", "")
        self.params = [Param(p) for p in elem.findall("param")]

    def decl(self):
        if not self.params:
            return "void"
        return ", ".join(f"{p.ctype} {p.name}" for p in self.params)

    def args(self):
        return ", ".join(p.name for p in self.params)


def gl_command_names(root):
    """Every command of API "gl": the GL 1.0-4.6 features (all profiles) and every
    extension whose `supported` lists gl, through require blocks for api gl or any api."""
    names = []
    seen = set()

    def take(require):
        api = require.get("api")
        if api is not None and api != "gl":
            return
        for cmd in require.findall("command"):
            n = cmd.get("name")
            if n not in seen:
                seen.add(n)
                names.append(n)

    for feature in root.findall("feature"):
        if feature.get("api") == "gl":
            for require in feature.findall("require"):
                take(require)
    core_count = len(names)
    for ext in root.find("extensions").findall("extension"):
        if "gl" in ext.get("supported", "").split("|"):
            for require in ext.findall("require"):
                take(require)
    return names, core_count


def enum_entries(roots_with_origin):
    """All enums for API gl: list of (name, value_int, groups, is_bitmask, from_core)."""
    entries = {}
    for root, origin in roots_with_origin:
        for block in root.findall("enums"):
            bitmask = block.get("type") == "bitmask"
            block_group = block.get("group", "")
            for e in block.findall("enum"):
                api = e.get("api")
                if api is not None and api != "gl":
                    continue
                name = e.get("name")
                value = e.get("value")
                try:
                    v = int(value, 0)
                except ValueError:
                    continue
                if v < 0:
                    v &= (1 << 64) - 1
                groups = [g for g in e.get("group", "").split(",") if g]
                if block_group and block_group not in groups:
                    groups.append(block_group)
                suffix = value.lower().rstrip("0123456789abcdefx")  # u, ull
                entries[name] = (name, v, groups, bitmask, origin, suffix)
    return list(entries.values())


VENDOR_SUFFIX = re.compile(r"_(ARB|EXT|KHR|OES|NV|NVX|AMD|ATI|APPLE|SGI|SGIS|SGIX|IBM|INTEL|MESA|MESAX|SUN|SUNX|HP|3DFX|OML|OVR|PGI|REND|S3|WIN|GREMEDY|INGR|QCOM|IMG|ANGLE|ARM|VIV|FJ|DMP|EXTX|I3D|HUAWEI|MSFT)$")


def preferred_order(entry, core_enum_names):
    name = entry[0]
    return (0 if name in core_enum_names else 1, 1 if VENDOR_SUFFIX.search(name) else 0, len(name), name)


def core_enum_set(root):
    names = set()
    for feature in root.findall("feature"):
        if feature.get("api") == "gl":
            for require in feature.findall("require"):
                for e in require.findall("enum"):
                    names.add(e.get("name"))
    return names


def c_string(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def emit_types(root, out):
    for t in root.find("types").findall("type"):
        api = t.get("api")
        if api is not None and api != "gl":
            continue
        if t.get("name") == "khrplatform":
            out.append("#include <KHR/khrplatform.h>")
            continue
        text = t.text or ""
        for child in t:
            if child.tag == "apientry":
                text += "GLAPIENTRY"
            else:
                text += child.text or ""
            text += child.tail or ""
        text = text.strip()
        if text:
            out.append(text)


def scalar_kind(base, pointer, table, where):
    if pointer:
        return "GLS_KIND_POINTER"
    kind = table.get(base)
    if kind is None:
        if base.startswith("struct") or base in ("Display", "XVisualInfo", "GLXFBConfig", "GLXContext",
                                                 "GLXFBConfigSGIX", "DMparams", "DMbuffer",
                                                 "VLServer", "VLPath", "VLNode", "__GLXextFuncPtr",
                                                 "GLXHyperpipeNetworkSGIX", "GLXHyperpipeConfigSGIX",
                                                 "GLXPipeRect", "GLXPipeRectLimits", "GLXContextID"):
            return "GLS_KIND_POINTER"
        sys.exit(f"gen_glapi: {where}: no scalar kind for type '{base}'; add it to the kind table")
    return kind


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gl-xml", required=True)
    ap.add_argument("--glx-xml", required=True)
    ap.add_argument("--own-xml", required=True)
    ap.add_argument("--out-dir", required=True)
    args = ap.parse_args()

    gl = ET.parse(args.gl_xml).getroot()
    glx = ET.parse(args.glx_xml).getroot()
    own = ET.parse(args.own_xml).getroot()

    by_name = {}
    for elem in gl.find("commands").findall("command"):
        c = Command(elem)
        by_name[c.name] = c
    names, core_count = gl_command_names(gl)
    commands = [by_name[n] for n in names]
    own_commands = [Command(e) for e in own.find("commands").findall("command")]
    all_commands = commands + own_commands

    glx_commands = []
    for elem in glx.find("commands").findall("command"):
        glx_commands.append(Command(elem))

    os.makedirs(os.path.join(args.out_dir, "glstream"), exist_ok=True)

    # The API hash names every slot and its signature, in order: a SPU or peer built
    # against a different table is refused instead of calling the wrong slot.
    signature_text = "\n".join(f"{c.ret} {c.name}({c.decl()})" for c in all_commands)
    api_hash = hashlib.sha256(signature_text.encode()).hexdigest()[:16]

    # ---- gl_api.h
    h = []
    h.append("/* Generated by glapi/gen_glapi.py from gl.xml and glapi/glstream.xml. Do not edit. */")
    h.append("#ifndef GLSTREAM_GL_API_H\n#define GLSTREAM_GL_API_H")
    h.append("/* glstream's complete GL API: use it instead of <GL/gl.h>, never together with it. */")
    h.append("#define __gl_h_ 1\n#define __GL_H__ 1\n#define __glext_h_ 1\n#define __gl_glext_h_ 1")
    h.append("#ifndef GLAPIENTRY\n#define GLAPIENTRY\n#endif\n#ifndef APIENTRY\n#define APIENTRY GLAPIENTRY\n#endif")
    h.append("#ifndef APIENTRYP\n#define APIENTRYP APIENTRY *\n#endif\n#ifndef GLAPI\n#define GLAPI extern\n#endif")
    h.append("#include <stddef.h>\n#include <stdint.h>")
    emit_types(gl, h)
    h.append("#ifdef __cplusplus\nextern \"C\" {\n#endif")
    h.append(f"#define GLS_API_HASH 0x{api_hash}ull")
    h.append(f"#define GLS_FUNCTION_COUNT {len(all_commands)}")
    h.append(f"#define GLS_GL_FUNCTION_COUNT {len(commands)}")
    h.append(f"#define GLS_GL_CORE_FUNCTION_COUNT {core_count}")
    h.append(f"#define GLS_GLX_FUNCTION_COUNT {len(glx_commands)}")

    entries = enum_entries([(gl, "gl"), (own, "gls")])
    seen_defines = set()
    for name, v, groups, bitmask, origin, suffix in entries:
        if name in seen_defines:
            continue
        seen_defines.add(name)
        literal = f"0x{v:X}"
        if suffix.startswith("ull") or v > 0xFFFFFFFF:
            literal += "ull"
        elif suffix.startswith("u"):
            literal += "u"
        h.append(f"#define {name} {literal}")

    for c in all_commands:
        h.append(f"typedef {c.ret} (GLAPIENTRY *gls_pfn_{c.name})({c.decl()});")
    h.append("/* One slot per command, in the order of GlsFunctionId. */")
    h.append("typedef struct GlsDispatch {")
    for c in all_commands:
        h.append(f"  gls_pfn_{c.name} {c.name};")
    h.append("} GlsDispatch;")
    h.append("typedef enum GlsFunctionId {")
    for i, c in enumerate(all_commands):
        h.append(f"  GLS_FN_{c.name} = {i},")
    h.append(f"  GLS_FN_COUNT = {len(all_commands)}")
    h.append("} GlsFunctionId;")
    h.append("#ifdef __cplusplus\n}\n#endif")
    h.append("#endif")
    write(os.path.join(args.out_dir, "glstream", "gl_api.h"), "\n".join(h) + "\n")

    # ---- X-macro lists
    def xmacro(macro, cmds):
        lines = [f"/* Generated by glapi/gen_glapi.py. {macro}(ret, name, (params), (args)) */"]
        for c in cmds:
            lines.append(f"{macro}({c.ret}, {c.name}, ({c.decl()}), ({c.args()}))")
        return "\n".join(lines) + "\n"

    write(os.path.join(args.out_dir, "glstream", "gl_functions.inc"), xmacro("GLS_FUNCTION", all_commands))
    write(os.path.join(args.out_dir, "glstream", "gl_app_functions.inc"), xmacro("GLS_FUNCTION", commands))
    write(os.path.join(args.out_dir, "glstream", "glx_functions.inc"), xmacro("GLS_GLX_FUNCTION", glx_commands))

    # ---- gl_api_info.c
    core_names = core_enum_set(gl)
    c = ["/* Generated by glapi/gen_glapi.py. Do not edit. */", '#include "glstream/gl_api_info.h"']
    params_rows = []
    func_rows = []

    def add_function(cmd, table, where_prefix, origin):
        first = len(params_rows)
        for p in cmd.params:
            kind = scalar_kind(p.base, p.pointer, table, f"{where_prefix}{cmd.name}.{p.name}")
            string = p.pointer and p.base in ("GLchar", "GLcharARB", "GLubyte", "char") and p.ctype.count("*") == 1
            flags = []
            if p.pointer:
                flags.append("GLS_PARAM_POINTER")
            if p.const:
                flags.append("GLS_PARAM_CONST")
            if string and p.const:
                flags.append("GLS_PARAM_STRING")
            pointee = scalar_kind(p.base, False, table, f"{where_prefix}{cmd.name}.{p.name}") if p.pointer and p.ctype.count("*") == 1 else "GLS_KIND_POINTER"
            params_rows.append(f"  {{{c_string(p.name)}, {c_string(p.ctype)}, {kind}, {pointee}, {'|'.join(flags) or '0'}, {c_string(p.group)}, {c_string(p.length)}}},")
        rkind = scalar_kind(cmd.ret_base, cmd.ret_pointer, table, f"{where_prefix}{cmd.name} return")
        func_rows.append(f"  {{{c_string(cmd.name)}, {c_string(cmd.ret)}, {rkind}, {c_string(cmd.ret_group)}, {first}, {len(cmd.params)}, {origin}}},")

    for i, cmd in enumerate(all_commands):
        origin = "GLS_ORIGIN_CORE" if i < core_count else ("GLS_ORIGIN_EXTENSION" if i < len(commands) else "GLS_ORIGIN_GLSTREAM")
        add_function(cmd, SCALAR_KINDS, "gl.xml:", origin)
    glx_first = len(func_rows)
    for cmd in glx_commands:
        add_function(cmd, {**SCALAR_KINDS, **GLX_SCALAR_KINDS}, "glx.xml:", "GLS_ORIGIN_GLX")

    c.append("static const GlsParamInfo gls_params[] = {")
    c.extend(params_rows or ["  {0}"])
    c.append("};")
    c.append("static const GlsFunctionInfo gls_function_rows[] = {")
    c.extend(func_rows)
    c.append("};")
    c.append(f"const GlsParamInfo* const gls_param_table = gls_params;")
    c.append(f"const GlsFunctionInfo* const gls_function_table = gls_function_rows;")
    c.append(f"const GlsFunctionInfo* const gls_glx_function_table = gls_function_rows + {glx_first};")

    entries.sort(key=lambda e: (e[1], preferred_order(e, core_names)))
    c.append("static const GlsEnumInfo gls_enum_rows[] = {")
    for name, v, groups, bitmask, origin, suffix in entries:
        c.append(f"  {{0x{v:X}ull, {c_string(name)}, {c_string(','.join(groups))}, {1 if bitmask else 0}}},")
    c.append("};")
    c.append("const GlsEnumInfo* const gls_enum_table = gls_enum_rows;")
    c.append(f"const size_t gls_enum_count = {len(entries)};")
    c.append(f"const char gls_api_hash_text[] = \"{api_hash}\";")
    write(os.path.join(args.out_dir, "gl_api_info.c"), "\n".join(c) + "\n")


def write(path, text):
    # Rewrite only on change, so a re-run does not force a rebuild of everything.
    try:
        with open(path) as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    with open(path, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
