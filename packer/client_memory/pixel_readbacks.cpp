#include "glstream/pixel_readbacks.h"

#include <algorithm>
#include <climits>

#include "glstream/pixel_layout.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

using namespace gls::wire;

bool is_robust_readback(uint32_t op) {
  switch (op) {
    case OP_glReadnPixels: case OP_glGetnTexImage: case OP_glGetTextureImage: case OP_glGetTextureSubImage:
    case OP_glGetnCompressedTexImage: case OP_glGetCompressedTextureImage: case OP_glGetCompressedTextureSubImage:
    case OP_glGetnPolygonStipple: case OP_glGetnPixelMapfv: case OP_glGetnPixelMapuiv: case OP_glGetnPixelMapusv:
    case OP_glGetnMapiv: case OP_glGetnMapfv: case OP_glGetnMapdv:
      return true;
    default:
      return false;
  }
}

bool is_map_readback(uint32_t op) {
  switch (op) {
    case OP_glGetMapiv: case OP_glGetMapfv: case OP_glGetMapdv: case OP_glGetnMapiv: case OP_glGetnMapfv:
    case OP_glGetnMapdv:
      return true;
    default:
      return false;
  }
}

bool is_level_readback(uint32_t op) {
  switch (op) {
    case OP_glGetTexImage: case OP_glGetnTexImage: case OP_glGetTextureImage: case OP_glGetCompressedTexImage:
    case OP_glGetnCompressedTexImage: case OP_glGetCompressedTextureImage:
      return true;
    default:
      return false;
  }
}

bool is_compressed_readback(uint32_t op) {
  switch (op) {
    case OP_glGetCompressedTexImage: case OP_glGetnCompressedTexImage: case OP_glGetCompressedTextureImage:
    case OP_glGetCompressedTextureSubImage:
      return true;
    default:
      return false;
  }
}

bool is_readback(uint32_t op) {
  switch (op) {
    case OP_glReadPixels: case OP_glGetTexImage: case OP_glGetPolygonStipple: case OP_glGetPixelMapfv:
    case OP_glGetPixelMapuiv: case OP_glGetPixelMapusv:
      return true;
    default:
      return is_robust_readback(op) || is_map_readback(op) || is_level_readback(op) ||
             is_compressed_readback(op);
  }
}

