// Queries the generated entries cannot pack alone (docs/wire-protocol.md §5c):
//   - glGetQueryObject*v: with a QUERY_BUFFER bound, params is an offset into it: the
//     call travels as glsGetQueryObjectOffset (no reply); otherwise the generated query.
//   - glGetUniform*v / glGetnUniform*v: how many values GL writes depends on the
//     uniform's type, which only the server knows: glsGetUniform answers the bytes it
//     wrote (at most 128, a dmat4) with the values; the client copies those bytes,
//     never more than the application's bufSize.
//   - glGetNamedBufferPointerv: the client's map shadow (the server's buffer is never
//     mapped), like glGetBufferPointerv in client_queries.cpp.
//   - glObjectPtrLabel / glGetObjectPtrLabel: the pointer is a sync, i.e. the client's
//     sync id: glsObjectPtrLabel / glsGetObjectPtrLabel carry it as a GLsync.
//   - glDebugMessageCallback: the callback and its user pointer stay on the client,
//     which answers glGetPointerv(GL_DEBUG_CALLBACK_*) from them; the server keeps its
//     messages in its log (glGetDebugMessageLog reads them), see §5c.
#include <algorithm>
#include <cstring>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using gls::wire::PackContext;

ContextState& st() { return current_state(); }

bool query_buffer_bound() { return st().binding(GL_QUERY_BUFFER) != 0; }

uint64_t offset_of(const void* p) { return uint64_t(reinterpret_cast<uintptr_t>(p)); }

void GLAPIENTRY GetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  if (query_buffer_bound()) return packed.glsGetQueryObjectOffset(gls::wire::OP_glGetQueryObjectiv, id, pname, offset_of(params));
  packed.glGetQueryObjectiv(id, pname, params);
}
void GLAPIENTRY GetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  if (query_buffer_bound()) return packed.glsGetQueryObjectOffset(gls::wire::OP_glGetQueryObjectuiv, id, pname, offset_of(params));
  packed.glGetQueryObjectuiv(id, pname, params);
}
void GLAPIENTRY GetQueryObjecti64v(GLuint id, GLenum pname, GLint64* params) {
  if (query_buffer_bound()) return packed.glsGetQueryObjectOffset(gls::wire::OP_glGetQueryObjecti64v, id, pname, offset_of(params));
  packed.glGetQueryObjecti64v(id, pname, params);
}
void GLAPIENTRY GetQueryObjectui64v(GLuint id, GLenum pname, GLuint64* params) {
  if (query_buffer_bound()) return packed.glsGetQueryObjectOffset(gls::wire::OP_glGetQueryObjectui64v, id, pname, offset_of(params));
  packed.glGetQueryObjectui64v(id, pname, params);
}
// The ARB/EXT aliases are the same functions; the server makes the core call.
void GLAPIENTRY GetQueryObjectivARB(GLuint id, GLenum pname, GLint* params) { GetQueryObjectiv(id, pname, params); }
void GLAPIENTRY GetQueryObjectuivARB(GLuint id, GLenum pname, GLuint* params) { GetQueryObjectuiv(id, pname, params); }
void GLAPIENTRY GetQueryObjecti64vEXT(GLuint id, GLenum pname, GLint64* params) { GetQueryObjecti64v(id, pname, params); }
void GLAPIENTRY GetQueryObjectui64vEXT(GLuint id, GLenum pname, GLuint64* params) {
  GetQueryObjectui64v(id, pname, params);
}

constexpr GLsizei kLargestUniform = 128;  // dmat4: 16 doubles

