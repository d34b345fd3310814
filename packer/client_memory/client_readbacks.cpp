// Readbacks into client memory: glReadPixels, glGetTexImage, glGetPolygonStipple,
// glGetPixelMap*v, glGetCompressedTexImage, glGetMap*v, their robust glGetn* forms and
// the DSA glGetTexture(Sub)Image / glGetCompressedTexture(Sub)Image. One path for all:
// the client sizes the data in the normal layout (pixel_readbacks.h; level sizes, map
// sizes and compressed sizes are asked with packed queries), sends glsPixelReadback with
// that size, and applies its pack state to the reply (images; compressed data and maps
// are copied as they are). The server recomputes the size from its own state and
// refuses a mismatch. With a GL_PIXEL_PACK_BUFFER bound the pointer is an offset: the
// call travels as glsPixelPackOffset, with the application's pack state synced first.
#include <cstring>
#include <vector>

#include "entries.h"
#include "glstream/pixel_readbacks.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

ContextState& st() { return current_state(); }
PackContext& ctx() { return current_pack_context(); }
uint64_t offset_of(const void* p) { return uint64_t(reinterpret_cast<uintptr_t>(p)); }

// The robust forms: GL writes nothing (and raises an error) when the data does not fit.
bool fits(const PixelRead& r, int64_t bytes) {
  return !is_robust_readback(r.opcode) || (r.buf_size >= 0 && bytes <= int64_t(r.buf_size));
}

// A call this code cannot size: reported, and made on the next table as is.
void unpacked(GlsFunctionId fn, const PixelRead& r, void* data) {
  call_readback(*cannot_pack(fn).fallback, r, r.buf_size, data);
}

// `data` is an offset into the bound pack buffer: the server's GL writes there under the
// application's pack state.
void into_pack_buffer(const PixelRead& r, void* data) {
  sync_server_store(true, st().pack);
  packed.glsPixelPackOffset(r.opcode, r.texture, r.target, r.level, r.x, r.y, r.z, r.width, r.height, r.depth,
                            r.format, r.type, r.buf_size, offset_of(data));
}

// Reads the `need` bytes of `r` in the normal layout into `out` (sized `need`, or empty
// when the application's buffer is too small: `fits` false): glsPixelReadback through
// the round trip, or (records executed as they are packed: loopback) the call on the
// next table, whose pack store is the default here. Returns whether GL wrote them (a
// robust call GL refuses writes nothing): only then may they reach the application.
bool readback(const PixelRead& r, int64_t need, bool fits, std::vector<uint8_t>& out) {
  PackContext& c = ctx();
  sync_server_store(true, kNormalStore);
  uint8_t none[8];
  void* data = out.empty() ? none : out.data();  // never NULL: GL writing nothing is 0 bytes
  if (c.round_trip && gls_wire_function_info[GLS_FN_glsPixelReadback].packable) {
    GLsizeiptr written = 0;
    packed.glsPixelReadback(r.opcode, r.texture, r.target, r.level, r.x, r.y, r.z, r.width, r.height, r.depth,
                            r.format, r.type, r.buf_size, GLsizeiptr(out.size()), &written, data);
    return written == GLsizeiptr(out.size());
  }
  call_readback(*c.fallback, r, normal_buf_size(r, need, fits), data);
  return fits;
}

// The pack store as Mesa applies it to a readback (texgetimage.c): image skips only to
// the textures it reads as three-dimensional (_mesa_get_texture_dimensions of the
// target), the image height to every image after the first: a 3D image's, an array
// layer's (a 1D array's layers are images of one row) and, read as one, a cube map's
// faces. `r`'s shape becomes the one the store addresses (a 1D array: w x 1 x layers,
// whose normal layout is the same bytes as w x layers).
PixelStore pack_store(PixelRead& r) {
  PixelStore s = st().pack;
  if (r.opcode == OP_glReadPixels || r.opcode == OP_glReadnPixels || r.opcode == OP_glGetPolygonStipple ||
      r.opcode == OP_glGetnPolygonStipple)
    return for_dimensions(s, 2);
  switch (r.target) {
    case GL_TEXTURE_3D: case GL_TEXTURE_2D_ARRAY: case GL_TEXTURE_CUBE_MAP_ARRAY: case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
      return s;
    case GL_TEXTURE_1D_ARRAY:
      r.depth = r.height, r.height = 1;
      s.skip_images = 0;
      return s;
    case GL_TEXTURE_CUBE_MAP:
      s.skip_images = 0;
      return s;
    default:
      return for_dimensions(s, 2);
  }
}