namespace {

GLint level_parameter(const GlsDispatch& state, const PixelRead& r, GLenum pname) {
  GLint v = 0;
  if (r.texture) state.glGetTextureLevelParameteriv(r.texture, r.level, pname, &v);
  else state.glGetTexLevelParameteriv(r.target, r.level, pname, &v);
  return v;
}

// glGetCompressed*TexImage: the level's compressed size (0 when it is not compressed:
// GL then raises the error and writes nothing).
int64_t compressed_level_bytes(const GlsDispatch& state, const PixelRead& r) {
  if (!level_parameter(state, r, GL_TEXTURE_COMPRESSED)) return 0;
  return std::max(level_parameter(state, r, GL_TEXTURE_COMPRESSED_IMAGE_SIZE), 0);
}

// Block width, height and bytes of a compressed internal format; false for one this
// code does not know (the call is then reported, never sized by a guess). A table, not
// glGetInternalformativ(GL_TEXTURE_COMPRESSED_BLOCK_*): Mesa 22.3 answers 2x2 for DXT1.
bool compressed_block(GLenum format, GLint* w, GLint* h, GLint* bytes) {
  *w = 4, *h = 4;
  switch (format) {
    case GL_COMPRESSED_RGB_S3TC_DXT1_EXT: case GL_COMPRESSED_RGBA_S3TC_DXT1_EXT:
    case GL_COMPRESSED_SRGB_S3TC_DXT1_EXT: case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT:
    case GL_COMPRESSED_RED_RGTC1: case GL_COMPRESSED_SIGNED_RED_RGTC1:
    case GL_COMPRESSED_RGB8_ETC2: case GL_COMPRESSED_SRGB8_ETC2: case GL_ETC1_RGB8_OES:
    case GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2: case GL_COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2:
    case GL_COMPRESSED_R11_EAC: case GL_COMPRESSED_SIGNED_R11_EAC:
      *bytes = 8;
      return true;
    case GL_COMPRESSED_RGBA_S3TC_DXT3_EXT: case GL_COMPRESSED_RGBA_S3TC_DXT5_EXT:
    case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT: case GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT:
    case GL_COMPRESSED_RG_RGTC2: case GL_COMPRESSED_SIGNED_RG_RGTC2:
    case GL_COMPRESSED_RGBA_BPTC_UNORM: case GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM:
    case GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT: case GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT:
    case GL_COMPRESSED_RGBA8_ETC2_EAC: case GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC:
    case GL_COMPRESSED_RG11_EAC: case GL_COMPRESSED_SIGNED_RG11_EAC:
      *bytes = 16;
      return true;
    default:
      return false;
  }
}

// glGetCompressedTextureSubImage: whole blocks of the level's format, tightly packed (the
// pack store's compressed-block parameters at their defaults, as this code keeps them).
int64_t compressed_region_bytes(const GlsDispatch& state, const PixelRead& r) {
  if (r.width < 0 || r.height < 0 || r.depth < 0) return 0;  // GL: INVALID_VALUE
  if (r.target == 0) return 0;  // a texture without a target: GL refuses the call
  if (!level_parameter(state, r, GL_TEXTURE_COMPRESSED)) return 0;
  GLint bw = 0, bh = 0, bytes = 0;
  if (!compressed_block(GLenum(level_parameter(state, r, GL_TEXTURE_INTERNAL_FORMAT)), &bw, &bh, &bytes)) return -1;
  // Blocks a side fit in 31 bits, block bytes in 5: the product needs checking.
  const int64_t blocks_x = (int64_t(r.width) + bw - 1) / bw, blocks_y = (int64_t(r.height) + bh - 1) / bh;
  int64_t total = 0;
  if (__builtin_mul_overflow(blocks_x, blocks_y, &total) || __builtin_mul_overflow(total, int64_t(r.depth), &total) ||
      __builtin_mul_overflow(total, int64_t(bytes), &total))
    return -1;
  return total;
}

// glGetMap*v: the values for (target, query); 0 for no map (GL: INVALID_ENUM).
int64_t map_values(const GlsDispatch& state, GLenum target, GLenum query) {
  const bool two_d = target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4;
  int k = 0;
  switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: k = 1; break;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: k = 2; break;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: k = 3; break;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: k = 4; break;
    default: return 0;
  }
  if (query == GL_ORDER) return two_d ? 2 : 1;
  if (query == GL_DOMAIN) return two_d ? 4 : 2;
  if (query != GL_COEFF) return 0;
  GLint order[2] = {0, 1};
  state.glGetMapiv(target, GL_ORDER, order);
  if (!two_d) order[1] = 1;
  return order[0] > 0 && order[1] > 0 ? int64_t(order[0]) * order[1] * k : 0;
}

// A size GL cannot write is no error of the transfer: GL raises its own and writes nothing.
int64_t image_bytes(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type) {
  if (w < 0 || h < 0 || d < 0) return 0;
  return normal_size(w, h, d, format, type);
}

}  // namespace

void level_extent(const GlsDispatch& state, const PixelRead& r, GLsizei* width, GLsizei* height, GLsizei* depth) {
  *width = *height = *depth = 0;
  if (r.texture && r.target == 0) return;  // a texture without a target: GL refuses the call
  *width = std::max(level_parameter(state, r, GL_TEXTURE_WIDTH), 0);
  *height = std::max(level_parameter(state, r, GL_TEXTURE_HEIGHT), 0);
  *depth = std::max(level_parameter(state, r, GL_TEXTURE_DEPTH), 0);
  // glGetTextureImage reads a cube map's six faces, one image each (glGetTexImage names one face).
  if (r.texture && r.target == GL_TEXTURE_CUBE_MAP) *depth = *depth ? 6 : 0;
}

