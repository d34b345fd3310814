// Pixel transfers. glPixelStore is client state: tracked here and not sent. Uploads from
// client memory travel in the normal layout (pixel_layout.h) while the server's unpack
// state is the default; readbacks are read by the server in the normal layout and the
// client applies its pack state. A bound GL_PIXEL_UNPACK_BUFFER / GL_PIXEL_PACK_BUFFER
// makes the pointer an offset: it travels as a number, and the server then needs the
// application's pixel store, which is sent just before (glPixelStorei records). The DSA
// uploads (glTextureSubImage*, glCompressedTextureSubImage*) are the same uploads with a
// texture name instead of a target. Readbacks: client_readbacks.cpp.
#include <cstring>
#include <vector>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

ContextState& st() { return current_state(); }

void store_param(PixelStore& s, GLenum pname, GLint v) {
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: s.swap_bytes = v != 0; break;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: s.lsb_first = v != 0; break;
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: s.row_length = v; break;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: s.image_height = v; break;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: s.skip_rows = v; break;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: s.skip_pixels = v; break;
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES: s.skip_images = v; break;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT: s.alignment = v; break;
    default: break;
  }
}

bool is_pack_pname(GLenum pname) {
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS: case GL_PACK_SKIP_IMAGES: case GL_PACK_ALIGNMENT:
      return true;
    default:
      return false;
  }
}

bool is_unpack_pname(GLenum pname) {
  switch (pname) {
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_IMAGE_HEIGHT:
    case GL_UNPACK_SKIP_ROWS: case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_SKIP_IMAGES: case GL_UNPACK_ALIGNMENT:
      return true;
    default:
      return false;
  }
}

bool valid_value(GLenum pname, GLint v) {
  if (pname == GL_PACK_ALIGNMENT || pname == GL_UNPACK_ALIGNMENT) return v == 1 || v == 2 || v == 4 || v == 8;
  return v >= 0;
}

void GLAPIENTRY PixelStorei(GLenum pname, GLint param) {
  ContextState& s = st();
  // An invalid pname or value is sent, so the server's GL raises the error the
  // application would see; it changes no state there.
  if (!(is_pack_pname(pname) || is_unpack_pname(pname)) || !valid_value(pname, param))
    return packed.glPixelStorei(pname, param);
  store_param(is_pack_pname(pname) ? s.pack : s.unpack, pname, param);
}

void GLAPIENTRY PixelStoref(GLenum pname, GLfloat param) {
  // GL rounds float parameters to the nearest integer (booleans: nonzero is true).
  GLint v = pname == GL_PACK_SWAP_BYTES || pname == GL_UNPACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
                    pname == GL_UNPACK_LSB_FIRST
                ? GLint(param != 0.0f)
                : GLint(param < 0 ? param - 0.5f : param + 0.5f);
  PixelStorei(pname, v);
}

}  // namespace

// Makes the server's pack or unpack state `want`, sending only what differs.
void sync_server_store(bool pack, const PixelStore& want) {
  ContextState& s = current_state();
  PixelStore& have = pack ? s.server_pack : s.server_unpack;
  if (have == want) return;
  struct Field { GLenum pack_name, unpack_name; GLint want, have; };
  const Field fields[] = {
      {GL_PACK_SWAP_BYTES, GL_UNPACK_SWAP_BYTES, want.swap_bytes, have.swap_bytes},
      {GL_PACK_LSB_FIRST, GL_UNPACK_LSB_FIRST, want.lsb_first, have.lsb_first},
      {GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH, want.row_length, have.row_length},
      {GL_PACK_IMAGE_HEIGHT, GL_UNPACK_IMAGE_HEIGHT, want.image_height, have.image_height},
      {GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_ROWS, want.skip_rows, have.skip_rows},
      {GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS, want.skip_pixels, have.skip_pixels},
      {GL_PACK_SKIP_IMAGES, GL_UNPACK_SKIP_IMAGES, want.skip_images, have.skip_images},
      {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, want.alignment, have.alignment},
  };
  for (const Field& f : fields)
    if (f.want != f.have) packed.glPixelStorei(pack ? f.pack_name : f.unpack_name, f.want);
  have = want;
}

