// glstream api coverage --state: which glGet pnames the state tracker answers (by glGet*v
// or, for per-index state, glGet*i_v), against the pnames gl.xml lists for glGet (enums
// in its "GetPName" group).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "commands.h"
#include "glstream/gl_api_info.h"
#include "glstream/format_facts.h"
#include "glstream/program_interface.h"
#include "glstream/state/context.h"
#include "gl_constants_probe.h"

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

// The pnames of one object family: those of its gl.xml groups the tracker answers, those
// it forwards, and those it answers that the groups do not list.
struct FamilyCoverage {
  std::vector<const char*> covered, missing, extra;
};

bool in_any_group(const char* groups, std::initializer_list<const char*> wanted) {
  for (const char* g : wanted)
    if (in_group(groups, g)) return true;
  return false;
}

// One entry per value (gls_enum_table is sorted by value, preferred name first) of any of
// `groups`, split by `answered(value)`.
template <class Answered>
FamilyCoverage group_coverage(std::initializer_list<const char*> groups, Answered answered) {
  FamilyCoverage c;
  uint64_t last = ~uint64_t{0};
  for (size_t i = 0; i < gls_enum_count; ++i) {
    const GlsEnumInfo& e = gls_enum_table[i];
    if (!in_any_group(e.groups, groups) || e.value == last) continue;
    last = e.value;
    (answered(e.value) ? c.covered : c.missing).push_back(e.name);
  }
  return c;
}

// A tracker table of pnames (.pname, .name): whether it holds `value`.
template <class Pname>
bool in_table(const Pname* table, size_t count, uint64_t value) {
  for (size_t k = 0; k < count; ++k)
    if (table[k].pname == value) return true;
  return false;
}

// The table's pnames that gl.xml does not put in `group` go to `c.extra`.
template <class Pname>
void add_unlisted(FamilyCoverage& c, const Pname* table, size_t count, const char* group) {
  for (size_t k = 0; k < count; ++k) {
    bool listed = false;
    for (size_t i = 0; i < gls_enum_count; ++i)
      listed = listed || (gls_enum_table[i].value == table[k].pname && in_group(gls_enum_table[i].groups, group));
    if (!listed) c.extra.push_back(table[k].name);
  }
}

// The lists under a family's heading; `extra_group` names the group of the "covered, not
// in" list (null: the family has none).
void print_lists(const FamilyCoverage& c, const char* extra_group) {
  std::printf("  covered:");
  for (const char* n : c.covered) std::printf(" %s", n);
  if (extra_group) {
    std::printf("\n  covered, not in %s:", extra_group);
    for (const char* n : c.extra) std::printf(" %s", n);
  }
  std::printf("\n  not covered (forwarded):");
  for (const char* n : c.missing) std::printf(" %s", n);
  std::printf("\n");
}

// The pnames the send SPU answers from its format cache (spu/send/format_cache.cpp), not
// the tracker: taken out of `missing` (by value) and printed as their own list.
void print_format_cache_pnames(std::vector<const char*>& missing, std::span<const uint32_t> pnames) {
  const auto value_of = [](const char* name) {
    for (size_t i = 0; i < gls_enum_count; ++i)
      if (std::strcmp(gls_enum_table[i].name, name) == 0) return gls_enum_table[i].value;
    return ~uint64_t{0};
  };
  std::printf("  answered by the send SPU's format cache (one round trip per format key):");
  for (uint32_t pname : pnames) {
    const char* name = nullptr;
    for (size_t i = 0; i < gls_enum_count && !name; ++i)
      if (gls_enum_table[i].value == pname) name = gls_enum_table[i].name;
    std::printf(" %s", name ? name : "?");
  }
  std::printf("\n");
  std::erase_if(missing, [&](const char* name) {
    const uint64_t v = value_of(name);
    return std::find(pnames.begin(), pnames.end(), v) != pnames.end();
  });
}