// Pixel images (glReadPixels, glGetTex(ture)(Sub)Image, stipples): read in the normal
// layout, written into the application's memory under its pack store.
void read_pixels(PixelRead r, GlsFunctionId fn, void* pixels) {
  if (st().binding(GL_PIXEL_PACK_BUFFER) != 0) return into_pack_buffer(r, pixels);
  if (is_level_readback(r.opcode)) level_extent(packed, r, &r.width, &r.height, &r.depth);
  if (r.width < 0 || r.height < 0 || r.depth < 0) {
    // GL raises INVALID_VALUE and writes nothing: the server's GL does it.
    std::vector<uint8_t> none;
    readback(r, 0, true, none);
    return;
  }
  PixelRead shape = r;  // the record keeps GL's arguments
  const PixelStore app = pack_store(shape);
  auto to = pixel_layout(app, shape.width, shape.height, shape.depth, r.format, r.type);
  auto from = pixel_layout(kNormalStore, shape.width, shape.height, shape.depth, r.format, r.type);
  // Mesa checks a robust call's bufSize against GL's own arguments under the store, with
  // image skips for GL_TEXTURE_3D only (texgetimage.c pbo_error_check: two dimensions for
  // every other target, where _mesa_image_offset drops the skips but keeps the image
  // height): a 1D array's layers are rows, a 2D or cube-map array's skipped images are
  // left out. It then writes with the skips and the image height, as the client does.
  PixelStore bound = st().pack;
  if (r.target != GL_TEXTURE_3D) bound.skip_images = 0;
  auto checked = pixel_layout(bound, r.width, r.height, r.depth, r.format, r.type);
  if (!from || !to || !checked) return unpacked(fn, r, pixels);
  if (!pixels) return;  // nothing to write (GL reads nothing either)
  const bool ok = fits(r, int64_t(checked->extent));
  std::vector<uint8_t> normal(ok ? from->extent : 0);
  const bool wrote = readback(r, int64_t(from->extent), ok, normal);
  if (ok && wrote && !normal.empty())
    convert_pixels(normal.data(), *from, kNormalStore, static_cast<uint8_t*>(pixels), *to, app);
}

// Compressed images, pixel maps and evaluator maps: bytes copied as GL writes them.
void read_bytes(const PixelRead& r, GlsFunctionId fn, void* data) {
  // Evaluator maps are no pixel transfer: a pack buffer does not apply to them.
  if (!is_map_readback(r.opcode) && st().binding(GL_PIXEL_PACK_BUFFER) != 0) return into_pack_buffer(r, data);
  // Sizes as the application would ask them (glGetMapiv(GL_ORDER) is a client entry).
  const int64_t need = readback_bytes(client_memory_entries, r);
  if (need < 0) return unpacked(fn, r, data);
  const bool ok = fits(r, need);
  std::vector<uint8_t> out(ok ? size_t(need) : 0);
  const bool wrote = readback(r, need, ok, out);
  if (ok && wrote && data && !out.empty()) std::memcpy(data, out.data(), out.size());
}