namespace {

struct Upload {
  GlsFunctionId fn;
  uint32_t opcode;
  int dimensions;
  GLenum target = 0;
  GLint level = 0, internalformat = 0, x = 0, y = 0, z = 0;
  GLsizei width = 1, height = 1, depth = 1;
  GLint border = 0;
  GLenum format = 0, type = 0;
  GLsizei image_size = 0;  // compressed images; -1: computed from the pixel store
  GLfloat xorig = 0, yorig = 0, xmove = 0, ymove = 0;
  const void* pixels = nullptr;
  int64_t raw_bytes = -1;  // data taken as is (compressed images, pixel maps)
  GLuint texture = 0;      // the DSA uploads: the texture instead of a target
};

void send(const Upload& u, uint64_t offset, int64_t bytes, const void* data) {
  packed.glsPixelUpload(u.opcode, u.texture, u.target, u.level, u.internalformat, u.x, u.y, u.z, u.width, u.height, u.depth,
                        u.border, u.format, u.type, u.image_size, u.xorig, u.yorig, u.xmove, u.ymove, offset,
                        GLsizeiptr(bytes), data);
}

// The application's call, reported as not packable and handed to the fallback.
void call_unpacked(const Upload& u) {
  const GlsDispatch& f = *cannot_pack(u.fn).fallback;
  switch (u.fn) {
    case GLS_FN_glTexImage1D: return f.glTexImage1D(u.target, u.level, u.internalformat, u.width, u.border, u.format, u.type, u.pixels);
    case GLS_FN_glTexImage2D: return f.glTexImage2D(u.target, u.level, u.internalformat, u.width, u.height, u.border, u.format, u.type, u.pixels);
    case GLS_FN_glTexImage3D: return f.glTexImage3D(u.target, u.level, u.internalformat, u.width, u.height, u.depth, u.border, u.format, u.type, u.pixels);
    case GLS_FN_glTexSubImage1D: return f.glTexSubImage1D(u.target, u.level, u.x, u.width, u.format, u.type, u.pixels);
    case GLS_FN_glTexSubImage2D: return f.glTexSubImage2D(u.target, u.level, u.x, u.y, u.width, u.height, u.format, u.type, u.pixels);
    case GLS_FN_glTexSubImage3D: return f.glTexSubImage3D(u.target, u.level, u.x, u.y, u.z, u.width, u.height, u.depth, u.format, u.type, u.pixels);
    case GLS_FN_glTextureSubImage1D: return f.glTextureSubImage1D(u.texture, u.level, u.x, u.width, u.format, u.type, u.pixels);
    case GLS_FN_glTextureSubImage2D:
      return f.glTextureSubImage2D(u.texture, u.level, u.x, u.y, u.width, u.height, u.format, u.type, u.pixels);
    case GLS_FN_glTextureSubImage3D:
      return f.glTextureSubImage3D(u.texture, u.level, u.x, u.y, u.z, u.width, u.height, u.depth, u.format, u.type,
                                   u.pixels);
    case GLS_FN_glDrawPixels: return f.glDrawPixels(u.width, u.height, u.format, u.type, u.pixels);
    default: return;  // bitmaps and stipples always have a layout
  }
}

void upload(const Upload& u) {
  ContextState& s = st();
  if (s.binding(GL_PIXEL_UNPACK_BUFFER) != 0) {
    // The server reads the buffer: it needs the application's unpack state.
    sync_server_store(false, s.unpack);
    return send(u, uint64_t(reinterpret_cast<uintptr_t>(u.pixels)), 0, nullptr);
  }
  sync_server_store(false, kNormalStore);
  if (!u.pixels) return send(u, 0, 0, nullptr);  // allocation only (or a GL error)
  if (u.raw_bytes >= 0) return send(u, 0, u.raw_bytes, u.pixels);
  PixelStore app = for_dimensions(s.unpack, u.dimensions);
  auto from = pixel_layout(app, u.width, u.height, u.depth, u.format, u.type);
  auto to = pixel_layout(kNormalStore, u.width, u.height, u.depth, u.format, u.type);
  // Negative sizes: the server's GL raises the error and reads nothing. A format/type
  // this code cannot size is reported and goes to the next table as is.
  if (u.width < 0 || u.height < 0 || u.depth < 0) return send(u, 0, 0, nullptr);
  if (!from || !to) return call_unpacked(u);
  if (app == kNormalStore) return send(u, 0, int64_t(to->extent), u.pixels);
  std::vector<uint8_t> normal(to->extent);
  convert_pixels(static_cast<const uint8_t*>(u.pixels), *from, app, normal.data(), *to, kNormalStore);
  send(u, 0, int64_t(normal.size()), normal.data());
}

void GLAPIENTRY TexImage1D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLint border, GLenum format,
                           GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTexImage1D, OP_glTexImage1D, 1, target, level, ifmt};
  u.width = w, u.border = border, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY TexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLint border,
                           GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTexImage2D, OP_glTexImage2D, 2, target, level, ifmt};
  u.width = w, u.height = h, u.border = border, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY TexImage3D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLsizei d, GLint border,
                           GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTexImage3D, OP_glTexImage3D, 3, target, level, ifmt};
  u.width = w, u.height = h, u.depth = d, u.border = border, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY TexSubImage1D(GLenum target, GLint level, GLint x, GLsizei w, GLenum format, GLenum type,
                              const void* pixels) {
  Upload u{GLS_FN_glTexSubImage1D, OP_glTexSubImage1D, 1, target, level};
  u.x = x, u.width = w, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY TexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                              GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTexSubImage2D, OP_glTexSubImage2D, 2, target, level};
  u.x = x, u.y = y, u.width = w, u.height = h, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY TexSubImage3D(GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                              GLsizei d, GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTexSubImage3D, OP_glTexSubImage3D, 3, target, level};
  u.x = x, u.y = y, u.z = z, u.width = w, u.height = h, u.depth = d;
  u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
