// Readbacks whose size is server state: glGetPolygonStipple (32x32 bits under the pack
// store), glGetPixelMap*v (GL_PIXEL_MAP_*_SIZE values), glGetCompressedTexImage
// (GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes), glGetMap*v (GL_ORDER), and their robust
// glGetn* forms. The client asks the size first (packed queries), then sends
// glsPixelReadback with it; the server checks it against its own state and replies with
// the data in the normal layout, to which the client applies its pack state. With a
// GL_PIXEL_PACK_BUFFER bound the pointer is an offset: glsPixelPackOffset, as for
// glReadPixels (the DSA and robust forms are not sent that way yet: reported, passed on).
#include <cstring>
#include <functional>
#include <vector>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

ContextState& st() { return current_state(); }
uint64_t offset_of(const void* p) { return uint64_t(reinterpret_cast<uintptr_t>(p)); }
bool pack_buffer_bound() { return st().binding(GL_PIXEL_PACK_BUFFER) != 0; }

// Reads `out.size()` bytes on the server in the normal layout: glsPixelReadback through
// the round trip, or (records executed as they are packed: loopback) `direct` on the
// next table, whose pack store is the default here. Returns whether GL wrote them (a
// robust call GL refuses writes nothing): only then may they reach the application.
bool readback(uint32_t opcode, GLuint texture, GLenum target, GLint level, GLenum format, GLenum type, GLsizei buf_size,
              std::vector<uint8_t>& out, const std::function<void(void*)>& direct) {
  PackContext& ctx = current_pack_context();
  sync_server_store(true, kNormalStore);
  uint8_t none[64];
  if (ctx.round_trip && gls_wire_function_info[GLS_FN_glsPixelReadback].packable) {
    // Never NULL: nothing to read (GL writes nothing) is 0 bytes, not a NULL pointer.
    GLsizeiptr written = 0;
    packed.glsPixelReadback(opcode, texture, target, level, format, type, buf_size, GLsizeiptr(out.size()), &written,
                            out.empty() ? none : out.data());
    return written == GLsizeiptr(out.size());
  }
  direct(out.empty() ? none : out.data());
  return true;
}

// The robust forms: GL writes nothing (and raises an error) when the data does not fit.
bool fits(int64_t bytes, GLsizei buf_size) { return buf_size < 0 || bytes <= int64_t(buf_size); }

// ---------------------------------------------------------------- polygon stipple