// A DSA command carries its texture's target as the client tracks it (pixel_readbacks.h).
PixelRead image(uint32_t opcode, GLuint texture, GLenum target, GLint level, GLenum format, GLenum type,
                GLsizei buf_size) {
  PixelRead r;
  r.opcode = opcode, r.texture = texture, r.target = texture ? texture_target(texture) : target, r.level = level;
  r.format = format, r.type = type, r.buf_size = buf_size;
  return r;
}
PixelRead region(PixelRead r, GLint x, GLint y, GLint z, GLsizei w, GLsizei h, GLsizei d) {
  r.x = x, r.y = y, r.z = z, r.width = w, r.height = h, r.depth = d;
  return r;
}

// ---------------------------------------------------------------- images

void GLAPIENTRY ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels) {
  read_pixels(region(image(OP_glReadPixels, 0, 0, 0, format, type, -1), x, y, 0, w, h, 1), GLS_FN_glReadPixels,
              pixels);
}
void GLAPIENTRY ReadnPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLsizei b,
                            void* pixels) {
  read_pixels(region(image(OP_glReadnPixels, 0, 0, 0, format, type, b), x, y, 0, w, h, 1), GLS_FN_glReadnPixels,
              pixels);
}
void GLAPIENTRY GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  read_pixels(image(OP_glGetTexImage, 0, target, level, format, type, -1), GLS_FN_glGetTexImage, pixels);
}
void GLAPIENTRY GetnTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLsizei b, void* pixels) {
  read_pixels(image(OP_glGetnTexImage, 0, target, level, format, type, b), GLS_FN_glGetnTexImage, pixels);
}
void GLAPIENTRY GetTextureImage(GLuint texture, GLint level, GLenum format, GLenum type, GLsizei b, void* pixels) {
  read_pixels(image(OP_glGetTextureImage, texture, 0, level, format, type, b), GLS_FN_glGetTextureImage, pixels);
}
void GLAPIENTRY GetTextureSubImage(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                                   GLsizei d, GLenum format, GLenum type, GLsizei b, void* pixels) {
  read_pixels(region(image(OP_glGetTextureSubImage, texture, 0, level, format, type, b), x, y, z, w, h, d),
              GLS_FN_glGetTextureSubImage, pixels);
}

// A 32x32 bitmap under the pack store (bitmap bytes are written whole, the uncovered
// bits 0, as Mesa does).
PixelRead stipple(uint32_t opcode, GLsizei b) {
  return region(image(opcode, 0, 0, 0, GL_COLOR_INDEX, GL_BITMAP, b), 0, 0, 0, 32, 32, 1);
}
void GLAPIENTRY GetPolygonStipple(GLubyte* mask) {
  read_pixels(stipple(OP_glGetPolygonStipple, -1), GLS_FN_glGetPolygonStipple, mask);
}
void GLAPIENTRY GetnPolygonStipple(GLsizei b, GLubyte* mask) {
  read_pixels(stipple(OP_glGetnPolygonStipple, b), GLS_FN_glGetnPolygonStipple, mask);
}

// ---------------------------------------------------------------- compressed images

void GLAPIENTRY GetCompressedTexImage(GLenum target, GLint level, void* img) {
  read_bytes(image(OP_glGetCompressedTexImage, 0, target, level, 0, 0, -1), GLS_FN_glGetCompressedTexImage, img);
}
void GLAPIENTRY GetnCompressedTexImage(GLenum target, GLint level, GLsizei b, void* img) {
  read_bytes(image(OP_glGetnCompressedTexImage, 0, target, level, 0, 0, b), GLS_FN_glGetnCompressedTexImage, img);
}
void GLAPIENTRY GetCompressedTextureImage(GLuint texture, GLint level, GLsizei b, void* img) {
  read_bytes(image(OP_glGetCompressedTextureImage, texture, 0, level, 0, 0, b), GLS_FN_glGetCompressedTextureImage,
             img);
}
void GLAPIENTRY GetCompressedTextureSubImage(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                             GLsizei h, GLsizei d, GLsizei b, void* img) {
  read_bytes(region(image(OP_glGetCompressedTextureSubImage, texture, 0, level, 0, 0, b), x, y, z, w, h, d),
             GLS_FN_glGetCompressedTextureSubImage, img);
}

