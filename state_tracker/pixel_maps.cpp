// The pixel maps (glPixelMap{fv,uiv,usv}, glGetPixelMap{fv,uiv,usv}, GL_PIXEL_MAP_*_SIZE),
// as Mesa 22.3's pixel.c checks, converts and stores them: one float per entry, the
// color maps clamped to [0, 1], GL_PIXEL_MAP_S_TO_S rounded, GL_PIXEL_MAP_I_TO_I as given.
// A call through a pixel unpack buffer reads values the tracker does not hold: that map
// (and the call's errors past the size checks) is left to GL until a later call without
// one. Mesa's glPopAttrib(GL_PIXEL_MODE_BIT) does not restore the maps (they are not in
// its gl_pixel_attrib), so the attribute stacks leave them alone too.
#include <cmath>
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

bool is_index_map(GLenum map) { return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S; }

// Mesa's UINT_TO_FLOAT (a double product) and USHORT_TO_FLOAT (float math).
GLfloat uint_to_float(GLuint u) { return GLfloat(double(u) * (1.0f / 4294967295.0)); }
GLfloat ushort_to_float(GLushort u) { return GLfloat(u) * (1.0f / 65535.0f); }

// A double to GLuint as Mesa's C cast compiles on x86-64: cvttsd2si to 64 bits, the low
// 32 bits kept; out of the int64 range (and NaN) the instruction gives 0x8000000000000000,
// whose low bits are 0. Without C++'s undefined behaviour out of range. Tested against
// OSMesa across the range (StatePixelMaps.IndexMapConvertsAsMesa): 2^31 as an index reads
// 0x80000000 (its product with 4294967295.0 is just below 2^63), 2^32 reads 0.
GLuint low_bits(double f) {
  constexpr double kTwo63 = 9223372036854775808.0;
  return f >= -kTwo63 && f < kTwo63 ? GLuint(uint64_t(int64_t(f))) : GLuint(0);
}

}  // namespace

void Context::pixel_map(GLenum map, GLsizei mapsize, PixelMapForm form, const void* values) {
  if (mapsize < 1 || mapsize > std::min(limits_.max_pixel_map_table, kMaxPixelMapTable)) return error(GL_INVALID_VALUE);
  // Mesa's power-of-two check covers GL_PIXEL_MAP_S_TO_S..GL_PIXEL_MAP_I_TO_A: not I_TO_I.
  if (map >= GL_PIXEL_MAP_S_TO_S && map <= GL_PIXEL_MAP_I_TO_A && (mapsize & (mapsize - 1)) != 0)
    return error(GL_INVALID_VALUE);
  attrib_group_set(GL_PIXEL_MODE_BIT);  // Mesa's FLUSH_VERTICES(ctx, _NEW_PIXEL, GL_PIXEL_MODE_BIT)
  const bool valid_map = map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A;
  GLuint unpack_buffer = v.pixel_unpack_buffer_binding[0];
  if (unpack_buffer != 0) {
    // Bounds and mapping of the buffer, then the map: GL's (the values are the buffer's).
    ++pixel_map_calls_left_to_gl_;
    if (valid_map) pixel_maps_[map - GL_PIXEL_MAP_I_TO_I].known = false;
    return;
  }
  if (!valid_map) return error(GL_INVALID_ENUM);
  PixelMap& m = pixel_maps_[map - GL_PIXEL_MAP_I_TO_I];
  m.size = mapsize;
  m.known = true;
  for (GLsizei i = 0; i < mapsize; ++i) {
    GLfloat f = 0;
    switch (form) {
      case PixelMapForm::f: f = static_cast<const GLfloat*>(values)[i]; break;
      case PixelMapForm::ui: {
        const GLuint u = static_cast<const GLuint*>(values)[i];
        f = is_index_map(map) ? GLfloat(u) : uint_to_float(u);
        break;
      }
      case PixelMapForm::us: {
        const GLushort u = static_cast<const GLushort*>(values)[i];
        f = is_index_map(map) ? GLfloat(u) : ushort_to_float(u);
        break;
      }
    }
    if (map == GL_PIXEL_MAP_S_TO_S) f = std::round(f);
    else if (map != GL_PIXEL_MAP_I_TO_I) f = clamp01(f);
    m.values[size_t(i)] = f;
  }
}

const PixelMap* Context::pixel_map_for_query(GLenum map) const {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  return &pixel_maps_[map - GL_PIXEL_MAP_I_TO_I];
}

bool Context::get_pixel_mapfv(GLenum map, GLfloat* out) const {
  if (v.pixel_pack_buffer_binding[0] != 0) return false;
  const PixelMap* m = pixel_map_for_query(map);
  if (m && !m->known) return false;
  if (m) std::copy_n(m->values.begin(), m->size, out);
  return true;
}

// Mesa: GL_PIXEL_MAP_S_TO_S's floats copied bit for bit (a memcpy of the stored map,
// tested: 1.0 reads 0x3f800000), the others through FLOAT_TO_UINT (a product with
// 4294967295.0, no clamp: an index map's values wrap).
bool Context::get_pixel_mapuiv(GLenum map, GLuint* out) const {
  if (v.pixel_pack_buffer_binding[0] != 0) return false;
  const PixelMap* m = pixel_map_for_query(map);
  if (m && !m->known) return false;
  for (GLint i = 0; m && i < m->size; ++i) {
    if (map == GL_PIXEL_MAP_S_TO_S) {
      std::memcpy(&out[i], &m->values[size_t(i)], sizeof(GLuint));
      continue;
    }
    out[i] = low_bits(double(m->values[size_t(i)]) * 4294967295.0);
  }
  return true;
}

// Mesa: the index maps clamped to [0, 65535] and cast, the others CLAMPED_FLOAT_TO_USHORT
// (the product rounded to even).
bool Context::get_pixel_mapusv(GLenum map, GLushort* out) const {
  if (v.pixel_pack_buffer_binding[0] != 0) return false;
  const PixelMap* m = pixel_map_for_query(map);
  if (m && !m->known) return false;
  for (GLint i = 0; m && i < m->size; ++i) {
    const GLfloat f = m->values[size_t(i)];
    // (Mesa's CLAMP lets NaN through, and its cast reads 0: the low bits of cvttss2si's 0x80000000.)
    if (is_index_map(map)) out[i] = std::isnan(f) ? GLushort(0) : GLushort(std::clamp(f, 0.0f, 65535.0f));
    else out[i] = GLushort(std::lrint(f * 65535.0f));
  }
  return true;
}

}  // namespace gls::state