// glGetTexParameter*/glGetTextureParameter*: the pnames answered per texture object
// against gl.xml's GetTextureParameter group (and those answered outside it).
void texture_parameter_coverage() {
  FamilyCoverage c = group_coverage({"GetTextureParameter"}, [](uint64_t value) {
    return state::Context::tex_parameter_component_count(GLenum(value)) != 0;
  });
  add_unlisted(c, state::kTexParameterPnames, state::kTexParameterPnameCount, "GetTextureParameter");
  std::printf("\ntexture parameters (glGetTexParameter*, glGetTextureParameter*; level parameters below): "
              "%zu of %zu pnames of gl.xml group GetTextureParameter answered locally, %zu more\n",
              c.covered.size(), c.covered.size() + c.missing.size(), c.extra.size());
  print_lists(c, "GetTextureParameter");
}

// glGetTexLevelParameter*/glGetTextureLevelParameter*: the level pnames answered per
// level image. gl.xml puts them in GetTextureParameter too: the group's pnames that are
// no texture parameter the tracker answers are listed as not covered.
void texture_level_coverage() {
  FamilyCoverage c = group_coverage({"GetTextureParameter"}, [](uint64_t value) {
    return in_table(state::kTexLevelPnames, state::kTexLevelPnameCount, value) ||
           state::Context::tex_parameter_component_count(GLenum(value)) != 0;
  });
  c.covered.clear();  // (the texture parameters: listed above)
  for (size_t k = 0; k < state::kTexLevelPnameCount; ++k) c.covered.push_back(state::kTexLevelPnames[k].name);
  std::printf("\ntexture level parameters (glGetTexLevelParameter{iv,fv}, glGetTextureLevelParameter{iv,fv}, "
              "levels 0-%d of images the tracker applied; proxies, buffer textures and formats it cannot match are "
              "forwarded): %zu pnames answered locally, %zu other pnames of gl.xml group GetTextureParameter\n",
              state::kKnownLevels - 1, c.covered.size(), c.missing.size());
  print_format_cache_pnames(c.missing, wire::kTextureFormatPnames);
  print_lists(c, nullptr);
}

// One object family's pnames (a tracker table) against one gl.xml group: "`title`: N of
// M pnames of gl.xml group G answered locally", then the lists.
// `format_cache`: the family's pnames the send SPU's format cache answers (listed apart).
template <class Pname>
void table_coverage(const char* group, const Pname* table, size_t count, const char* title,
                    std::span<const uint32_t> format_cache = {}) {
  FamilyCoverage c = group_coverage({group}, [&](uint64_t value) { return in_table(table, count, value); });
  std::printf("\n%s: %zu of %zu pnames of gl.xml group %s answered locally\n", title, c.covered.size(),
              c.covered.size() + c.missing.size(), group);
  if (!format_cache.empty()) print_format_cache_pnames(c.missing, format_cache);
  print_lists(c, nullptr);
}

// glGetMap{f,d,i}v / glGetnMap*v (evaluator_maps.cpp): the queries and targets a fresh
// tracker answers without an error, against gl.xml's GetMapQuery and MapTarget groups.
void evaluator_map_coverage() {
  const state::Context fresh;
  const auto answers = [&](GLenum target, GLenum query) {
    GLdouble out[4 * state::kMaxEvalOrder * state::kMaxEvalOrder] = {};
    const bool answered = fresh.get_mapdv(target, query, out);
    return fresh.get_error() == GL_NO_ERROR && answered;
  };
  FamilyCoverage queries = group_coverage({"GetMapQuery"}, [&](uint64_t v) { return answers(GL_MAP1_VERTEX_3, GLenum(v)); });
  FamilyCoverage targets = group_coverage({"MapTarget"}, [&](uint64_t v) { return answers(GLenum(v), GL_ORDER); });
  std::printf("\nglGetMap{f,d,i}v/glGetnMap{f,d,i}v (evaluator maps, per target): %zu of %zu queries of gl.xml group "
              "GetMapQuery, %zu of %zu targets of group MapTarget answered locally\n",
              queries.covered.size(), queries.covered.size() + queries.missing.size(), targets.covered.size(),
              targets.covered.size() + targets.missing.size());
  print_lists(queries, nullptr);
  std::printf("  targets:\n");
  print_lists(targets, nullptr);
}

// glGetBufferParameter*/glGetNamedBufferParameter*: the pnames answered per buffer
// object against gl.xml's BufferPNameARB group.
void buffer_parameter_coverage() {
  table_coverage("BufferPNameARB", state::kBufferParameterPnames, state::kBufferParameterPnameCount,
                 "buffer parameters (glGetBufferParameter{iv,i64v}, glGetNamedBufferParameter{iv,i64v}; "
                 "those through AMD_pinned_memory's target are forwarded)");
}

