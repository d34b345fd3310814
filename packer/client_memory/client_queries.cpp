// Queries whose answer is client state kept here, not the server's: the pixel store
// (the server's stays at the defaults), array pointers (the server's point at its
// copies) and the map state of buffers (the server's buffers are never mapped). Every
// other pname goes on to the packed query.
#include "entries.h"

namespace gls::client_memory {

namespace {

ContextState& st() { return current_state(); }

// The value of a pixel-store pname, or false when `pname` is not one.
bool pixel_store_value(GLenum pname, GLint64* v) {
  const ContextState& s = st();
  const PixelStore* p = nullptr;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS: case GL_PACK_SKIP_IMAGES: case GL_PACK_ALIGNMENT:
      p = &s.pack;
      break;
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_IMAGE_HEIGHT:
    case GL_UNPACK_SKIP_ROWS: case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_SKIP_IMAGES: case GL_UNPACK_ALIGNMENT:
      p = &s.unpack;
      break;
    default:
      return false;
  }
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: *v = p->swap_bytes; break;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: *v = p->lsb_first; break;
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: *v = p->row_length; break;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: *v = p->image_height; break;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: *v = p->skip_rows; break;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: *v = p->skip_pixels; break;
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES: *v = p->skip_images; break;
    default: *v = p->alignment; break;
  }
  return true;
}

void GLAPIENTRY GetIntegerv(GLenum pname, GLint* out) {
  GLint64 v;
  if (out && pixel_store_value(pname, &v)) *out = GLint(v);
  else packed.glGetIntegerv(pname, out);
}
void GLAPIENTRY GetInteger64v(GLenum pname, GLint64* out) {
  GLint64 v;
  if (out && pixel_store_value(pname, &v)) *out = v;
  else packed.glGetInteger64v(pname, out);
}
void GLAPIENTRY GetBooleanv(GLenum pname, GLboolean* out) {
  GLint64 v;
  if (out && pixel_store_value(pname, &v)) *out = v ? GL_TRUE : GL_FALSE;
  else packed.glGetBooleanv(pname, out);
}
void GLAPIENTRY GetFloatv(GLenum pname, GLfloat* out) {
  GLint64 v;
  if (out && pixel_store_value(pname, &v)) *out = GLfloat(v);
  else packed.glGetFloatv(pname, out);
}
void GLAPIENTRY GetDoublev(GLenum pname, GLdouble* out) {
  GLint64 v;
  if (out && pixel_store_value(pname, &v)) *out = GLdouble(v);
  else packed.glGetDoublev(pname, out);
}

void GLAPIENTRY GetPointerv(GLenum pname, void** out) {
  ContextState& s = st();
  auto& a = s.current_vao->arrays;
  const ArrayPointer* p = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: p = &a[kVertex]; break;
    case GL_NORMAL_ARRAY_POINTER: p = &a[kNormal]; break;
    case GL_COLOR_ARRAY_POINTER: p = &a[kColor]; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: p = &a[kSecondaryColor]; break;
    case GL_FOG_COORD_ARRAY_POINTER: p = &a[kFogCoord]; break;
    case GL_INDEX_ARRAY_POINTER: p = &a[kIndex]; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: p = &a[kEdgeFlag]; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: {
      unsigned unit = s.client_active_texture - GL_TEXTURE0;
      if (unit < kTextureUnits) p = &a[kTexCoord0 + unit];
      break;
    }
    default: break;
  }
  // Feedback/selection buffers and debug callbacks are client state of the next table.
  if (!p || !out) return cannot_pack(GLS_FN_glGetPointerv).fallback->glGetPointerv(pname, out);
  *out = const_cast<void*>(p->pointer);
}

void GLAPIENTRY GetVertexAttribPointerv(GLuint index, GLenum pname, void** out) {
  if (index >= kGenericAttribs || pname != GL_VERTEX_ATTRIB_ARRAY_POINTER || !out)
    return cannot_pack(GLS_FN_glGetVertexAttribPointerv).fallback->glGetVertexAttribPointerv(index, pname, out);
  *out = const_cast<void*>(st().current_vao->arrays[kGeneric0 + index].pointer);
}

const Mapping* mapping_of(GLuint buffer) {
  ContextState& s = st();
  std::lock_guard lock(s.share->mutex);
  auto it = s.share->buffers.find(buffer);
  return it == s.share->buffers.end() ? nullptr : it->second.mapping.get();
}

GLuint bound(GLenum target) {
  ContextState& s = st();
  return target == GL_ELEMENT_ARRAY_BUFFER ? s.current_vao->element_buffer : s.binding(target);
}

void GLAPIENTRY GetBufferPointerv(GLenum target, GLenum pname, void** out) {
  if (pname != GL_BUFFER_MAP_POINTER || !out)
    return cannot_pack(GLS_FN_glGetBufferPointerv).fallback->glGetBufferPointerv(target, pname, out);
  const Mapping* m = mapping_of(bound(target));
  *out = m ? m->shadow.get() : nullptr;
}

// GL_BUFFER_MAPPED, _ACCESS, _ACCESS_FLAGS, _MAP_OFFSET, _MAP_LENGTH of a buffer.
bool map_state(GLuint buffer, GLenum pname, GLint64* v) {
  const Mapping* m = mapping_of(buffer);
  switch (pname) {
    case GL_BUFFER_MAPPED: *v = m != nullptr; return true;
    case GL_BUFFER_ACCESS_FLAGS: *v = m ? GLint64(m->access) : 0; return true;
    case GL_BUFFER_MAP_OFFSET: *v = m ? GLint64(m->offset) : 0; return true;
    case GL_BUFFER_MAP_LENGTH: *v = m ? GLint64(m->length) : 0; return true;
    case GL_BUFFER_ACCESS:
      if (!m) return false;  // the buffer's last access: the server keeps it only for real maps
      *v = (m->access & GL_MAP_READ_BIT) && (m->access & GL_MAP_WRITE_BIT) ? GL_READ_WRITE
           : (m->access & GL_MAP_READ_BIT)                               ? GL_READ_ONLY
                                                                          : GL_WRITE_ONLY;
      return true;
    default: return false;
  }
}

void GLAPIENTRY GetBufferParameteriv(GLenum target, GLenum pname, GLint* out) {
  GLint64 v;
  if (out && map_state(bound(target), pname, &v)) *out = GLint(v);
  else packed.glGetBufferParameteriv(target, pname, out);
}
void GLAPIENTRY GetBufferParameteri64v(GLenum target, GLenum pname, GLint64* out) {
  GLint64 v;
  if (out && map_state(bound(target), pname, &v)) *out = v;
  else packed.glGetBufferParameteri64v(target, pname, out);
}

}  // namespace

void fill_query_entries(GlsDispatch* d) {
  d->glGetIntegerv = GetIntegerv;
  d->glGetInteger64v = GetInteger64v;
  d->glGetBooleanv = GetBooleanv;
  d->glGetFloatv = GetFloatv;
  d->glGetDoublev = GetDoublev;
  d->glGetPointerv = GetPointerv;
  d->glGetVertexAttribPointerv = GetVertexAttribPointerv;
  d->glGetBufferPointerv = GetBufferPointerv;
  d->glGetBufferParameteriv = GetBufferParameteriv;
  d->glGetBufferParameteri64v = GetBufferParameteri64v;
}

}  // namespace gls::client_memory