void stipple(uint32_t opcode, GLsizei buf_size, GLubyte* mask,
             const std::function<void(void*)>& direct) {
  ContextState& s = st();
  PixelStore app = s.pack;
  app.skip_images = 0, app.image_height = 0;  // a 2D image
  auto to = pixel_layout(app, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
  auto from = pixel_layout(kNormalStore, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
  if (!to || !from) return;
  const bool ok = fits(int64_t(to->extent), buf_size);
  std::vector<uint8_t> normal(ok ? from->extent : 0);
  const bool wrote = readback(opcode, 0, 0, 0, GL_COLOR_INDEX, GL_BITMAP, buf_size, normal, direct);
  if (ok && wrote && mask) convert_pixels(normal.data(), *from, kNormalStore, mask, *to, app);
}
void GLAPIENTRY GetPolygonStipple(GLubyte* mask) {
  if (pack_buffer_bound()) {
    sync_server_store(true, st().pack);
    return packed.glsPixelPackOffset(OP_glGetPolygonStipple, 0, 0, 0, 0, 32, 32, GL_COLOR_INDEX, GL_BITMAP,
                                     offset_of(mask));
  }
  stipple(OP_glGetPolygonStipple, -1, mask, [](void* p) {
    current_pack_context().fallback->glGetPolygonStipple(static_cast<GLubyte*>(p));
  });
}
void GLAPIENTRY GetnPolygonStipple(GLsizei buf_size, GLubyte* mask) {
  if (pack_buffer_bound())
    return cannot_pack(GLS_FN_glGetnPolygonStipple).fallback->glGetnPolygonStipple(buf_size, mask);
  stipple(OP_glGetnPolygonStipple, buf_size, mask, [buf_size](void* p) {
    current_pack_context().fallback->glGetnPolygonStipple(buf_size, static_cast<GLubyte*>(p));
  });
}

// ---------------------------------------------------------------- pixel maps

// GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A have their sizes 0x40 above them.
int64_t pixel_map_values(GLenum map) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return 0;  // GL: INVALID_ENUM, writes nothing
  GLint n = 0;
  packed.glGetIntegerv(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &n);
  return n > 0 ? n : 0;
}
void pixel_map(uint32_t opcode, GlsFunctionId fn, GLenum map, GLsizei buf_size, uint32_t value_bytes, void* values,
               const std::function<void(void*)>& direct) {
  if (pack_buffer_bound()) {
    if (buf_size >= 0) {  // a robust form: not sent as an offset yet
      cannot_pack(fn);
      return direct(values);
    }
    return packed.glsPixelPackOffset(opcode, map, 0, 0, 0, 0, 0, 0, 0, offset_of(values));
  }
  const int64_t bytes = pixel_map_values(map) * value_bytes;
  const bool ok = fits(bytes, buf_size);
  std::vector<uint8_t> out(ok ? size_t(bytes) : 0);
  const bool wrote = readback(opcode, 0, map, 0, 0, 0, buf_size, out, direct);
  if (ok && wrote && values && !out.empty()) std::memcpy(values, out.data(), out.size());
}
PackContext& ctx() { return current_pack_context(); }
void GLAPIENTRY GetPixelMapfv(GLenum map, GLfloat* v) {
  pixel_map(OP_glGetPixelMapfv, GLS_FN_glGetPixelMapfv, map, -1, 4, v,
            [map](void* p) { ctx().fallback->glGetPixelMapfv(map, static_cast<GLfloat*>(p)); });
}
void GLAPIENTRY GetPixelMapuiv(GLenum map, GLuint* v) {
  pixel_map(OP_glGetPixelMapuiv, GLS_FN_glGetPixelMapuiv, map, -1, 4, v,
            [map](void* p) { ctx().fallback->glGetPixelMapuiv(map, static_cast<GLuint*>(p)); });
}
void GLAPIENTRY GetPixelMapusv(GLenum map, GLushort* v) {
  pixel_map(OP_glGetPixelMapusv, GLS_FN_glGetPixelMapusv, map, -1, 2, v,
            [map](void* p) { ctx().fallback->glGetPixelMapusv(map, static_cast<GLushort*>(p)); });
}
void GLAPIENTRY GetnPixelMapfv(GLenum map, GLsizei b, GLfloat* v) {
  pixel_map(OP_glGetnPixelMapfv, GLS_FN_glGetnPixelMapfv, map, b, 4, v,
            [map, b](void* p) { ctx().fallback->glGetnPixelMapfv(map, b, static_cast<GLfloat*>(p)); });
}
void GLAPIENTRY GetnPixelMapuiv(GLenum map, GLsizei b, GLuint* v) {
  pixel_map(OP_glGetnPixelMapuiv, GLS_FN_glGetnPixelMapuiv, map, b, 4, v,
            [map, b](void* p) { ctx().fallback->glGetnPixelMapuiv(map, b, static_cast<GLuint*>(p)); });
}
void GLAPIENTRY GetnPixelMapusv(GLenum map, GLsizei b, GLushort* v) {
  pixel_map(OP_glGetnPixelMapusv, GLS_FN_glGetnPixelMapusv, map, b, 2, v,
            [map, b](void* p) { ctx().fallback->glGetnPixelMapusv(map, b, static_cast<GLushort*>(p)); });
}

// ---------------------------------------------------------------- compressed images

// The level's compressed size (0 when it is not compressed: GL then raises the error).
int64_t compressed_size(GLuint texture, GLenum target, GLint level) {
  GLint compressed = 0, size = 0;
  if (texture) packed.glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_COMPRESSED, &compressed);
  else packed.glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED, &compressed);
  if (!compressed) return 0;
  if (texture) packed.glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &size);
  else packed.glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &size);
  return size > 0 ? size : 0;
}
void compressed_image(uint32_t opcode, GLuint texture, GLenum target, GLint level, GLsizei buf_size, void* img,
                      const std::function<void(void*)>& direct) {
  const int64_t bytes = compressed_size(texture, target, level);
  const bool ok = fits(bytes, buf_size);
  std::vector<uint8_t> out(ok ? size_t(bytes) : 0);
  const bool wrote = readback(opcode, texture, target, level, 0, 0, buf_size, out, direct);
  if (ok && wrote && img && !out.empty()) std::memcpy(img, out.data(), out.size());
}
void GLAPIENTRY GetCompressedTexImage(GLenum target, GLint level, void* img) {
  if (pack_buffer_bound()) {
    sync_server_store(true, st().pack);
    return packed.glsPixelPackOffset(OP_glGetCompressedTexImage, target, level, 0, 0, 0, 0, 0, 0, offset_of(img));
  }
  compressed_image(OP_glGetCompressedTexImage, 0, target, level, -1, img,
                   [=](void* p) { ctx().fallback->glGetCompressedTexImage(target, level, p); });
}
void GLAPIENTRY GetnCompressedTexImage(GLenum target, GLint level, GLsizei b, void* img) {
  if (pack_buffer_bound())
    return cannot_pack(GLS_FN_glGetnCompressedTexImage).fallback->glGetnCompressedTexImage(target, level, b, img);
  compressed_image(OP_glGetnCompressedTexImage, 0, target, level, b, img,
                   [=](void* p) { ctx().fallback->glGetnCompressedTexImage(target, level, b, p); });
}
void GLAPIENTRY GetCompressedTextureImage(GLuint texture, GLint level, GLsizei b, void* img) {
  if (pack_buffer_bound())
    return cannot_pack(GLS_FN_glGetCompressedTextureImage).fallback->glGetCompressedTextureImage(texture, level, b, img);
  compressed_image(OP_glGetCompressedTextureImage, texture, 0, level, b, img,
                   [=](void* p) { ctx().fallback->glGetCompressedTextureImage(texture, level, b, p); });
}

