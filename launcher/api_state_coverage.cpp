// glstream api coverage --state: which glGet pnames the state tracker answers (by glGet*v
// or, for per-index state, glGet*i_v), against the pnames gl.xml lists for glGet (enums
// in its "GetPName" group).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "commands.h"
#include "glstream/gl_api_info.h"
#include "glstream/state/context.h"

namespace gls::launcher {

namespace {

bool in_group(const char* groups, const char* group) {
  const size_t n = std::strlen(group);
  for (const char* p = groups; (p = std::strstr(p, group)) != nullptr; p += n) {
    const bool starts = p == groups || p[-1] == ',';
    const bool ends = p[n] == '\0' || p[n] == ',';
    if (starts && ends) return true;
  }
  return false;
}

// glGetTexParameter*/glGetTextureParameter*: the pnames answered per texture object
// against gl.xml's GetTextureParameter group (and those answered outside it).
void texture_parameter_coverage() {
  std::vector<const char*> covered, missing, extra;
  uint64_t last = ~uint64_t{0};
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!in_group(e.groups, "GetTextureParameter") || e.value == last) continue;
    last = e.value;
    (state::Context::tex_parameter_component_count(GLenum(e.value)) ? covered : missing).push_back(e.name);
  }
  for (size_t k = 0; k < state::kTexParameterPnameCount; ++k) {
    bool listed = false;
    for (size_t i = 0; i < gls_enum_count; ++i)
      listed = listed || (gls_enum_table[i].value == state::kTexParameterPnames[k].pname &&
                          in_group(gls_enum_table[i].groups, "GetTextureParameter"));
    if (!listed) extra.push_back(state::kTexParameterPnames[k].name);
  }
  std::printf("\ntexture parameters (glGetTexParameter*, glGetTextureParameter*; level parameters are "
              "forwarded): %zu of %zu pnames of gl.xml group GetTextureParameter answered locally, %zu more\n",
              covered.size(), covered.size() + missing.size(), extra.size());
  std::printf("  covered:");
  for (const char* n : covered) std::printf(" %s", n);
  std::printf("\n  covered, not in GetTextureParameter:");
  for (const char* n : extra) std::printf(" %s", n);
  std::printf("\n  not covered (forwarded):");
  for (const char* n : missing) std::printf(" %s", n);
  std::printf("\n");
}

// glGetBufferParameter*/glGetNamedBufferParameter*: the pnames answered per buffer
// object against gl.xml's BufferPNameARB group.
void buffer_parameter_coverage() {
  std::vector<const char*> covered, missing;
  uint64_t last = ~uint64_t{0};
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!in_group(e.groups, "BufferPNameARB") || e.value == last) continue;
    last = e.value;
    bool answered = false;
    for (size_t k = 0; k < state::kBufferParameterPnameCount; ++k)
      answered = answered || state::kBufferParameterPnames[k].pname == GLenum(e.value);
    (answered ? covered : missing).push_back(e.name);
  }
  std::printf("\nbuffer parameters (glGetBufferParameter{iv,i64v}, glGetNamedBufferParameter{iv,i64v}; "
              "those through AMD_pinned_memory's target are forwarded): %zu of %zu pnames of gl.xml group BufferPNameARB "
              "answered locally\n",
              covered.size(), covered.size() + missing.size());
  std::printf("  covered:");
  for (const char* n : covered) std::printf(" %s", n);
  std::printf("\n  not covered (forwarded):");
  for (const char* n : missing) std::printf(" %s", n);
  std::printf("\n");
}

// Vertex array objects: the attribute pnames of glGetVertexAttrib*/glGetVertexArrayIndexediv
// and the binding pnames of glGet*i_v/glGetVertexArrayIndexed{,64}iv, against gl.xml's
// VertexAttribEnum/VertexArrayPName groups.
void vertex_array_coverage() {
  std::vector<const char*> covered, missing;
  uint64_t last = ~uint64_t{0};
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!(in_group(e.groups, "VertexAttribEnum") || in_group(e.groups, "VertexArrayPName") ||
          in_group(e.groups, "VertexAttribPropertyARB")) ||
        e.value == last)
      continue;
    last = e.value;
    bool answered = e.value == GL_ELEMENT_ARRAY_BUFFER_BINDING || e.value == GL_CURRENT_VERTEX_ATTRIB;
    for (size_t k = 0; k < state::kVertexAttribArrayPnameCount; ++k)
      answered = answered || state::kVertexAttribArrayPnames[k].pname == e.value;
    for (size_t k = 0; k < state::kVertexBindingPnameCount; ++k)
      answered = answered || state::kVertexBindingPnames[k].pname == e.value;
    (answered ? covered : missing).push_back(e.name);
  }
  std::printf("\nvertex array objects (glGetVertexAttrib*v, glGetVertexAttribPointerv, glGetVertexArray*iv, "
              "glGet*i_v of the bindings; GL_CURRENT_VERTEX_ATTRIB through glGetVertexAttrib{f,i,d}v only): %zu of "
              "%zu pnames of gl.xml groups VertexAttribEnum/VertexAttribPropertyARB/VertexArrayPName answered "
              "locally\n",
              covered.size(), covered.size() + missing.size());
  std::printf("  covered:");
  for (const char* n : covered) std::printf(" %s", n);
  std::printf("\n  not covered (forwarded):");
  for (const char* n : missing) std::printf(" %s", n);
  std::printf("\n");
}

