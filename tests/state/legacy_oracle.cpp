// The render mode, selection/feedback buffers, name stack, pixel maps (and the client
// array enables' queries; their calls are generated: random_calls.inc) in the random
// differential (render_modes.cpp, pixel_maps.cpp): random_call mixes one of these calls in
// now and then, weighted so that sequences enter GL_SELECT (a selection buffer first, half
// the time) and push runs of names (past GL_MAX_NAME_STACK_DEPTH now and then); pixel maps
// of every map with sizes around the powers of two and the table limit, through all three
// forms. After each sequence compare_legacy_state reads every pname of kLegacyPnames
// through the five glGet*v and every map through glGetPixelMap{fv,uiv,usv} from both
// sides; reset_legacy_state brings Mesa back to the defaults (a fresh tracker's).
#include "state_oracle.h"

namespace gls::state::test {
namespace {

// The application's buffers Mesa keeps (it writes them only for primitives drawn in
// GL_SELECT/GL_FEEDBACK, which the random calls never draw): static, to outlive them.
GLuint selection_buffer[64];
GLfloat feedback_buffer[64];

GLsizei random_buffer_size(RandomArgs& r) {
  switch (r.below(6)) {
    case 0: return GLsizei(r.integer(-2, 1));
    case 1: return 64;
    default: return GLsizei(r.integer(1, 64));
  }
}

GLenum random_map(RandomArgs& r) {
  if (r.below(12) == 0) return GLenum(r.integer(GL_PIXEL_MAP_I_TO_I - 2, GL_PIXEL_MAP_A_TO_A + 2));
  return GLenum(GL_PIXEL_MAP_I_TO_I + r.below(kPixelMapCount));
}

GLsizei random_map_size(RandomArgs& r) {
  static const GLsizei kSizes[] = {-1, 0, 1, 2, 3, 4, 5, 8, 16, 31, 32, 64, 100, 128, 255, 256, 257};
  return kSizes[r.below(int(std::size(kSizes)))];
}

void random_pixel_map(RandomArgs& r, const GlsDispatch* table) {
  const GLenum map = random_map(r);
  const GLsizei size = random_map_size(r);
  // Values for every size GL may take, whatever `size` is (ASan: Mesa read past an array of
  // clamp(size) values).
  const size_t n = size_t(kMaxPixelMapTable) * 2;
  switch (r.below(3)) {
    case 0: {
      std::vector<GLfloat> values(n);
      for (auto& x : values) x = GLfloat(r.below(3) == 0 ? r.real(-300, 300) : r.real(-0.5, 1.5));
      r.log("glPixelMapfv", {r.show(map), r.show(GLint(size)), values.empty() ? "{}" : r.show(values[0]) + "..."});
      table->glPixelMapfv(map, size, values.data());
      return;
    }
    case 1: {
      std::vector<GLuint> values(n);
      for (auto& x : values) x = GLuint(r.below(3) == 0 ? r.integer(0, 300) : r.integer(0, 4294967295LL));
      r.log("glPixelMapuiv", {r.show(map), r.show(GLint(size)), values.empty() ? "{}" : r.show(GLenum(values[0])) + "..."});
      table->glPixelMapuiv(map, size, values.data());
      return;
    }
    default: {
      std::vector<GLushort> values(n);
      for (auto& x : values) x = GLushort(r.integer(0, 65535));
      r.log("glPixelMapusv", {r.show(map), r.show(GLint(size)), values.empty() ? "{}" : r.show(values[0]) + "..."});
      table->glPixelMapusv(map, size, values.data());
    }
  }
}

void random_render_mode(RandomArgs& r, const GlsDispatch* table) {
  const int roll = r.below(20);
  const GLenum mode = roll < 10 ? GL_SELECT : roll < 15 ? GL_RENDER : roll < 18 ? GL_FEEDBACK : r.enum_of({GL_RENDER});
  if (mode == GL_SELECT && r.below(2)) {
    const GLsizei size = random_buffer_size(r);
    r.log("glSelectBuffer", {r.show(GLint(size)), "selection_buffer"});
    table->glSelectBuffer(size, selection_buffer);
  }
  r.log("glRenderMode", {r.show(mode)});
  table->glRenderMode(mode);
}

void random_name_stack_call(RandomArgs& r, const GlsDispatch* table) {
  switch (r.below(5)) {
    case 0: case 1: {  // a run of pushes (the first error is kept, on both sides)
      const int run = r.below(8) == 0 ? int(r.integer(20, 70)) : 1 + r.below(4);
      for (int i = 0; i < run; ++i) {
        const GLuint name = GLuint(r.integer(0, 1000));
        r.log("glPushName", {r.show(GLenum(name))});
        table->glPushName(name);
      }
      return;
    }
    case 2: r.log("glPopName", {}); table->glPopName(); return;
    case 3: {
      const GLuint name = GLuint(r.integer(0, 1000));
      r.log("glLoadName", {r.show(GLenum(name))});
      table->glLoadName(name);
      return;
    }
    default: r.log("glInitNames", {}); table->glInitNames();
  }
}

}  // namespace

void random_legacy_call(RandomArgs& r, const GlsDispatch* table) {
  switch (r.below(12)) {
    case 0: {
      const GLsizei size = random_buffer_size(r);
      r.log("glSelectBuffer", {r.show(GLint(size)), "selection_buffer"});
      table->glSelectBuffer(size, selection_buffer);
      return;
    }
    case 1: {
      const GLsizei size = random_buffer_size(r);
      const GLenum type = r.enum_of({GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE});
      GLfloat* buffer = r.below(10) == 0 ? nullptr : feedback_buffer;
      r.log("glFeedbackBuffer", {r.show(GLint(size)), r.show(type), buffer ? "feedback_buffer" : "nullptr"});
      table->glFeedbackBuffer(size, type, buffer);
      return;
    }
    case 2: case 3: return random_render_mode(r, table);
    case 4: case 5: case 6: case 7: return random_name_stack_call(r, table);
    default: return random_pixel_map(r, table);
  }
}

std::string compare_legacy_state(const GlsDispatch& gl, const Context& t, long* maps_forwarded) {
  std::string out;
  for (size_t k = 0; k < kLegacyPnameCount; ++k) {
    const LegacyPname& p = kLegacyPnames[k];
    const bool map_size = p.pname >= GL_PIXEL_MAP_I_TO_I_SIZE && p.pname <= GL_PIXEL_MAP_A_TO_A_SIZE;
    double unused = 0;
    if (map_size && !t.legacy_query(p.pname, &unused)) {  // a map left to GL (an unpack buffer's values)
      ++*maps_forwarded;
      continue;
    }
    const std::string n = p.name;
    compare_answer<GLint>(gl, t, "glGetIntegerv(" + n + ")", -7, [&](GLint* v) { gl.glGetIntegerv(p.pname, v); },
                          [&](GLint* v) { return t.get_integerv(p.pname, v); }, out);
    compare_answer<GLint64>(gl, t, "glGetInteger64v(" + n + ")", -7, [&](GLint64* v) { gl.glGetInteger64v(p.pname, v); },
                            [&](GLint64* v) { return t.get_integer64v(p.pname, v); }, out);
    compare_answer<GLfloat>(gl, t, "glGetFloatv(" + n + ")", -7, [&](GLfloat* v) { gl.glGetFloatv(p.pname, v); },
                            [&](GLfloat* v) { return t.get_floatv(p.pname, v); }, out);
    compare_answer<GLdouble>(gl, t, "glGetDoublev(" + n + ")", -7, [&](GLdouble* v) { gl.glGetDoublev(p.pname, v); },
                             [&](GLdouble* v) { return t.get_doublev(p.pname, v); }, out);
    compare_answer<GLboolean>(gl, t, "glGetBooleanv(" + n + ")", 7, [&](GLboolean* v) { gl.glGetBooleanv(p.pname, v); },
                              [&](GLboolean* v) { return t.get_booleanv(p.pname, v); }, out);
    GLboolean mine = 7;
    if (t.is_enabled(p.pname, &mine)) {  // the client array caps
      const GLboolean real = gl.glIsEnabled(p.pname);
      if (real != mine) out += "glIsEnabled(" + n + "): mesa " + std::to_string(real) + " tracker " + std::to_string(mine) + "\n";
    }
  }
  out += compare_legacy_pointers(gl, t);
  // Every map (and two that are none) through the three forms: values, what was written
  // past the map's size (nothing), errors.
  for (GLenum map = GL_PIXEL_MAP_I_TO_I - 1; map <= GL_PIXEL_MAP_A_TO_A + 1 && out.size() < 2000; ++map) {
    const auto compare_form = [&](const char* form, auto unwritten, auto real, auto mine) {
      using T = decltype(unwritten);
      std::vector<T> r(kMaxPixelMapTable + 1, unwritten), m(kMaxPixelMapTable + 1, unwritten);
      real(r.data());
      if (!mine(m.data())) {
        gl.glGetError();
        ++*maps_forwarded;
        return;
      }
      const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
      const std::string what = std::string("glGetPixelMap") + form + "(" + std::to_string(map) + ")";
      for (size_t i = 0; i < r.size(); ++i)
        if (r[i] != m[i] && !(std::isnan(double(r[i])) && std::isnan(double(m[i])))) {
          out += what + "[" + std::to_string(i) + "]: mesa " + std::to_string(r[i]) + " tracker " + std::to_string(m[i]) + "\n";
          break;
        }
      if (real_error != mine_error)
        out += what + ": mesa raised " + std::to_string(real_error) + ", tracker " + std::to_string(mine_error) + "\n";
    };
    compare_form("fv", GLfloat(-7), [&](GLfloat* v) { gl.glGetPixelMapfv(map, v); },
                 [&](GLfloat* v) { return t.get_pixel_mapfv(map, v); });
    compare_form("uiv", GLuint(0x7f7f7f7f), [&](GLuint* v) { gl.glGetPixelMapuiv(map, v); },
                 [&](GLuint* v) { return t.get_pixel_mapuiv(map, v); });
    compare_form("usv", GLushort(0x7f7f), [&](GLushort* v) { gl.glGetPixelMapusv(map, v); },
                 [&](GLushort* v) { return t.get_pixel_mapusv(map, v); });
  }
  return out;
}

void reset_legacy_state(const GlsDispatch& gl) {
  // The default VAO's client arrays (bound now): off, every texture coordinate set.
  for (GLenum cap : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY,
                     GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY})
    gl.glDisableClientState(cap);
  for (GLenum unit = GL_TEXTURE0; unit < GL_TEXTURE8; ++unit) {
    gl.glClientActiveTexture(unit);
    gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  gl.glClientActiveTexture(GL_TEXTURE0);
  gl.glRenderMode(GL_RENDER);
  gl.glInitNames();
  gl.glSelectBuffer(0, nullptr);  // (null: a fresh tracker's glGetPointerv answers)
  gl.glFeedbackBuffer(0, GL_2D, nullptr);
  const GLfloat zero = 0;
  for (GLenum map = GL_PIXEL_MAP_I_TO_I; map <= GL_PIXEL_MAP_A_TO_A; ++map) gl.glPixelMapfv(map, 1, &zero);
}

}  // namespace gls::state::test