// ---------------------------------------------------------------- evaluator maps

// Components of a control point, and whether `target` is a 2D map; 0 for no map.
int map_components(GLenum target, bool* two_d) {
  *two_d = target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4;
  switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3:
      return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4:
      return 4;
    default: return 0;
  }
}

void GLAPIENTRY GetMapiv(GLenum target, GLenum query, GLint* v);

// Values glGetMap*v(target, query) writes: the order (1 or 2), the domain (2 or 4), or the
// control points (order(s) x components, the order asked first).
int64_t map_values(GLenum target, GLenum query) {
  bool two_d = false;
  const int k = map_components(target, &two_d);
  if (!k) return 0;  // GL: INVALID_ENUM, writes nothing
  switch (query) {
    case GL_ORDER: return two_d ? 2 : 1;
    case GL_DOMAIN: return two_d ? 4 : 2;
    case GL_COEFF: {
      GLint order[2] = {0, 1};
      GetMapiv(target, GL_ORDER, order);
      if (!two_d) order[1] = 1;
      return order[0] > 0 && order[1] > 0 ? int64_t(order[0]) * order[1] * k : 0;
    }
    default: return 0;
  }
}
void get_map(uint32_t opcode, GLenum target, GLenum query, GLsizei buf_size, uint32_t value_bytes, void* v,
             const std::function<void(void*)>& direct) {
  const int64_t bytes = map_values(target, query) * value_bytes;
  const bool ok = fits(bytes, buf_size);
  std::vector<uint8_t> out(ok ? size_t(bytes) : 0);
  const bool wrote = readback(opcode, 0, target, 0, query, 0, buf_size, out, direct);
  if (ok && wrote && v && !out.empty()) std::memcpy(v, out.data(), out.size());
}
void GLAPIENTRY GetMapiv(GLenum target, GLenum query, GLint* v) {
  get_map(OP_glGetMapiv, target, query, -1, 4, v,
          [=](void* p) { ctx().fallback->glGetMapiv(target, query, static_cast<GLint*>(p)); });
}
void GLAPIENTRY GetMapfv(GLenum target, GLenum query, GLfloat* v) {
  get_map(OP_glGetMapfv, target, query, -1, 4, v,
          [=](void* p) { ctx().fallback->glGetMapfv(target, query, static_cast<GLfloat*>(p)); });
}
void GLAPIENTRY GetMapdv(GLenum target, GLenum query, GLdouble* v) {
  get_map(OP_glGetMapdv, target, query, -1, 8, v,
          [=](void* p) { ctx().fallback->glGetMapdv(target, query, static_cast<GLdouble*>(p)); });
}
// bufSize counts bytes.
void GLAPIENTRY GetnMapiv(GLenum target, GLenum query, GLsizei b, GLint* v) {
  get_map(OP_glGetnMapiv, target, query, b, 4, v,
          [=](void* p) { ctx().fallback->glGetnMapiv(target, query, b, static_cast<GLint*>(p)); });
}
void GLAPIENTRY GetnMapfv(GLenum target, GLenum query, GLsizei b, GLfloat* v) {
  get_map(OP_glGetnMapfv, target, query, b, 4, v,
          [=](void* p) { ctx().fallback->glGetnMapfv(target, query, b, static_cast<GLfloat*>(p)); });
}
void GLAPIENTRY GetnMapdv(GLenum target, GLenum query, GLsizei b, GLdouble* v) {
  get_map(OP_glGetnMapdv, target, query, b, 8, v,
          [=](void* p) { ctx().fallback->glGetnMapdv(target, query, b, static_cast<GLdouble*>(p)); });
}

}  // namespace