int64_t readback_bytes(const GlsDispatch& state, const PixelRead& r) {
  switch (r.opcode) {
    case OP_glReadPixels: case OP_glReadnPixels: return image_bytes(r.width, r.height, 1, r.format, r.type);
    case OP_glGetTextureSubImage: return image_bytes(r.width, r.height, r.depth, r.format, r.type);
    case OP_glGetTexImage: case OP_glGetnTexImage: case OP_glGetTextureImage: {
      GLsizei w = 0, h = 0, d = 0;
      level_extent(state, r, &w, &h, &d);
      return image_bytes(w, h, d, r.format, r.type);
    }
    case OP_glGetCompressedTexImage: case OP_glGetnCompressedTexImage: case OP_glGetCompressedTextureImage:
      return compressed_level_bytes(state, r);
    case OP_glGetCompressedTextureSubImage: return compressed_region_bytes(state, r);
    case OP_glGetPolygonStipple: case OP_glGetnPolygonStipple:
      return normal_size(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
    case OP_glGetPixelMapfv: case OP_glGetPixelMapuiv: case OP_glGetnPixelMapfv: case OP_glGetnPixelMapuiv:
    case OP_glGetPixelMapusv: case OP_glGetnPixelMapusv: {
      // GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A have their sizes 0x40 above them.
      if (r.target < GL_PIXEL_MAP_I_TO_I || r.target > GL_PIXEL_MAP_A_TO_A) return 0;
      GLint n = 0;
      state.glGetIntegerv(r.target - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &n);
      return int64_t(std::max(n, 0)) * (r.opcode == OP_glGetPixelMapusv || r.opcode == OP_glGetnPixelMapusv ? 2 : 4);
    }
    case OP_glGetMapiv: case OP_glGetMapfv: case OP_glGetnMapiv: case OP_glGetnMapfv:
      return map_values(state, r.target, r.format) * 4;
    case OP_glGetMapdv: case OP_glGetnMapdv: return map_values(state, r.target, r.format) * 8;
    default: return -1;
  }
}

GLsizei normal_buf_size(const PixelRead& r, int64_t need, bool fits) {
  // 0, not "need - 1": Mesa checks a transfer's end as the last pixel's first byte + 1, so
  // a bufSize a few bytes short of the data passes its check, and GL would write `need`
  // bytes into a reply that has none.
  if (!fits && need > 0) return 0;
  return GLsizei(std::min<int64_t>(need, INT32_MAX));
}

bool call_readback(const GlsDispatch& gl, const PixelRead& r, GLsizei b, void* p) {
  auto* ub = static_cast<GLubyte*>(p);
  auto* f = static_cast<GLfloat*>(p);
  auto* ui = static_cast<GLuint*>(p);
  auto* us = static_cast<GLushort*>(p);
  auto* i = static_cast<GLint*>(p);
  auto* d = static_cast<GLdouble*>(p);
  switch (r.opcode) {
    case OP_glReadPixels: gl.glReadPixels(r.x, r.y, r.width, r.height, r.format, r.type, p); break;
    case OP_glReadnPixels: gl.glReadnPixels(r.x, r.y, r.width, r.height, r.format, r.type, b, p); break;
    case OP_glGetTexImage: gl.glGetTexImage(r.target, r.level, r.format, r.type, p); break;
    case OP_glGetnTexImage: gl.glGetnTexImage(r.target, r.level, r.format, r.type, b, p); break;
    case OP_glGetTextureImage: gl.glGetTextureImage(r.texture, r.level, r.format, r.type, b, p); break;
    case OP_glGetTextureSubImage:
      gl.glGetTextureSubImage(r.texture, r.level, r.x, r.y, r.z, r.width, r.height, r.depth, r.format, r.type, b, p);
      break;
    case OP_glGetCompressedTexImage: gl.glGetCompressedTexImage(r.target, r.level, p); break;
    case OP_glGetnCompressedTexImage: gl.glGetnCompressedTexImage(r.target, r.level, b, p); break;
    case OP_glGetCompressedTextureImage: gl.glGetCompressedTextureImage(r.texture, r.level, b, p); break;
    case OP_glGetCompressedTextureSubImage:
      gl.glGetCompressedTextureSubImage(r.texture, r.level, r.x, r.y, r.z, r.width, r.height, r.depth, b, p);
      break;
    case OP_glGetPolygonStipple: gl.glGetPolygonStipple(ub); break;
    case OP_glGetnPolygonStipple: gl.glGetnPolygonStipple(b, ub); break;
    case OP_glGetPixelMapfv: gl.glGetPixelMapfv(r.target, f); break;
    case OP_glGetPixelMapuiv: gl.glGetPixelMapuiv(r.target, ui); break;
    case OP_glGetPixelMapusv: gl.glGetPixelMapusv(r.target, us); break;
    case OP_glGetnPixelMapfv: gl.glGetnPixelMapfv(r.target, b, f); break;
    case OP_glGetnPixelMapuiv: gl.glGetnPixelMapuiv(r.target, b, ui); break;
    case OP_glGetnPixelMapusv: gl.glGetnPixelMapusv(r.target, b, us); break;
    case OP_glGetMapiv: gl.glGetMapiv(r.target, r.format, i); break;
    case OP_glGetMapfv: gl.glGetMapfv(r.target, r.format, f); break;
    case OP_glGetMapdv: gl.glGetMapdv(r.target, r.format, d); break;
    case OP_glGetnMapiv: gl.glGetnMapiv(r.target, r.format, b, i); break;
    case OP_glGetnMapfv: gl.glGetnMapfv(r.target, r.format, b, f); break;
    case OP_glGetnMapdv: gl.glGetnMapdv(r.target, r.format, b, d); break;
    default: return false;
  }
  return true;
}

}  // namespace gls::client_memory
