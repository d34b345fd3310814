// Entries that only track client state and pass the call on: contexts, buffer and
// vertex-array bindings, client-state enables, the client attribute stack, glBegin/glEnd.
#include <algorithm>

#include "entries.h"

namespace gls::client_memory {

namespace {

void GLAPIENTRY ContextCreate(GLuint context, GLuint share, const GLint* attribs) {
  context_created(context, share);
  packed.glsContextCreate(context, share, attribs);
}

void GLAPIENTRY MakeCurrent(GLuint draw, GLuint read, GLuint context) {
  make_current(context);
  packed.glsMakeCurrent(draw, read, context);
}

void GLAPIENTRY ContextDestroy(GLuint context) {
  packed.glsContextDestroy(context);
  context_destroyed(context);
}

void track_bind(GLenum target, GLuint buffer) {
  ContextState& s = current_state();
  if (target == GL_ELEMENT_ARRAY_BUFFER) s.current_vao->element_buffer = buffer;
  else s.buffer_bindings[target] = buffer;
}

void GLAPIENTRY BindBuffer(GLenum target, GLuint buffer) {
  track_bind(target, buffer);
  packed.glBindBuffer(target, buffer);
}

void GLAPIENTRY BindBufferARB(GLenum target, GLuint buffer) {
  track_bind(target, buffer);
  packed.glBindBufferARB(target, buffer);
}

void GLAPIENTRY BindBufferBase(GLenum target, GLuint index, GLuint buffer) {
  current_state().buffer_bindings[target] = buffer;  // the generic binding changes too
  packed.glBindBufferBase(target, index, buffer);
}

void GLAPIENTRY BindBufferRange(GLenum target, GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size) {
  current_state().buffer_bindings[target] = buffer;
  packed.glBindBufferRange(target, index, buffer, offset, size);
}

void GLAPIENTRY DeleteBuffers(GLsizei n, const GLuint* names) {
  ContextState& s = current_state();
  for (GLsizei i = 0; names && i < n; ++i) {
    GLuint b = names[i];
    if (b == 0) continue;
    // GL unbinds a deleted buffer from the current context's bindings.
    for (auto& [target, bound] : s.buffer_bindings)
      if (bound == b) bound = 0;
    if (s.current_vao->element_buffer == b) s.current_vao->element_buffer = 0;
    for (auto& a : s.current_vao->arrays)
      if (a.buffer == b) a.buffer = 0, a.pointer = nullptr;
    std::lock_guard lock(s.share->mutex);
    s.share->buffers.erase(b);
  }
  packed.glDeleteBuffers(n, names);
}

void GLAPIENTRY BindTexture(GLenum target, GLuint texture) {
  if (texture != 0) {
    ContextState& s = current_state();
    std::lock_guard lock(s.share->mutex);
    s.share->texture_targets.try_emplace(texture, target);  // a second target is GL's error
  }
  packed.glBindTexture(target, texture);
}

void GLAPIENTRY CreateTextures(GLenum target, GLsizei n, GLuint* textures) {
  packed.glCreateTextures(target, n, textures);
  ContextState& s = current_state();
  std::lock_guard lock(s.share->mutex);
  for (GLsizei i = 0; textures && i < n; ++i) s.share->texture_targets[textures[i]] = target;
}

void GLAPIENTRY DeleteTextures(GLsizei n, const GLuint* textures) {
  ContextState& s = current_state();
  {
    std::lock_guard lock(s.share->mutex);
    for (GLsizei i = 0; textures && i < n; ++i) s.share->texture_targets.erase(textures[i]);
  }
  packed.glDeleteTextures(n, textures);
}

void GLAPIENTRY BindVertexArray(GLuint name) {
  current_state().bind_vertex_array(name);
  packed.glBindVertexArray(name);
}

void GLAPIENTRY DeleteVertexArrays(GLsizei n, const GLuint* names) {
  ContextState& s = current_state();
  for (GLsizei i = 0; names && i < n; ++i) {
    if (names[i] == 0) continue;
    if (s.vao == names[i]) s.bind_vertex_array(0);
    s.vaos.erase(names[i]);
  }
  packed.glDeleteVertexArrays(n, names);
}

ArrayPointer* fixed_array(ContextState& s, GLenum array) {
  auto& a = s.current_vao->arrays;
  switch (array) {
    case GL_VERTEX_ARRAY: return &a[kVertex];
    case GL_NORMAL_ARRAY: return &a[kNormal];
    case GL_COLOR_ARRAY: return &a[kColor];
    case GL_SECONDARY_COLOR_ARRAY: return &a[kSecondaryColor];
    case GL_FOG_COORD_ARRAY: return &a[kFogCoord];
    case GL_INDEX_ARRAY: return &a[kIndex];
    case GL_EDGE_FLAG_ARRAY: return &a[kEdgeFlag];
    case GL_TEXTURE_COORD_ARRAY: {
      unsigned unit = s.client_active_texture - GL_TEXTURE0;
      return unit < kTextureUnits ? &a[kTexCoord0 + unit] : nullptr;
    }
    default: return nullptr;
  }
}

void GLAPIENTRY EnableClientState(GLenum array) {
  if (ArrayPointer* a = fixed_array(current_state(), array)) a->enabled = true;
  packed.glEnableClientState(array);
}

void GLAPIENTRY DisableClientState(GLenum array) {
  if (ArrayPointer* a = fixed_array(current_state(), array)) a->enabled = false;
  packed.glDisableClientState(array);
}

void GLAPIENTRY ClientActiveTexture(GLenum texture) {
  current_state().client_active_texture = texture;
  packed.glClientActiveTexture(texture);
}

void GLAPIENTRY ClientActiveTextureARB(GLenum texture) {
  current_state().client_active_texture = texture;
  packed.glClientActiveTextureARB(texture);
}

void set_generic_enabled(GLuint index, bool enabled) {
  if (index < kGenericAttribs) current_state().current_vao->arrays[kGeneric0 + index].enabled = enabled;
}

void GLAPIENTRY EnableVertexAttribArray(GLuint index) {
  set_generic_enabled(index, true);
  packed.glEnableVertexAttribArray(index);
}

void GLAPIENTRY DisableVertexAttribArray(GLuint index) {
  set_generic_enabled(index, false);
  packed.glDisableVertexAttribArray(index);
}

void GLAPIENTRY EnableVertexAttribArrayARB(GLuint index) {
  set_generic_enabled(index, true);
  packed.glEnableVertexAttribArrayARB(index);
}

void GLAPIENTRY DisableVertexAttribArrayARB(GLuint index) {
  set_generic_enabled(index, false);
  packed.glDisableVertexAttribArrayARB(index);
}

void GLAPIENTRY VertexAttribDivisor(GLuint index, GLuint divisor) {
  if (index < kGenericAttribs) current_state().current_vao->arrays[kGeneric0 + index].divisor = divisor;
  packed.glVertexAttribDivisor(index, divisor);
}

void GLAPIENTRY VertexAttribDivisorARB(GLuint index, GLuint divisor) {
  if (index < kGenericAttribs) current_state().current_vao->arrays[kGeneric0 + index].divisor = divisor;
  packed.glVertexAttribDivisorARB(index, divisor);
}

void track_cap(GLenum cap, bool on) {
  if (cap == GL_PRIMITIVE_RESTART) current_state().primitive_restart = on;
  if (cap == GL_PRIMITIVE_RESTART_FIXED_INDEX) current_state().primitive_restart_fixed = on;
}

void GLAPIENTRY Enable(GLenum cap) {
  track_cap(cap, true);
  packed.glEnable(cap);
}

void GLAPIENTRY Disable(GLenum cap) {
  track_cap(cap, false);
  packed.glDisable(cap);
}

void GLAPIENTRY PrimitiveRestartIndex(GLuint index) {
  current_state().restart_index = index;
  packed.glPrimitiveRestartIndex(index);
}

void GLAPIENTRY Begin(GLenum mode) {
  ++current_state().begin_depth;
  packed.glBegin(mode);
}

void GLAPIENTRY End() {
  ContextState& s = current_state();
  s.begin_depth = std::max(0, s.begin_depth - 1);
  packed.glEnd();
}

// The server keeps its own client attribute stack (the records travel); the client's
// mirrors it, including what the server's pixel store held.
void GLAPIENTRY PushClientAttrib(GLbitfield mask) {
  ContextState& s = current_state();
  ClientAttribs saved;
  saved.mask = mask;
  saved.pack = s.pack, saved.unpack = s.unpack;
  saved.server_pack = s.server_pack, saved.server_unpack = s.server_unpack;
  saved.vao_state = *s.current_vao;
  saved.vao = s.vao;
  saved.client_active_texture = s.client_active_texture;
  saved.array_buffer = s.binding(GL_ARRAY_BUFFER);
  // GL_MAX_CLIENT_ATTRIB_STACK_DEPTH is 16 in Mesa (and the minimum GL allows): beyond
  // it the server raises GL_STACK_OVERFLOW and pushes nothing, and so does the client.
  if (s.attrib_stack.size() < 16) s.attrib_stack.push_back(std::move(saved));
  packed.glPushClientAttrib(mask);
}

void GLAPIENTRY PopClientAttrib() {
  ContextState& s = current_state();
  if (!s.attrib_stack.empty()) {
    ClientAttribs& saved = s.attrib_stack.back();
    if (saved.mask & GL_CLIENT_PIXEL_STORE_BIT) {
      s.pack = saved.pack, s.unpack = saved.unpack;
      s.server_pack = saved.server_pack, s.server_unpack = saved.server_unpack;
    }
    if (saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
      s.bind_vertex_array(saved.vao);
      *s.current_vao = saved.vao_state;  // Mesa restores the element buffer with the arrays
      s.client_active_texture = saved.client_active_texture;
      s.buffer_bindings[GL_ARRAY_BUFFER] = saved.array_buffer;
    }
    s.attrib_stack.pop_back();
  }
  packed.glPopClientAttrib();
}

}  // namespace

void enable_client_state(GLenum array, bool enable) {
  if (enable) EnableClientState(array);
  else DisableClientState(array);
}

GLenum texture_target(GLuint texture) {
  ContextState& s = current_state();
  std::lock_guard lock(s.share->mutex);
  auto it = s.share->texture_targets.find(texture);
  return it == s.share->texture_targets.end() ? 0 : it->second;
}

void fill_state_entries(GlsDispatch* d) {
  d->glsContextCreate = ContextCreate;
  d->glsMakeCurrent = MakeCurrent;
  d->glsContextDestroy = ContextDestroy;
  d->glBindBuffer = BindBuffer;
  d->glBindTexture = BindTexture;
  d->glBindTextureEXT = BindTexture;
  d->glCreateTextures = CreateTextures;
  d->glDeleteTextures = DeleteTextures;
  d->glDeleteTexturesEXT = DeleteTextures;
  d->glBindBufferARB = BindBufferARB;
  d->glBindBufferBase = BindBufferBase;
  d->glBindBufferRange = BindBufferRange;
  d->glDeleteBuffers = DeleteBuffers;
  d->glBindVertexArray = BindVertexArray;
  d->glDeleteVertexArrays = DeleteVertexArrays;
  d->glEnableClientState = EnableClientState;
  d->glDisableClientState = DisableClientState;
  d->glClientActiveTexture = ClientActiveTexture;
  d->glClientActiveTextureARB = ClientActiveTextureARB;
  d->glEnableVertexAttribArray = EnableVertexAttribArray;
  d->glDisableVertexAttribArray = DisableVertexAttribArray;
  d->glEnableVertexAttribArrayARB = EnableVertexAttribArrayARB;
  d->glDisableVertexAttribArrayARB = DisableVertexAttribArrayARB;
  d->glVertexAttribDivisor = VertexAttribDivisor;
  d->glVertexAttribDivisorARB = VertexAttribDivisorARB;
  d->glEnable = Enable;
  d->glDisable = Disable;
  d->glPrimitiveRestartIndex = PrimitiveRestartIndex;
  d->glBegin = Begin;
  d->glEnd = End;
  d->glPushClientAttrib = PushClientAttrib;
  d->glPopClientAttrib = PopClientAttrib;
}

}  // namespace gls::client_memory