void fill_readback_entries(GlsDispatch* d) {
  d->glGetMapiv = GetMapiv;
  d->glGetMapfv = GetMapfv;
  d->glGetMapdv = GetMapdv;
  d->glGetnMapiv = GetnMapiv;
  d->glGetnMapfv = GetnMapfv;
  d->glGetnMapdv = GetnMapdv;
  d->glGetnMapivARB = GetnMapiv;
  d->glGetnMapfvARB = GetnMapfv;
  d->glGetnMapdvARB = GetnMapdv;
  d->glGetPolygonStipple = GetPolygonStipple;
  d->glGetnPolygonStipple = GetnPolygonStipple;
  d->glGetnPolygonStippleARB = GetnPolygonStipple;
  d->glGetPixelMapfv = GetPixelMapfv;
  d->glGetPixelMapuiv = GetPixelMapuiv;
  d->glGetPixelMapusv = GetPixelMapusv;
  d->glGetnPixelMapfv = GetnPixelMapfv;
  d->glGetnPixelMapuiv = GetnPixelMapuiv;
  d->glGetnPixelMapusv = GetnPixelMapusv;
  d->glGetnPixelMapfvARB = GetnPixelMapfv;
  d->glGetnPixelMapuivARB = GetnPixelMapuiv;
  d->glGetnPixelMapusvARB = GetnPixelMapusv;
  d->glGetCompressedTexImage = GetCompressedTexImage;
  d->glGetCompressedTexImageARB = GetCompressedTexImage;
  d->glGetnCompressedTexImage = GetnCompressedTexImage;
  d->glGetnCompressedTexImageARB = GetnCompressedTexImage;
  d->glGetCompressedTextureImage = GetCompressedTextureImage;
}

}  // namespace gls::client_memory