// buf_size: the robust calls' bufSize (the server passes it on, so GL raises the errors
// it would natively); -1 for the calls without one (the server ignores it for them).
void get_uniform(uint32_t opcode, GlsFunctionId fn, GLuint program, GLint location, GLsizei buf_size, bool robust,
                 void* params) {
  PackContext& ctx = gls::wire::current_pack_context();
  if (!ctx.round_trip || !gls_wire_function_info[GLS_FN_glsGetUniform].packable) {
    // Records are executed as they are packed (loopback without replies): ask GL here.
    cannot_pack(fn);
    switch (opcode) {
      case gls::wire::OP_glGetUniformfv: return ctx.fallback->glGetUniformfv(program, location, static_cast<GLfloat*>(params));
      case gls::wire::OP_glGetUniformiv: return ctx.fallback->glGetUniformiv(program, location, static_cast<GLint*>(params));
      case gls::wire::OP_glGetUniformuiv: return ctx.fallback->glGetUniformuiv(program, location, static_cast<GLuint*>(params));
      case gls::wire::OP_glGetUniformdv: return ctx.fallback->glGetUniformdv(program, location, static_cast<GLdouble*>(params));
      case gls::wire::OP_glGetnUniformfv: return ctx.fallback->glGetnUniformfv(program, location, buf_size, static_cast<GLfloat*>(params));
      case gls::wire::OP_glGetnUniformiv: return ctx.fallback->glGetnUniformiv(program, location, buf_size, static_cast<GLint*>(params));
      case gls::wire::OP_glGetnUniformuiv: return ctx.fallback->glGetnUniformuiv(program, location, buf_size, static_cast<GLuint*>(params));
      case gls::wire::OP_glGetnUniformdv: return ctx.fallback->glGetnUniformdv(program, location, buf_size, static_cast<GLdouble*>(params));
      default: return;
    }
  }
  alignas(8) uint8_t answer[kLargestUniform] = {};
  GLsizei written = 0;
  packed.glsGetUniform(opcode, program, location, buf_size, &written, answer);
  // The server never answers more than 128 bytes nor (robust calls) more than bufSize;
  // clamp anyway: a broken server must not make us write past the application's buffer.
  GLsizei n = std::clamp<GLsizei>(written, 0, kLargestUniform);
  if (robust) n = std::min(n, std::max<GLsizei>(buf_size, 0));
  if (params && n > 0) std::memcpy(params, answer, size_t(n));
}

void GLAPIENTRY GetUniformfv(GLuint program, GLint location, GLfloat* params) {
  get_uniform(gls::wire::OP_glGetUniformfv, GLS_FN_glGetUniformfv, program, location, -1, false, params);
}
void GLAPIENTRY GetUniformiv(GLuint program, GLint location, GLint* params) {
  get_uniform(gls::wire::OP_glGetUniformiv, GLS_FN_glGetUniformiv, program, location, -1, false, params);
}
void GLAPIENTRY GetUniformuiv(GLuint program, GLint location, GLuint* params) {
  get_uniform(gls::wire::OP_glGetUniformuiv, GLS_FN_glGetUniformuiv, program, location, -1, false, params);
}
void GLAPIENTRY GetUniformdv(GLuint program, GLint location, GLdouble* params) {
  get_uniform(gls::wire::OP_glGetUniformdv, GLS_FN_glGetUniformdv, program, location, -1, false, params);
}
void GLAPIENTRY GetnUniformfv(GLuint program, GLint location, GLsizei b, GLfloat* params) {
  get_uniform(gls::wire::OP_glGetnUniformfv, GLS_FN_glGetnUniformfv, program, location, b, true, params);
}
void GLAPIENTRY GetnUniformiv(GLuint program, GLint location, GLsizei b, GLint* params) {
  get_uniform(gls::wire::OP_glGetnUniformiv, GLS_FN_glGetnUniformiv, program, location, b, true, params);
}
void GLAPIENTRY GetnUniformuiv(GLuint program, GLint location, GLsizei b, GLuint* params) {
  get_uniform(gls::wire::OP_glGetnUniformuiv, GLS_FN_glGetnUniformuiv, program, location, b, true, params);
}
void GLAPIENTRY GetnUniformdv(GLuint program, GLint location, GLsizei b, GLdouble* params) {
  get_uniform(gls::wire::OP_glGetnUniformdv, GLS_FN_glGetnUniformdv, program, location, b, true, params);
}

const Mapping* mapping_of(GLuint buffer) {
  ContextState& s = st();
  std::lock_guard lock(s.share->mutex);
  auto it = s.share->buffers.find(buffer);
  return it == s.share->buffers.end() ? nullptr : it->second.mapping.get();
}

void GLAPIENTRY GetNamedBufferPointerv(GLuint buffer, GLenum pname, void** out) {
  if (pname != GL_BUFFER_MAP_POINTER || !out)
    return cannot_pack(GLS_FN_glGetNamedBufferPointerv).fallback->glGetNamedBufferPointerv(buffer, pname, out);
  const Mapping* m = mapping_of(buffer);
  *out = m ? m->shadow.get() : nullptr;
}
void GLAPIENTRY GetNamedBufferPointervEXT(GLuint buffer, GLenum pname, void** out) {
  GetNamedBufferPointerv(buffer, pname, out);
}

