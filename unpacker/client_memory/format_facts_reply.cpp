#include "format_facts_reply.h"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstring>
#include <vector>

namespace gls::client_memory {
namespace {

// A desktop GL of at least 3.0 (GL_TEXTURE_*_TYPE, GL_TEXTURE_STENCIL_SIZE) that is no
// core profile (the luminance, intensity, accumulation and index pnames).
bool has_every_pname(const GlsDispatch& gl) {
  const char* v = reinterpret_cast<const char*>(gl.glGetString(GL_VERSION));
  if (!v || std::strncmp(v, "OpenGL ES", 9) == 0) return false;
  int major = 0, minor = 0;
  if (std::sscanf(v, "%d.%d", &major, &minor) != 2 || major < 3) return false;
  if (major == 3 && minor < 2) return true;  // (no profiles before 3.2)
  GLint mask = 0;
  gl.glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_CORE_PROFILE_BIT) == 0;
}

}  // namespace

wire::FormatFacts read_format_facts(const GlsDispatch& gl, GLenum kind, GLenum target, GLuint texture,
                                    GLuint renderbuffer, GLint level) {
  wire::FormatFacts facts;
  facts.kind = kind;
  if (!has_every_pname(gl)) return facts;
  // (An attachment of another target is no query the client's tracker validated.)
  if (kind == wire::kAttachmentFactsKind && target != GL_DRAW_FRAMEBUFFER && target != GL_READ_FRAMEBUFFER) return facts;
  for (uint32_t pname : wire::format_fact_pnames(kind)) {
    GLint v = 0;
    if (kind == GL_TEXTURE && texture) gl.glGetTextureLevelParameteriv(texture, level, pname, &v);
    else if (kind == GL_TEXTURE) gl.glGetTexLevelParameteriv(target, level, pname, &v);
    else if (kind == GL_RENDERBUFFER && renderbuffer) gl.glGetNamedRenderbufferParameteriv(renderbuffer, pname, &v);
    else if (kind == GL_RENDERBUFFER) gl.glGetRenderbufferParameteriv(GL_RENDERBUFFER, pname, &v);
    else if (kind == wire::kAttachmentFactsKind) gl.glGetFramebufferAttachmentParameteriv(target, GLenum(level), pname, &v);
    else gl.glGetIntegerv(pname, &v);
    facts.values.emplace_back(pname, v);
  }
  return facts;
}

void answer_format_facts(const GlsDispatch& gl, GLenum kind, GLenum target, GLuint texture, GLuint renderbuffer,
                         GLint level, GLsizei buf_size, GLsizei* written, void* data) {
  if (!written) return;
  // An unknown kind: an empty reply of that kind (the client refuses it).
  const std::vector<uint8_t> bytes = wire::encode_format_facts(
      wire::format_fact_pnames(kind).empty() ? wire::FormatFacts{kind, {}}
                                             : read_format_facts(gl, kind, target, texture, renderbuffer, level));
  *written = GLsizei(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  if (data && buf_size >= 0 && bytes.size() <= size_t(buf_size)) std::memcpy(data, bytes.data(), bytes.size());
}

}  // namespace gls::client_memory