// The DSA forms: the same uploads, naming the texture instead of a target.
void GLAPIENTRY TextureSubImage1D(GLuint texture, GLint level, GLint x, GLsizei w, GLenum format, GLenum type,
                                  const void* pixels) {
  Upload u{GLS_FN_glTextureSubImage1D, OP_glTextureSubImage1D, 1, 0, level};
  u.x = x, u.width = w, u.format = format, u.type = type, u.pixels = pixels, u.texture = texture;
  upload(u);
}
void GLAPIENTRY TextureSubImage2D(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                  GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTextureSubImage2D, OP_glTextureSubImage2D, 2, 0, level};
  u.x = x, u.y = y, u.width = w, u.height = h, u.format = format, u.type = type, u.pixels = pixels;
  u.texture = texture;
  upload(u);
}
void GLAPIENTRY TextureSubImage3D(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                                  GLsizei d, GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glTextureSubImage3D, OP_glTextureSubImage3D, 3, 0, level};
  u.x = x, u.y = y, u.z = z, u.width = w, u.height = h, u.depth = d;
  u.format = format, u.type = type, u.pixels = pixels, u.texture = texture;
  upload(u);
}
void GLAPIENTRY DrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void* pixels) {
  Upload u{GLS_FN_glDrawPixels, OP_glDrawPixels, 2};
  u.width = w, u.height = h, u.format = format, u.type = type, u.pixels = pixels;
  upload(u);
}
void GLAPIENTRY Bitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                       const GLubyte* bitmap) {
  Upload u{GLS_FN_glBitmap, OP_glBitmap, 2};
  u.width = w, u.height = h, u.format = GL_COLOR_INDEX, u.type = GL_BITMAP;
  u.xorig = xorig, u.yorig = yorig, u.xmove = xmove, u.ymove = ymove, u.pixels = bitmap;
  upload(u);
}
void GLAPIENTRY PolygonStipple(const GLubyte* mask) {
  Upload u{GLS_FN_glPolygonStipple, OP_glPolygonStipple, 2};
  u.width = 32, u.height = 32, u.format = GL_COLOR_INDEX, u.type = GL_BITMAP, u.pixels = mask;
  upload(u);
}

// Compressed images: imageSize bytes, as given (the unpack state's compressed-block
// parameters are not applied: with them at their defaults, as here, GL ignores the rest).
void compressed(Upload u, GLsizei image_size, const void* data) {
  u.image_size = image_size, u.pixels = data, u.raw_bytes = image_size < 0 ? 0 : image_size;
  upload(u);
}
void GLAPIENTRY CompressedTexImage1D(GLenum target, GLint level, GLenum ifmt, GLsizei w, GLint border,
                                     GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexImage1D, OP_glCompressedTexImage1D, 1, target, level, GLint(ifmt)};
  u.width = w, u.border = border;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTexImage2D(GLenum target, GLint level, GLenum ifmt, GLsizei w, GLsizei h, GLint border,
                                     GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexImage2D, OP_glCompressedTexImage2D, 2, target, level, GLint(ifmt)};
  u.width = w, u.height = h, u.border = border;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTexImage3D(GLenum target, GLint level, GLenum ifmt, GLsizei w, GLsizei h, GLsizei d,
                                     GLint border, GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexImage3D, OP_glCompressedTexImage3D, 3, target, level, GLint(ifmt)};
  u.width = w, u.height = h, u.depth = d, u.border = border;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei w, GLenum format,
                                        GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexSubImage1D, OP_glCompressedTexSubImage1D, 1, target, level};
  u.x = x, u.width = w, u.format = format;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                        GLenum format, GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexSubImage2D, OP_glCompressedTexSubImage2D, 2, target, level};
  u.x = x, u.y = y, u.width = w, u.height = h, u.format = format;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTexSubImage3D(GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                        GLsizei h, GLsizei d, GLenum format, GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTexSubImage3D, OP_glCompressedTexSubImage3D, 3, target, level};
  u.x = x, u.y = y, u.z = z, u.width = w, u.height = h, u.depth = d, u.format = format;
  compressed(u, size, data);
}