// Per process, like the application sees a context's callback from its own thread;
// contexts rarely differ, and GL_DEBUG_CALLBACK_* answers are what the app last set.
struct DebugCallback {
  std::mutex mutex;
  GLDEBUGPROC callback = nullptr;
  const void* user = nullptr;
};
DebugCallback& debug_callback() {
  static DebugCallback d;
  return d;
}

void GLAPIENTRY DebugMessageCallback(GLDEBUGPROC callback, const void* user) {
  DebugCallback& d = debug_callback();
  std::lock_guard lock(d.mutex);
  d.callback = callback;
  d.user = user;
}

GlsDispatch queries_before;  // client_queries.cpp's glGetPointerv

void GLAPIENTRY GetPointerv(GLenum pname, void** out) {
  if (out && (pname == GL_DEBUG_CALLBACK_FUNCTION || pname == GL_DEBUG_CALLBACK_USER_PARAM)) {
    DebugCallback& d = debug_callback();
    std::lock_guard lock(d.mutex);
    *out = pname == GL_DEBUG_CALLBACK_FUNCTION ? reinterpret_cast<void*>(d.callback) : const_cast<void*>(d.user);
    return;
  }
  queries_before.glGetPointerv(pname, out);
}

// The pointer of glObjectPtrLabel is a GLsync: the client's sync id (§5a).
void GLAPIENTRY ObjectPtrLabel(const void* ptr, GLsizei length, const GLchar* label) {
  packed.glsObjectPtrLabel(static_cast<GLsync>(const_cast<void*>(ptr)), length, label);
}
void GLAPIENTRY GetObjectPtrLabel(const void* ptr, GLsizei buf_size, GLsizei* length, GLchar* label) {
  PackContext& ctx = gls::wire::current_pack_context();
  if (!ctx.round_trip || !gls_wire_function_info[GLS_FN_glsGetObjectPtrLabel].packable)
    return cannot_pack(GLS_FN_glGetObjectPtrLabel).fallback->glGetObjectPtrLabel(ptr, buf_size, length, label);
  packed.glsGetObjectPtrLabel(static_cast<GLsync>(const_cast<void*>(ptr)), buf_size, length, label);
}

}  // namespace

void fill_get_entries(GlsDispatch* d) {
  d->glObjectPtrLabel = ObjectPtrLabel;
  d->glGetObjectPtrLabel = GetObjectPtrLabel;
  d->glGetQueryObjectiv = GetQueryObjectiv;
  d->glGetQueryObjectuiv = GetQueryObjectuiv;
  d->glGetQueryObjecti64v = GetQueryObjecti64v;
  d->glGetQueryObjectui64v = GetQueryObjectui64v;
  d->glGetQueryObjectivARB = GetQueryObjectivARB;
  d->glGetQueryObjectuivARB = GetQueryObjectuivARB;
  d->glGetQueryObjecti64vEXT = GetQueryObjecti64vEXT;
  d->glGetQueryObjectui64vEXT = GetQueryObjectui64vEXT;
  d->glGetUniformfv = GetUniformfv;
  d->glGetUniformiv = GetUniformiv;
  d->glGetUniformuiv = GetUniformuiv;
  d->glGetUniformdv = GetUniformdv;
  d->glGetnUniformfv = GetnUniformfv;
  d->glGetnUniformiv = GetnUniformiv;
  d->glGetnUniformuiv = GetnUniformuiv;
  d->glGetnUniformdv = GetnUniformdv;
  d->glGetnUniformfvARB = GetnUniformfv;
  d->glGetnUniformivARB = GetnUniformiv;
  d->glGetnUniformuivARB = GetnUniformuiv;
  d->glGetnUniformdvARB = GetnUniformdv;
  d->glGetNamedBufferPointerv = GetNamedBufferPointerv;
  d->glGetNamedBufferPointervEXT = GetNamedBufferPointervEXT;
  d->glDebugMessageCallback = DebugMessageCallback;
  d->glDebugMessageCallbackARB = DebugMessageCallback;
  // After fill_query_entries: debug-callback pnames here, the rest there.
  queries_before.glGetPointerv = d->glGetPointerv;
  d->glGetPointerv = GetPointerv;
}

}  // namespace gls::client_memory