// glGet{,Named}FramebufferParameteriv: the default parameters answered per framebuffer
// object, against gl.xml's GetFramebufferParameter group (and glIsFramebuffer,
// glIsRenderbuffer).
void framebuffer_parameter_coverage() {
  std::vector<const char*> covered, missing, extra;
  uint64_t last = ~uint64_t{0};
  const auto answered = [](uint64_t value) {
    for (size_t k = 0; k < state::kFramebufferParameterPnameCount; ++k)
      if (state::kFramebufferParameterPnames[k].pname == value) return true;
    return false;
  };
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!in_group(e.groups, "GetFramebufferParameter") || e.value == last) continue;
    last = e.value;
    (answered(e.value) ? covered : missing).push_back(e.name);
  }
  for (size_t k = 0; k < state::kFramebufferParameterPnameCount; ++k) {
    bool listed = false;
    for (size_t i = 0; i < gls_enum_count; ++i)
      listed = listed || (gls_enum_table[i].value == state::kFramebufferParameterPnames[k].pname &&
                          in_group(gls_enum_table[i].groups, "GetFramebufferParameter"));
    if (!listed) extra.push_back(state::kFramebufferParameterPnames[k].name);
  }
  std::printf("\nframebuffer objects (glGet{,Named}FramebufferParameteriv; glIsFramebuffer, glIsRenderbuffer; "
              "attachments and renderbuffer storage are forwarded): %zu of %zu pnames of gl.xml group "
              "GetFramebufferParameter answered locally, %zu more\n",
              covered.size(), covered.size() + missing.size(), extra.size());
  std::printf("  covered:");
  for (const char* n : covered) std::printf(" %s", n);
  std::printf("\n  covered, not in GetFramebufferParameter:");
  for (const char* n : extra) std::printf(" %s", n);
  std::printf("\n  not covered (forwarded):");
  for (const char* n : missing) std::printf(" %s", n);
  std::printf("\n");
}

}  // namespace

int state_coverage(bool summary_only) {
  // One row per value: gls_enum_table is sorted by value, preferred name first.
  std::vector<const GlsEnumInfo*> covered, missing;
  uint64_t last = ~uint64_t{0};
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!in_group(e.groups, "GetPName") || e.value == last) continue;
    last = e.value;
    bool answered =
        state::field_for_pname(GLenum(e.value)) >= 0 || state::field_for_indexed_pname(GLenum(e.value)) >= 0;
    answered = answered || e.value == GL_ELEMENT_ARRAY_BUFFER_BINDING;  // the bound VAO's (vertex_arrays.cpp)
    for (size_t k = 0; k < state::kVertexBindingPnameCount; ++k)  // the bound VAO's bindings (glGet*i_v)
      answered = answered || state::kVertexBindingPnames[k].pname == e.value;
    (answered ? covered : missing).push_back(&e);
  }
  // Pnames the tracker answers that gl.xml does not put in GetPName (still glGet-able).
  // (A pname answered both ways, GL_UNIFORM_BUFFER_BINDING, has two fields: listed once.)
  std::vector<const state::FieldInfo*> extra;
  for (const state::FieldInfo& f : state::kFields) {
    if (f.pname == 0) continue;  // storage only (a matrix stack's lower levels)
    bool listed = false;
    for (const GlsEnumInfo* e : covered) listed = listed || e->value == f.pname;
    for (const state::FieldInfo* x : extra) listed = listed || x->pname == f.pname;
    if (!listed) extra.push_back(&f);
  }
  unsigned indexed = 0;
  for (const state::FieldInfo& f : state::kFields) indexed += f.indexed != 0;
  // Answered from other state (the current matrix, transposed matrices) or constants.
  for (size_t i = 0; i < state::Context::kDerivedPnameCount; ++i) {
    const state::DerivedPname& d = state::Context::kDerivedPnames[i];
    if (state::field_for_pname(d.pname) >= 0) continue;
    auto found = std::find_if(missing.begin(), missing.end(), [&](const GlsEnumInfo* e) { return e->value == d.pname; });
    if (found != missing.end()) {
      covered.push_back(*found);
      missing.erase(found);
    }
  }
  std::printf("state tracker: %zu of %zu glGet pnames (gl.xml group GetPName) answered locally; "
              "%zu more outside that group; %u fields per index (glGet*i_v, glIsEnabledi); "
              "glGetString/glGetStringi once a server gives its strings\n",
              covered.size(), covered.size() + missing.size(), extra.size(), indexed);
  if (summary_only) return kExitOk;
  std::printf("\ncovered (%zu):\n", covered.size());
  for (const GlsEnumInfo* e : covered) std::printf("  %s\n", e->name);
  std::printf("\ncovered, not in GetPName (%zu):\n", extra.size());
  for (const state::FieldInfo* f : extra) std::printf("  %s\n", f->pname_name);
  std::printf("\nnot covered (%zu): forwarded to the real GL\n", missing.size());
  for (const GlsEnumInfo* e : missing) std::printf("  %s\n", e->name);
  texture_parameter_coverage();
  vertex_array_coverage();
  framebuffer_parameter_coverage();
  buffer_parameter_coverage();
  return kExitOk;
}

}  // namespace gls::launcher
