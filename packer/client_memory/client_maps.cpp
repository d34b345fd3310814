// Buffer maps: glMapBuffer* returns a client shadow of the mapped range. Read maps, and
// write maps that do not invalidate, fetch the range first (glGetBufferSubData: a round
// trip), so bytes the application does not write keep their contents. The dirty range
// travels as glBufferSubData / glNamedBufferSubData records: each flushed range with
// GL_MAP_FLUSH_EXPLICIT_BIT, else the whole mapped range on unmap. The server's buffer
// is never mapped. Buffer sizes come from glBufferData/glBufferStorage (or a query).
#include <cstring>

#include "entries.h"

namespace gls::client_memory {

namespace {

ContextState& st() { return current_state(); }

GLuint bound_buffer(ContextState& s, GLenum target) {
  return target == GL_ELEMENT_ARRAY_BUFFER ? s.current_vao->element_buffer : s.binding(target);
}

void remember_size(GLuint buffer, GLsizeiptr size) {
  if (buffer == 0) return;
  ContextState& s = st();
  std::lock_guard lock(s.share->mutex);
  s.share->buffers[buffer].size = size;
}

void GLAPIENTRY BufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  remember_size(bound_buffer(st(), target), size);
  packed.glBufferData(target, size, data, usage);
}
void GLAPIENTRY BufferDataARB(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  remember_size(bound_buffer(st(), target), size);
  packed.glBufferDataARB(target, size, data, usage);
}
void GLAPIENTRY NamedBufferData(GLuint buffer, GLsizeiptr size, const void* data, GLenum usage) {
  remember_size(buffer, size);
  packed.glNamedBufferData(buffer, size, data, usage);
}
void GLAPIENTRY BufferStorage(GLenum target, GLsizeiptr size, const void* data, GLbitfield flags) {
  remember_size(bound_buffer(st(), target), size);
  packed.glBufferStorage(target, size, data, flags);
}
void GLAPIENTRY NamedBufferStorage(GLuint buffer, GLsizeiptr size, const void* data, GLbitfield flags) {
  remember_size(buffer, size);
  packed.glNamedBufferStorage(buffer, size, data, flags);
}

int64_t buffer_size(GLenum target, GLuint buffer) {
  ContextState& s = st();
  {
    std::lock_guard lock(s.share->mutex);
    auto it = s.share->buffers.find(buffer);
    if (it != s.share->buffers.end() && it->second.size > 0) return it->second.size;
  }
  GLint64 size = 0;  // made elsewhere (a copy, another share group): ask the server
  if (target) packed.glGetBufferParameteri64v(target, GL_BUFFER_SIZE, &size);
  else packed.glGetNamedBufferParameteri64v(buffer, GL_BUFFER_SIZE, &size);
  return size;
}

GLbitfield access_bits(GLenum access) {
  switch (access) {
    case GL_READ_ONLY: return GL_MAP_READ_BIT;
    case GL_WRITE_ONLY: return GL_MAP_WRITE_BIT;
    case GL_READ_WRITE: return GL_MAP_READ_BIT | GL_MAP_WRITE_BIT;
    default: return 0;
  }
}

// target 0: a named map (buffer given).
void* map_range(GLenum target, GLuint buffer, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  if (buffer == 0 || offset < 0 || length <= 0 || !(access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) return nullptr;
  const int64_t size = buffer_size(target, buffer);
  if (offset > size || length > size - offset) return nullptr;  // GL: INVALID_VALUE
  ContextState& s = st();
  auto mapping = std::make_unique<Mapping>();
  mapping->shadow.reset(new (std::nothrow) uint8_t[size_t(length)]());
  if (!mapping->shadow) return nullptr;  // GL: OUT_OF_MEMORY
  mapping->offset = uint64_t(offset), mapping->length = uint64_t(length);
  mapping->access = access, mapping->target = target;
  const bool keeps_contents = !(access & (GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
  if ((access & GL_MAP_READ_BIT) || (keeps_contents && !(access & GL_MAP_FLUSH_EXPLICIT_BIT))) {
    if (target) packed.glGetBufferSubData(target, offset, length, mapping->shadow.get());
    else packed.glGetNamedBufferSubData(buffer, offset, length, mapping->shadow.get());
  }
  std::lock_guard lock(s.share->mutex);
  BufferInfo& info = s.share->buffers[buffer];
  if (info.mapping) return nullptr;  // GL: INVALID_OPERATION, already mapped
  info.mapping = std::move(mapping);
  return info.mapping->shadow.get();
}

void* GLAPIENTRY MapBuffer(GLenum target, GLenum access) {
  GLuint b = bound_buffer(st(), target);
  return map_range(target, b, 0, b ? GLsizeiptr(buffer_size(target, b)) : 0, access_bits(access));
}
void* GLAPIENTRY MapBufferRange(GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  return map_range(target, bound_buffer(st(), target), offset, length, access);
}
void* GLAPIENTRY MapNamedBuffer(GLuint buffer, GLenum access) {
  return map_range(0, buffer, 0, GLsizeiptr(buffer_size(0, buffer)), access_bits(access));
}
void* GLAPIENTRY MapNamedBufferRange(GLuint buffer, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  return map_range(0, buffer, offset, length, access);
}

void write_back(GLenum target, GLuint buffer, const Mapping& m, uint64_t offset, uint64_t length) {
  const uint8_t* data = m.shadow.get() + offset;
  if (target) packed.glBufferSubData(target, GLintptr(m.offset + offset), GLsizeiptr(length), data);
  else packed.glNamedBufferSubData(buffer, GLintptr(m.offset + offset), GLsizeiptr(length), data);
}

void flush_range(GLenum target, GLuint buffer, GLintptr offset, GLsizeiptr length) {
  ContextState& s = st();
  std::lock_guard lock(s.share->mutex);
  auto it = s.share->buffers.find(buffer);
  if (it == s.share->buffers.end() || !it->second.mapping) return;  // GL: INVALID_OPERATION
  const Mapping& m = *it->second.mapping;
  if (!(m.access & GL_MAP_FLUSH_EXPLICIT_BIT) || offset < 0 || length < 0 || uint64_t(offset) > m.length ||
      uint64_t(length) > m.length - uint64_t(offset))
    return;  // GL: INVALID_OPERATION / INVALID_VALUE, nothing flushed
  if (length > 0) write_back(target, buffer, m, uint64_t(offset), uint64_t(length));
}

void GLAPIENTRY FlushMappedBufferRange(GLenum target, GLintptr offset, GLsizeiptr length) {
  flush_range(target, bound_buffer(st(), target), offset, length);
}
void GLAPIENTRY FlushMappedNamedBufferRange(GLuint buffer, GLintptr offset, GLsizeiptr length) {
  flush_range(0, buffer, offset, length);
}

GLboolean unmap(GLenum target, GLuint buffer) {
  ContextState& s = st();
  std::unique_ptr<Mapping> m;
  {
    std::lock_guard lock(s.share->mutex);
    auto it = s.share->buffers.find(buffer);
    if (it == s.share->buffers.end() || !it->second.mapping) return GL_FALSE;  // GL: INVALID_OPERATION
    m = std::move(it->second.mapping);
  }
  if ((m->access & GL_MAP_WRITE_BIT) && !(m->access & GL_MAP_FLUSH_EXPLICIT_BIT))
    write_back(target, buffer, *m, 0, m->length);
  return GL_TRUE;
}

GLboolean GLAPIENTRY UnmapBuffer(GLenum target) { return unmap(target, bound_buffer(st(), target)); }
GLboolean GLAPIENTRY UnmapNamedBuffer(GLuint buffer) { return unmap(0, buffer); }

}  // namespace

void fill_map_entries(GlsDispatch* d) {
  d->glBufferData = BufferData;
  d->glBufferDataARB = BufferDataARB;
  d->glNamedBufferData = NamedBufferData;
  d->glBufferStorage = BufferStorage;
  d->glNamedBufferStorage = NamedBufferStorage;
  d->glMapBuffer = MapBuffer;
  d->glMapBufferARB = MapBuffer;
  d->glMapBufferRange = MapBufferRange;
  d->glMapNamedBuffer = MapNamedBuffer;
  d->glMapNamedBufferRange = MapNamedBufferRange;
  d->glFlushMappedBufferRange = FlushMappedBufferRange;
  d->glFlushMappedNamedBufferRange = FlushMappedNamedBufferRange;
  d->glUnmapBuffer = UnmapBuffer;
  d->glUnmapBufferARB = UnmapBuffer;
  d->glUnmapNamedBuffer = UnmapNamedBuffer;
}

}  // namespace gls::client_memory