// Vertex array objects: the attribute pnames of glGetVertexAttrib*/glGetVertexArrayIndexediv
// and the binding pnames of glGet*i_v/glGetVertexArrayIndexed{,64}iv, against gl.xml's
// VertexAttribEnum/VertexArrayPName groups.
void vertex_array_coverage() {
  const FamilyCoverage c =
      group_coverage({"VertexAttribEnum", "VertexArrayPName", "VertexAttribPropertyARB"}, [](uint64_t value) {
        return value == GL_ELEMENT_ARRAY_BUFFER_BINDING || value == GL_CURRENT_VERTEX_ATTRIB ||
               in_table(state::kVertexAttribArrayPnames, state::kVertexAttribArrayPnameCount, value) ||
               in_table(state::kVertexBindingPnames, state::kVertexBindingPnameCount, value);
      });
  std::printf("\nvertex array objects (glGetVertexAttrib*v, glGetVertexAttribPointerv, glGetVertexArray*iv, "
              "glGet*i_v of the bindings; GL_CURRENT_VERTEX_ATTRIB through glGetVertexAttrib{f,i,d}v only): %zu of "
              "%zu pnames of gl.xml groups VertexAttribEnum/VertexAttribPropertyARB/VertexArrayPName answered "
              "locally\n",
              c.covered.size(), c.covered.size() + c.missing.size());
  print_lists(c, nullptr);
}

// glGetPointerv: the legacy arrays' pointers and the selection and feedback buffers
// (legacy_arrays.cpp), against gl.xml's GetPointervPName group.
void pointer_coverage() {
  FamilyCoverage c = group_coverage({"GetPointervPName"}, [](uint64_t value) {
    return in_table(state::kLegacyPointerPnames, state::kLegacyPointerPnameCount, value);
  });
  add_unlisted(c, state::kLegacyPointerPnames, state::kLegacyPointerPnameCount, "GetPointervPName");
  std::printf("\nclient pointers (glGetPointerv of the bound VAO's legacy arrays and the selection and feedback "
              "buffers; the debug callback's are the packer's): %zu of %zu pnames of gl.xml group GetPointervPName "
              "answered locally, %zu more\n",
              c.covered.size(), c.covered.size() + c.missing.size(), c.extra.size());
  print_lists(c, "GetPointervPName");
}

// glGet{,Named}FramebufferParameteriv: the default parameters answered per framebuffer
// object, against gl.xml's GetFramebufferParameter group (and glIsFramebuffer,
// glIsRenderbuffer).
void framebuffer_parameter_coverage() {
  FamilyCoverage c = group_coverage({"GetFramebufferParameter"}, [](uint64_t value) {
    return in_table(state::kFramebufferParameterPnames, state::kFramebufferParameterPnameCount, value);
  });
  add_unlisted(c, state::kFramebufferParameterPnames, state::kFramebufferParameterPnameCount,
               "GetFramebufferParameter");
  std::printf("\nframebuffer objects (glGet{,Named}FramebufferParameteriv; glIsFramebuffer, glIsRenderbuffer; "
              "draw/read buffers through glGet; attachments: below): %zu of %zu pnames of gl.xml group "
              "GetFramebufferParameter answered locally, %zu more\n",
              c.covered.size(), c.covered.size() + c.missing.size(), c.extra.size());
  print_lists(c, "GetFramebufferParameter");
}

// glGet{,Named}FramebufferAttachmentParameteriv: the object pnames answered per attachment
// of a framebuffer object, against gl.xml's FramebufferAttachmentParameterName group.
void framebuffer_attachment_coverage() {
  table_coverage("FramebufferAttachmentParameterName", state::kFramebufferAttachmentPnames,
                 state::kFramebufferAttachmentObjectPnameCount,
                 "framebuffer attachments (glGet{,Named}FramebufferAttachmentParameteriv of a framebuffer object; "
                 "the format pnames of an attached image the tracker follows from the send SPU's format cache, "
                 "per image format key and attachment class; the default framebuffer's attachments, other images "
                 "and objects bound to no target forwarded, the errors answered; glCheck{,Named}FramebufferStatus "
                 "forwarded)",
                 wire::kAttachmentFormatPnames);
}