// ---------------------------------------------------------------- pixel and evaluator maps

// Pixel maps travel in `target` (GL_PIXEL_MAP_*_SIZE values), evaluator-map queries in
// `format` (GL_ORDER, GL_DOMAIN or GL_COEFF: order(s) x components control points).
void pixel_map(uint32_t opcode, GlsFunctionId fn, GLenum map, GLsizei b, void* v) {
  read_bytes(image(opcode, 0, map, 0, 0, 0, b), fn, v);
}
void GLAPIENTRY GetPixelMapfv(GLenum m, GLfloat* v) { pixel_map(OP_glGetPixelMapfv, GLS_FN_glGetPixelMapfv, m, -1, v); }
void GLAPIENTRY GetPixelMapuiv(GLenum m, GLuint* v) { pixel_map(OP_glGetPixelMapuiv, GLS_FN_glGetPixelMapuiv, m, -1, v); }
void GLAPIENTRY GetPixelMapusv(GLenum m, GLushort* v) {
  pixel_map(OP_glGetPixelMapusv, GLS_FN_glGetPixelMapusv, m, -1, v);
}
void GLAPIENTRY GetnPixelMapfv(GLenum m, GLsizei b, GLfloat* v) {
  pixel_map(OP_glGetnPixelMapfv, GLS_FN_glGetnPixelMapfv, m, b, v);
}
void GLAPIENTRY GetnPixelMapuiv(GLenum m, GLsizei b, GLuint* v) {
  pixel_map(OP_glGetnPixelMapuiv, GLS_FN_glGetnPixelMapuiv, m, b, v);
}
void GLAPIENTRY GetnPixelMapusv(GLenum m, GLsizei b, GLushort* v) {
  pixel_map(OP_glGetnPixelMapusv, GLS_FN_glGetnPixelMapusv, m, b, v);
}

void get_map(uint32_t opcode, GlsFunctionId fn, GLenum target, GLenum query, GLsizei b, void* v) {
  read_bytes(image(opcode, 0, target, 0, query, 0, b), fn, v);
}
void GLAPIENTRY GetMapiv(GLenum t, GLenum q, GLint* v) { get_map(OP_glGetMapiv, GLS_FN_glGetMapiv, t, q, -1, v); }
void GLAPIENTRY GetMapfv(GLenum t, GLenum q, GLfloat* v) { get_map(OP_glGetMapfv, GLS_FN_glGetMapfv, t, q, -1, v); }
void GLAPIENTRY GetMapdv(GLenum t, GLenum q, GLdouble* v) { get_map(OP_glGetMapdv, GLS_FN_glGetMapdv, t, q, -1, v); }
// bufSize counts bytes.
void GLAPIENTRY GetnMapiv(GLenum t, GLenum q, GLsizei b, GLint* v) {
  get_map(OP_glGetnMapiv, GLS_FN_glGetnMapiv, t, q, b, v);
}
void GLAPIENTRY GetnMapfv(GLenum t, GLenum q, GLsizei b, GLfloat* v) {
  get_map(OP_glGetnMapfv, GLS_FN_glGetnMapfv, t, q, b, v);
}
void GLAPIENTRY GetnMapdv(GLenum t, GLenum q, GLsizei b, GLdouble* v) {
  get_map(OP_glGetnMapdv, GLS_FN_glGetnMapdv, t, q, b, v);
}

}  // namespace

void fill_readback_entries(GlsDispatch* d) {
  d->glReadPixels = ReadPixels;
  d->glReadnPixels = ReadnPixels;
  d->glReadnPixelsARB = ReadnPixels;
  d->glGetTexImage = GetTexImage;
  d->glGetnTexImage = GetnTexImage;
  d->glGetnTexImageARB = GetnTexImage;
  d->glGetTextureImage = GetTextureImage;
  d->glGetTextureSubImage = GetTextureSubImage;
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
  d->glGetCompressedTextureSubImage = GetCompressedTextureSubImage;
}

}  // namespace gls::client_memory