void GLAPIENTRY CompressedTextureSubImage1D(GLuint texture, GLint level, GLint x, GLsizei w, GLenum format,
                                            GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTextureSubImage1D, OP_glCompressedTextureSubImage1D, 1, 0, level};
  u.x = x, u.width = w, u.format = format, u.texture = texture;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTextureSubImage2D(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                            GLenum format, GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTextureSubImage2D, OP_glCompressedTextureSubImage2D, 2, 0, level};
  u.x = x, u.y = y, u.width = w, u.height = h, u.format = format, u.texture = texture;
  compressed(u, size, data);
}
void GLAPIENTRY CompressedTextureSubImage3D(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                            GLsizei h, GLsizei d, GLenum format, GLsizei size, const void* data) {
  Upload u{GLS_FN_glCompressedTextureSubImage3D, OP_glCompressedTextureSubImage3D, 3, 0, level};
  u.x = x, u.y = y, u.z = z, u.width = w, u.height = h, u.depth = d, u.format = format, u.texture = texture;
  compressed(u, size, data);
}

// Pixel maps: mapsize values; only a bound unpack buffer matters.
void pixel_map(GlsFunctionId fn, uint32_t opcode, GLenum map, GLsizei size, GLenum type, uint32_t value_bytes,
               const void* values) {
  Upload u{fn, opcode, 1, map};
  u.width = size, u.type = type, u.pixels = values, u.raw_bytes = size > 0 ? int64_t(size) * value_bytes : 0;
  upload(u);
}
void GLAPIENTRY PixelMapfv(GLenum map, GLsizei size, const GLfloat* v) {
  pixel_map(GLS_FN_glPixelMapfv, OP_glPixelMapfv, map, size, GL_FLOAT, 4, v);
}
void GLAPIENTRY PixelMapuiv(GLenum map, GLsizei size, const GLuint* v) {
  pixel_map(GLS_FN_glPixelMapuiv, OP_glPixelMapuiv, map, size, GL_UNSIGNED_INT, 4, v);
}
void GLAPIENTRY PixelMapusv(GLenum map, GLsizei size, const GLushort* v) {
  pixel_map(GLS_FN_glPixelMapusv, OP_glPixelMapusv, map, size, GL_UNSIGNED_SHORT, 2, v);
}

}  // namespace

void fill_pixel_entries(GlsDispatch* d) {
  d->glPixelStorei = PixelStorei;
  d->glPixelStoref = PixelStoref;
  d->glTexImage1D = TexImage1D;
  d->glTexImage2D = TexImage2D;
  d->glTexImage3D = TexImage3D;
  d->glTexSubImage1D = TexSubImage1D;
  d->glTexSubImage2D = TexSubImage2D;
  d->glTexSubImage3D = TexSubImage3D;
  d->glDrawPixels = DrawPixels;
  d->glBitmap = Bitmap;
  d->glPolygonStipple = PolygonStipple;
  d->glCompressedTexImage1D = CompressedTexImage1D;
  d->glCompressedTexImage2D = CompressedTexImage2D;
  d->glCompressedTexImage3D = CompressedTexImage3D;
  d->glCompressedTexSubImage1D = CompressedTexSubImage1D;
  d->glCompressedTexSubImage2D = CompressedTexSubImage2D;
  d->glCompressedTexSubImage3D = CompressedTexSubImage3D;
  d->glTextureSubImage1D = TextureSubImage1D;
  d->glTextureSubImage2D = TextureSubImage2D;
  d->glTextureSubImage3D = TextureSubImage3D;
  d->glCompressedTextureSubImage1D = CompressedTextureSubImage1D;
  d->glCompressedTextureSubImage2D = CompressedTextureSubImage2D;
  d->glCompressedTextureSubImage3D = CompressedTextureSubImage3D;
  d->glPixelMapfv = PixelMapfv;
  d->glPixelMapuiv = PixelMapuiv;
  d->glPixelMapusv = PixelMapusv;
  // ARB/EXT spellings with the core signatures travel as the core command.
  d->glCompressedTexImage1DARB = CompressedTexImage1D;
  d->glCompressedTexImage2DARB = CompressedTexImage2D;
  d->glCompressedTexImage3DARB = CompressedTexImage3D;
  d->glCompressedTexSubImage1DARB = CompressedTexSubImage1D;
  d->glCompressedTexSubImage2DARB = CompressedTexSubImage2D;
  d->glCompressedTexSubImage3DARB = CompressedTexSubImage3D;
  d->glTexSubImage1DEXT = TexSubImage1D;
  d->glTexSubImage2DEXT = TexSubImage2D;
  d->glTexSubImage3DEXT = TexSubImage3D;
  d->glTexImage3DEXT = [](GLenum target, GLint level, GLenum ifmt, GLsizei w, GLsizei h, GLsizei dd, GLint border,
                          GLenum format, GLenum type, const void* pixels) {
    TexImage3D(target, level, GLint(ifmt), w, h, dd, border, format, type, pixels);
  };
}

}  // namespace gls::client_memory