// glGet{,Named}RenderbufferParameteriv: renderbuffer storage (a followed format, no
// multisampling) against gl.xml's RenderbufferParameterName group.
void renderbuffer_parameter_coverage() {
  table_coverage("RenderbufferParameterName", state::kRenderbufferParameterPnames,
                 state::kRenderbufferParameterPnameCount,
                 "renderbuffer storage (glGet{,Named}RenderbufferParameteriv; the *_SIZE pnames of a followed format "
                 "from the send SPU's format cache, multisample storage and other formats are forwarded)",
                 wire::kRenderbufferFormatPnames);
}

// glGetProgramiv: the pnames of glsGetProgramInterface's reply, answered by the send SPU's
// program cache (spu/send/program_cache.cpp), against gl.xml's ProgramPropertyARB group.
void program_parameter_coverage() {
  auto in = [](const auto& table, uint64_t value) {
    return std::find(std::begin(table), std::end(table), value) != std::end(table);
  };
  const FamilyCoverage c = group_coverage({"ProgramPropertyARB"}, [&](uint64_t value) {
    return in(wire::kProgramStatusPnames, value) || in(wire::kLinkedProgramPnames, value) ||
           in(wire::kUniformBlockPnames, value) || in(wire::kSeparablePnames, value) ||
           in(wire::kFeedbackPnames, value) || in(wire::kBinaryHintPnames, value) ||
           in(wire::kAtomicProgramPnames, value) || in(wire::kBinaryLengthPnames, value) ||
           wire::stage_of_program_pname(uint32_t(value)) != 0;
  });
  std::printf("\nprograms (glGetProgramiv; not the tracker: the send SPU's program cache, one round trip per "
              "program linked and queried, which also answers glGetProgramInfoLog, glGetActive{Attrib,Uniform}, "
              "glGet{Attrib,Uniform}Location, glGetUniformBlockIndex, glGetActiveUniformBlockName, "
              "glGetAttachedShaders, glGetUniformIndices, glGetActiveUniformName, glGetFragData{Location,Index}, "
              "glGetTransformFeedbackVarying and the ARB_program_interface_query family; an unlinked program's "
              "status, log and attached shaders only; the geometry, tessellation and compute pnames of the stages "
              "the last link linked (followed from this context's calls; a stage the program lacks is GL's "
              "error)): %zu of %zu pnames of gl.xml group ProgramPropertyARB answered locally\n",
              c.covered.size(), c.covered.size() + c.missing.size());
  print_lists(c, nullptr);
  // glGetActiveUniformBlockiv: the scalar pnames of the reply and the index lists.
  const FamilyCoverage blocks = group_coverage({"UniformBlockPName"}, [&](uint64_t value) {
    return value == GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES || in(wire::kBlockPnames, value) ||
           in(wire::kGeometryBlockPnames, value) || in(wire::kTessellationBlockPnames, value) ||
           in(wire::kComputeBlockPnames, value);
  });
  std::printf("\nuniform blocks (glGetActiveUniformBlockiv, from the same cache; GL_UNIFORM_BLOCK_BINDING followed "
              "through glUniformBlockBinding): %zu of %zu pnames of gl.xml group UniformBlockPName answered locally\n",
              blocks.covered.size(), blocks.covered.size() + blocks.missing.size());
  print_lists(blocks, nullptr);
  // ARB_shader_subroutine (spu/send/subroutine_queries.cpp): every pname of both groups.
  const FamilyCoverage stages = group_coverage({"ProgramStagePName"}, [](uint64_t) { return true; });
  std::printf("\nsubroutines (glGetProgramStageiv, from the same cache, with glGetSubroutineIndex, "
              "glGetSubroutineUniformLocation, glGetActiveSubroutine{,Uniform}Name and, followed from glUseProgram "
              "and glUniformSubroutinesuiv, glGetUniformSubroutineuiv; explicit subroutine indices, gaps between "
              "explicit locations and program pipelines are GL's): %zu of %zu pnames of gl.xml group "
              "ProgramStagePName answered locally\n",
              stages.covered.size(), stages.covered.size() + stages.missing.size());
  print_lists(stages, nullptr);
  const FamilyCoverage subroutine_uniforms = group_coverage({"SubroutineParameterName"}, [](uint64_t value) {
    return value == GL_NUM_COMPATIBLE_SUBROUTINES || value == GL_COMPATIBLE_SUBROUTINES ||
           value == GL_UNIFORM_SIZE || value == GL_UNIFORM_NAME_LENGTH;
  });
  std::printf("\nsubroutine uniforms (glGetActiveSubroutineUniformiv, from the same cache): %zu of %zu pnames of "
              "gl.xml group SubroutineParameterName answered locally\n",
              subroutine_uniforms.covered.size(), subroutine_uniforms.covered.size() + subroutine_uniforms.missing.size());
  print_lists(subroutine_uniforms, nullptr);
}

}  // namespace

// Whether a fresh tracker answers `pname` through glGetDoublev (a refusal with its error
// is an answer too): the pnames answered from state outside the field tables
// (GL_LIST_INDEX, GL_LIST_MODE...) are listed because the tracker answers them, not
// because a table here names them.
bool fresh_tracker_answers(const state::Context& fresh, GLenum pname) {
  double values[64];
  const bool answered = fresh.get_doublev(pname, values);
  fresh.get_error();
  return answered;
}

int state_coverage(bool summary_only) {
  const state::Context fresh;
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
    answered = answered ||  // the bound VAO's bindings (glGet*i_v)
               in_table(state::kVertexBindingPnames, state::kVertexBindingPnameCount, e.value);
    answered = answered ||  // the bound framebuffers' draw and read buffers (framebuffer_buffers.cpp)
               in_table(state::kFramebufferBufferPnames, state::kFramebufferBufferPnameCount, e.value);
    answered = answered ||  // render mode, name stack, pixel map sizes, attribute stack depths (legacy_state.h)
               in_table(state::kLegacyPnames, state::kLegacyPnameCount, e.value);
    answered = answered || fresh_tracker_answers(fresh, GLenum(e.value));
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
  // The limits a server probes and sends in its handshake: the send SPU answers those
  // from the handshake (spu/send/local_state.cpp), other SPUs ask the real GL.
  std::vector<const GlsEnumInfo*> constants, forwarded;
  for (const GlsEnumInfo* e : missing) {
    bool probed = false;
    for (size_t i = 0; i < server::kConstantPnameCount; ++i) probed = probed || server::kConstantPnames[i].pname == e->value;
    (probed ? constants : forwarded).push_back(e);
  }
  std::printf("\nnot covered, server constants (%zu): the send SPU answers them from the server's handshake, "
              "other SPUs ask the real GL\n",
              constants.size());
  for (const GlsEnumInfo* e : constants) std::printf("  %s\n", e->name);
  // The default framebuffer's visual: the send SPU's format cache (spu/send/format_cache.cpp).
  std::vector<const GlsEnumInfo*> format_cache;
  std::erase_if(forwarded, [&](const GlsEnumInfo* e) {
    const bool cached = std::find(std::begin(wire::kDefaultFramebufferPnames), std::end(wire::kDefaultFramebufferPnames),
                                  e->value) != std::end(wire::kDefaultFramebufferPnames);
    if (cached) format_cache.push_back(e);
    return cached;
  });
  std::printf("\nnot covered, answered by the send SPU's format cache (%zu): the default framebuffer's, one round "
              "trip per drawable at the first query after a make-current; forwarded while a framebuffer object is bound "
              "for drawing\n",
              format_cache.size());
  for (const GlsEnumInfo* e : format_cache) std::printf("  %s\n", e->name);
  std::printf("\nnot covered (%zu): forwarded to the real GL\n", forwarded.size());
  for (const GlsEnumInfo* e : forwarded) std::printf("  %s\n", e->name);
  texture_parameter_coverage();
  texture_level_coverage();
  vertex_array_coverage();
  pointer_coverage();
  framebuffer_parameter_coverage();
  framebuffer_attachment_coverage();
  renderbuffer_parameter_coverage();
  buffer_parameter_coverage();
  program_parameter_coverage();
  evaluator_map_coverage();
  return kExitOk;
}

}  // namespace gls::launcher
