#include "state_oracle.h"

#include <cmath>
#include <cstring>

namespace gls::state::test {
namespace {
#include "glstream/state/random_calls.inc"

GLuint make_program(const GlsDispatch& gl) {
  const char* vs = "void main() { gl_Position = gl_Vertex; }";
  const char* fs = "void main() { gl_FragColor = vec4(1.0); }";
  GLuint p = gl.glCreateProgram();
  for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, vs}, std::pair{GL_FRAGMENT_SHADER, fs}}) {
    GLuint s = gl.glCreateShader(type);
    gl.glShaderSource(s, 1, &src, nullptr);
    gl.glCompileShader(s);
    gl.glAttachShader(p, s);
  }
  gl.glLinkProgram(p);
  GLint ok = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &ok);
  return ok ? p : 0;
}

template <typename T>
bool same(T a, T b) {
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(a) && std::isnan(b)) return true;
  }
  return a == b;
}

template <typename T>
std::string show_values(const T* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + std::to_string(v[i]);
  return s;
}

// `what()` names the query for a failure: "glGetIntegerv(GL_X" or "glGetIntegeri_v(GL_X, 2".
template <typename T, typename What, typename Real, typename Mine>
void compare_one(What what, const FieldInfo& f, Real real, Mine mine, std::string& out) {
  T r[16], m[16];
  for (int i = 0; i < 16; ++i) r[i] = m[i] = T(99);  // both must write, or neither (Mesa 22's i_v gaps)
  real(f.pname, r);
  if (!mine(f.pname, m)) {
    out += what() + "): tracker does not answer\n";
    return;
  }
  for (int i = 0; i < f.count; ++i) {
    if (!same(r[i], m[i])) {
      out += what() + "): mesa [" + show_values(r, f.count) + "] tracker [" + show_values(m, f.count) + "]\n";
      return;
    }
  }
}

// Matrices: the tracker redoes GL's float math, in Mesa's order but not always with its
// rounding (its SSE paths, x*x precomputed), so values agree within a tolerance scaled
// by the matrix's largest element (long products grow, cancellation leaves small
// elements with the big ones' absolute error). glGetIntegerv maps matrices as
// normalized values (Mesa's FLOAT_TO_INT): compared through the same tolerance, and
// where an element lies at +-1 or 0 (its integer or boolean form jumps) either side is
// accepted.
template <typename T, typename What, typename Real>
void compare_approx(What what, const FieldInfo& f, const double* mine_exact, Real real, const T* mine,
                    std::string& out) {
  T r[16];
  for (int i = 0; i < 16; ++i) r[i] = T(99);
  real(f.pname, r);
  double scale = 1.0;
  for (int i = 0; i < f.count; ++i) scale = std::max(scale, std::fabs(mine_exact[i]));
  const double tolerance = 1e-4 * scale;
  for (int i = 0; i < f.count; ++i) {
    const double x = mine_exact[i];
    bool close;
    if constexpr (std::is_same_v<T, GLboolean>) {
      close = r[i] == mine[i] || std::fabs(x) <= tolerance;
    } else if constexpr (std::is_integral_v<T>) {
      const double unit = std::is_same_v<T, GLint64> ? 9223372036854775807.0 : 2147483647.0;
      close = std::fabs(double(r[i]) / unit - double(mine[i]) / unit) <= tolerance ||
              std::fabs(std::fabs(x) - 1.0) <= tolerance;
    } else {
      close = std::fabs(double(r[i]) - double(mine[i])) <= tolerance;
    }
    if (!close) {
      out += what() + "): mesa [" + show_values(r, f.count) + "] tracker [" + show_values(mine, f.count) +
             "] beyond the tolerance " + std::to_string(tolerance) + "\n";
      return;
    }
  }
}

template <typename T, typename Get>
void mine_values(Get get, GLenum pname, T* out) {
  for (int i = 0; i < 16; ++i) out[i] = T(99);
  get(pname, out);
}

void compare_matrix(const GlsDispatch& gl, const Context& t, const FieldInfo& f, std::string& out) {
  double exact[16];
  if (!t.get_doublev(f.pname, exact)) {
    out += std::string(f.pname_name) + ": tracker does not answer\n";
    return;
  }
  const auto name = [&f](const char* getter) { return [&f, getter] { return getter + std::string(f.pname_name); }; };
  GLboolean b[16];
  GLint i[16];
  GLint64 l[16];
  GLfloat fl[16];
  GLdouble db[16];
  mine_values<GLboolean>([&](GLenum p, GLboolean* v) { t.get_booleanv(p, v); }, f.pname, b);
  mine_values<GLint>([&](GLenum p, GLint* v) { t.get_integerv(p, v); }, f.pname, i);
  mine_values<GLint64>([&](GLenum p, GLint64* v) { t.get_integer64v(p, v); }, f.pname, l);
  mine_values<GLfloat>([&](GLenum p, GLfloat* v) { t.get_floatv(p, v); }, f.pname, fl);
  mine_values<GLdouble>([&](GLenum p, GLdouble* v) { t.get_doublev(p, v); }, f.pname, db);
  compare_approx<GLboolean>(name("glGetBooleanv("), f, exact, gl.glGetBooleanv, b, out);
  compare_approx<GLint>(name("glGetIntegerv("), f, exact, gl.glGetIntegerv, i, out);
  compare_approx<GLint64>(name("glGetInteger64v("), f, exact, gl.glGetInteger64v, l, out);
  compare_approx<GLfloat>(name("glGetFloatv("), f, exact, gl.glGetFloatv, fl, out);
  compare_approx<GLdouble>(name("glGetDoublev("), f, exact, gl.glGetDoublev, db, out);
}

template <typename What>
void compare_errors(const GlsDispatch& gl, const Context& t, What what, std::string& out) {
  const GLenum e = gl.glGetError(), mine_error = t.get_error();
  if (e != mine_error)
    out += "reading " + what() + ": mesa raised " + std::to_string(e) + ", tracker " + std::to_string(mine_error) +
           "\n";
}

// The indices of a per-index field that the random calls reach (they draw indices up to
// 20), the last one, and the first past the implementation's count (GL_INVALID_VALUE),
// through the five glGet*i_v and glIsEnabledi.
void compare_indexed(const GlsDispatch& gl, const Context& t, const FieldInfo& f, std::string& out) {
  constexpr GLuint kIndicesReached = 24;
  const GLuint count = t.unit_limit(f.unit_kind);
  const auto next = [&](GLuint i) { return i + 1 == kIndicesReached && count > i + 2 ? count - 1 : i + 1; };
  for (GLuint i = 0; i <= count && out.size() < 2000; i = next(i)) {
    const auto at = [&] { return std::string(f.pname_name) + ", " + std::to_string(i); };
    const auto named = [&](const char* getter) { return [&, getter] { return getter + at(); }; };
    if (f.indexed == 1) {
      compare_one<GLboolean>(named("glGetBooleani_v("), f, [&](GLenum p, GLboolean* v) { gl.glGetBooleani_v(p, i, v); },
                             [&](GLenum p, GLboolean* v) { return t.get_booleani_v(p, i, v); }, out);
      compare_one<GLint>(named("glGetIntegeri_v("), f, [&](GLenum p, GLint* v) { gl.glGetIntegeri_v(p, i, v); },
                         [&](GLenum p, GLint* v) { return t.get_integeri_v(p, i, v); }, out);
      compare_one<GLint64>(named("glGetInteger64i_v("), f, [&](GLenum p, GLint64* v) { gl.glGetInteger64i_v(p, i, v); },
                           [&](GLenum p, GLint64* v) { return t.get_integer64i_v(p, i, v); }, out);
      compare_one<GLfloat>(named("glGetFloati_v("), f, [&](GLenum p, GLfloat* v) { gl.glGetFloati_v(p, i, v); },
                           [&](GLenum p, GLfloat* v) { return t.get_floati_v(p, i, v); }, out);
      compare_one<GLdouble>(named("glGetDoublei_v("), f, [&](GLenum p, GLdouble* v) { gl.glGetDoublei_v(p, i, v); },
                            [&](GLenum p, GLdouble* v) { return t.get_doublei_v(p, i, v); }, out);
    } else {  // glIsEnabledi only: the tracker refuses glGet*i_v as Mesa does
      GLint real[4] = {99}, mine[4] = {99};
      gl.glGetIntegeri_v(f.pname, i, real);
      if (!t.get_integeri_v(f.pname, i, mine) || real[0] != mine[0])
        out += "glGetIntegeri_v(" + at() + "): mesa and tracker differ\n";
    }
    compare_errors(gl, t, at, out);
    GLboolean mine = GL_FALSE;
    if (t.is_enabledi(f.pname, i, &mine)) {
      const GLboolean real = gl.glIsEnabledi(f.pname, i);
      if (real != mine)
        out += "glIsEnabledi(" + at() + "): mesa " + std::to_string(real) + " tracker " + std::to_string(mine) + "\n";
      compare_errors(gl, t, [&] { return "glIsEnabledi(" + at() + ")"; }, out);
    }
  }
}

// A new context made current, with the test objects of `pools` made in it.
int make_pool_context(OsMesa& mesa, NamePools& pools, std::string& error) {
  const GlsDispatch& gl = mesa.gl();
  const int id = mesa.create_context(error);
  if (id < 0) return -1;
  if (!mesa.make_current(id)) {
    error = "OSMesaMakeCurrent failed";
    return -1;
  }
  auto gen = [&](const char* pool, GLenum key, auto fn, int n) {
    std::vector<GLuint> names(n);
    fn(n, names.data());
    pools[pool][key] = names;
  };
  gen("buffer", 0, gl.glGenBuffers, 3);
  for (GLenum t : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY,
                   GL_TEXTURE_RECTANGLE, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_BUFFER,
                   GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_2D_MULTISAMPLE_ARRAY})
    gen("texture", t, gl.glGenTextures, 2);
  gen("sampler", 0, gl.glGenSamplers, 2);
  gen("vertex_array", 0, gl.glGenVertexArrays, 2);
  gen("pipeline", 0, gl.glGenProgramPipelines, 2);
  gen("renderbuffer", 0, gl.glGenRenderbuffers, 2);
  gen("framebuffer", 0, gl.glGenFramebuffers, 2);
  gen("transform_feedback", 0, gl.glGenTransformFeedbacks, 2);
  const GLuint program = make_program(gl);
  if (!program) {
    error = "could not link the test program";
    return -1;
  }
  pools["program"][0] = {program};
  if (gl.glGetError() != GL_NO_ERROR) {
    error = "making the test objects raised a GL error";
    return -1;
  }
  return id;
}

}  // namespace

bool open_real_gl(RealGl& real, int count, std::string& error) {
  real.mesa = OsMesa::open(error);
  if (!real.mesa) return false;
  for (int c = 0; c < count; ++c) {
    NamePools pools;
    const int id = make_pool_context(*real.mesa, pools, error);
    if (id < 0) return false;
    real.contexts.push_back(id);
    if (c == 0) real.pools = pools;
    else if (pools != real.pools) {
      error = "contexts got different object names";
      return false;
    }
  }
  real.mesa->make_current(real.contexts[0]);
  return true;
}

bool renew_real_context(RealGl& real, std::string& error) {
  NamePools pools;
  const int id = make_pool_context(*real.mesa, pools, error);
  if (id < 0) return false;
  real.mesa->destroy_context(real.contexts[0]);
  real.contexts[0] = id;
  real.pools = std::move(pools);
  return true;
}

void compare_plain(const GlsDispatch& gl, const Context& t, const FieldInfo& f, std::string& out) {
  const auto name = [&](const char* getter) { return [&f, getter] { return getter + std::string(f.pname_name); }; };
  compare_one<GLboolean>(name("glGetBooleanv("), f, gl.glGetBooleanv,
                         [&](GLenum p, GLboolean* v) { return t.get_booleanv(p, v); }, out);
  compare_one<GLint>(name("glGetIntegerv("), f, gl.glGetIntegerv,
                     [&](GLenum p, GLint* v) { return t.get_integerv(p, v); }, out);
  compare_one<GLint64>(name("glGetInteger64v("), f, gl.glGetInteger64v,
                       [&](GLenum p, GLint64* v) { return t.get_integer64v(p, v); }, out);
  compare_one<GLfloat>(name("glGetFloatv("), f, gl.glGetFloatv,
                       [&](GLenum p, GLfloat* v) { return t.get_floatv(p, v); }, out);
  compare_one<GLdouble>(name("glGetDoublev("), f, gl.glGetDoublev,
                        [&](GLenum p, GLdouble* v) { return t.get_doublev(p, v); }, out);
}

// The pnames answered from other state (Context::kDerivedPnames), where the tracker
// answers them now (GL_NUM_EXTENSIONS only with server strings).
void compare_derived(const GlsDispatch& gl, const Context& t, std::string& out) {
  for (size_t k = 0; k < Context::kDerivedPnameCount; ++k) {
    const DerivedPname& d = Context::kDerivedPnames[k];
    FieldInfo f{};
    f.pname_name = d.name;
    f.pname = d.pname;
    f.count = uint16_t(d.count);
    double probe[16];
    if (!t.get_doublev(d.pname, probe)) continue;
    // The current matrix of a texture unit past GL_MAX_TEXTURE_COORDS: Mesa 22 reads
    // past its 32 texture stacks (and crashes for high units); not asked.
    const bool current = d.pname == GL_CURRENT_MATRIX_ARB || d.pname == GL_TRANSPOSE_CURRENT_MATRIX_ARB ||
                         d.pname == GL_CURRENT_MATRIX_STACK_DEPTH_ARB;
    if (current && t.values().matrix_mode[0] == GL_TEXTURE && t.active_unit() >= t.unit_limit(kUnits_texture_coord)) {
      t.get_error();
      continue;
    }
    t.get_error();  // the probe's error, if any, comes again below
    if (d.approximate) compare_matrix(gl, t, f, out);
    else compare_plain(gl, t, f, out);
    compare_errors(gl, t, [&d] { return std::string(d.name); }, out);
  }
}

std::string compare_raster_position(const GlsDispatch& gl, const Context& t) {
  std::string out;
  if (!t.raster_position().known) return out;
  for (size_t k = 0; k < kRasterPnameCount; ++k) {
    FieldInfo f{};
    f.pname_name = kRasterPnames[k].name;
    f.pname = kRasterPnames[k].pname;
    f.count = uint16_t(f.pname == GL_CURRENT_RASTER_DISTANCE || f.pname == GL_CURRENT_RASTER_INDEX ||
                               f.pname == GL_CURRENT_RASTER_POSITION_VALID
                           ? 1
                           : 4);
    compare_plain(gl, t, f, out);
    compare_errors(gl, t, [&f] { return std::string(f.pname_name); }, out);
  }
  return out;
}

// Every light parameter of every light through glGetLightfv/glGetLightiv (positions and
// directions, transformed by the tracker, within the matrix tolerance), and the first
// light past GL_MAX_LIGHTS (GL_INVALID_ENUM).
void compare_lights(const GlsDispatch& gl, const Context& t, std::string& out) {
  for (const FieldInfo& f : kFields) {
    if (field_for_light_pname(f.pname) != int(&f - kFields)) continue;
    for (GLuint l = 0; l <= t.unit_limit(kUnits_light) && out.size() < 2000; ++l) {
      const GLenum light = GL_LIGHT0 + l;
      const auto at = [&f, l](const char* getter) {
        return [&f, l, getter] { return getter + std::string("GL_LIGHT") + std::to_string(l) + ", " + f.pname_name; };
      };
      GLfloat exact[16], fl[16];
      GLint in[16];
      mine_values<GLfloat>([&](GLenum p, GLfloat* v) { t.get_lightfv(light, p, v); }, f.pname, exact);
      mine_values<GLfloat>([&](GLenum p, GLfloat* v) { t.get_lightfv(light, p, v); }, f.pname, fl);
      mine_values<GLint>([&](GLenum p, GLint* v) { t.get_lightiv(light, p, v); }, f.pname, in);
      if (f.approximate) {
        double e[16];
        for (int i = 0; i < 16; ++i) e[i] = exact[i];
        compare_approx<GLfloat>(at("glGetLightfv("), f, e, [&](GLenum p, GLfloat* v) { gl.glGetLightfv(light, p, v); },
                                fl, out);
        compare_approx<GLint>(at("glGetLightiv("), f, e, [&](GLenum p, GLint* v) { gl.glGetLightiv(light, p, v); }, in,
                              out);
      } else {
        compare_one<GLfloat>(at("glGetLightfv("), f, [&](GLenum p, GLfloat* v) { gl.glGetLightfv(light, p, v); },
                             [&](GLenum p, GLfloat* v) { return t.get_lightfv(light, p, v); }, out);
        compare_one<GLint>(at("glGetLightiv("), f, [&](GLenum p, GLint* v) { gl.glGetLightiv(light, p, v); },
                           [&](GLenum p, GLint* v) { return t.get_lightiv(light, p, v); }, out);
      }
      compare_errors(gl, t, at("glGetLight*v("), out);
    }
  }
}

// Every material parameter of both faces through glGetMaterialfv/glGetMaterialiv, and
// GL_FRONT_AND_BACK (GL_INVALID_ENUM).
void compare_materials(const GlsDispatch& gl, const Context& t, std::string& out) {
  for (const FieldInfo& f : kFields) {
    if (field_for_material_pname(f.pname) != int(&f - kFields)) continue;
    for (GLenum face : {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK}) {
      const auto at = [&f, face](const char* getter) {
        return [&f, face, getter] {
          return getter + std::string(face == GL_FRONT ? "GL_FRONT, " : face == GL_BACK ? "GL_BACK, " : "GL_FRONT_AND_BACK, ") +
                 f.pname_name;
        };
      };
      compare_one<GLfloat>(at("glGetMaterialfv("), f, [&](GLenum p, GLfloat* v) { gl.glGetMaterialfv(face, p, v); },
                           [&](GLenum p, GLfloat* v) { return t.get_materialfv(face, p, v); }, out);
      compare_errors(gl, t, at("glGetMaterialfv("), out);
      compare_one<GLint>(at("glGetMaterialiv("), f, [&](GLenum p, GLint* v) { gl.glGetMaterialiv(face, p, v); },
                         [&](GLenum p, GLint* v) { return t.get_materialiv(face, p, v); }, out);
      compare_errors(gl, t, at("glGetMaterialiv("), out);
    }
  }
}

// Every user clip plane through glGetClipPlane (within the matrix tolerance: the tracker
// redoes the inverse), and the first past GL_MAX_CLIP_PLANES (GL_INVALID_ENUM).
void compare_clip_planes(const GlsDispatch& gl, const Context& t, std::string& out) {
  const FieldInfo& f = kFields[field_for_clip_plane_pname(GL_CLIP_PLANE0)];
  for (GLuint p = 0; p <= t.unit_limit(kUnits_clip_plane) && out.size() < 2000; ++p) {
    const GLenum plane = GL_CLIP_PLANE0 + p;
    const auto at = [p] { return "glGetClipPlane(GL_CLIP_PLANE" + std::to_string(p); };
    GLdouble mine[16];
    for (auto& x : mine) x = 99;
    if (!t.get_clip_plane(plane, mine)) {
      GLdouble real[4];
      gl.glGetClipPlane(plane, real);
      if (gl.glGetError() != GL_INVALID_ENUM) out += at() + "): mesa answers, the tracker does not\n";
      continue;
    }
    compare_approx<GLdouble>(at, f, mine, [&](GLenum, GLdouble* v) { gl.glGetClipPlane(plane, v); }, mine, out);
    compare_errors(gl, t, at, out);
  }
}

// Every texture environment pname under each of its three targets (one of them its
// own) through glGetMultiTexEnv{f,i}vEXT for the coordinate units, the first past them
// and two image units beyond (only the LOD bias exists there).
void compare_tex_env(const GlsDispatch& gl, const Context& t, std::string& out) {
  const unsigned coords = t.unit_limit(kUnits_texture_coord), images = t.unit_limit(kUnits_texture);
  for (const FieldInfo& f : kFields) {
    if (field_for_tex_env_pname(f.pname) != int(&f - kFields)) continue;
    for (unsigned unit : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, coords, images / 2, images - 1}) {
      for (GLenum target : {GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL, GL_POINT_SPRITE}) {
        if (out.size() > 2000) return;
        const GLenum texunit = GL_TEXTURE0 + unit;
        const auto at = [&f, unit, target](const char* getter) {
          return [&f, unit, target, getter] {
            return getter + std::string("GL_TEXTURE") + std::to_string(unit) + ", " + std::to_string(target) + ", " +
                   f.pname_name;
          };
        };
        compare_one<GLfloat>(at("glGetMultiTexEnvfvEXT("), f,
                             [&](GLenum p, GLfloat* v) { gl.glGetMultiTexEnvfvEXT(texunit, target, p, v); },
                             [&](GLenum p, GLfloat* v) { return t.get_multi_tex_envfv(unit, target, p, v); }, out);
        compare_errors(gl, t, at("glGetMultiTexEnvfvEXT("), out);
        compare_one<GLint>(at("glGetMultiTexEnvivEXT("), f,
                           [&](GLenum p, GLint* v) { gl.glGetMultiTexEnvivEXT(texunit, target, p, v); },
                           [&](GLenum p, GLint* v) { return t.get_multi_tex_enviv(unit, target, p, v); }, out);
        compare_errors(gl, t, at("glGetMultiTexEnvivEXT("), out);
      }
    }
  }
}

// glGetTexGen{f,i,d}v of every coordinate (and one past GL_Q) for the active unit; eye
// planes within the matrix tolerance (the tracker redoes the inverse).
void compare_tex_gen(const GlsDispatch& gl, const Context& t, std::string& out) {
  for (GLenum pname : {GLenum(GL_TEXTURE_GEN_MODE), GLenum(GL_OBJECT_PLANE), GLenum(GL_EYE_PLANE)}) {
    for (GLenum coord : {GLenum(GL_S), GLenum(GL_T), GLenum(GL_R), GLenum(GL_Q), GLenum(GL_Q + 1)}) {
      const auto at = [pname, coord](const char* getter) {
        return [pname, coord, getter] {
          return getter + std::to_string(coord) + ", " + std::to_string(pname);
        };
      };
      GLdouble exact[16];
      for (auto& x : exact) x = 99;
      if (!t.get_tex_gendv(coord, pname, exact)) {
        out += at("glGetTexGendv(")() + "): tracker does not answer\n";
        return;
      }
      const GLenum refused = t.get_error();
      FieldInfo f{};
      f.pname = pname;
      f.pname_name = "texgen";
      f.count = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
      if (pname == GL_EYE_PLANE && refused == GL_NO_ERROR) {
        GLfloat fl[16];
        GLint in[16];
        mine_values<GLfloat>([&](GLenum p, GLfloat* v) { t.get_tex_genfv(coord, p, v); }, pname, fl);
        mine_values<GLint>([&](GLenum p, GLint* v) { t.get_tex_geniv(coord, p, v); }, pname, in);
        compare_approx<GLdouble>(at("glGetTexGendv("), f, exact, [&](GLenum p, GLdouble* v) { gl.glGetTexGendv(coord, p, v); },
                                 exact, out);
        compare_approx<GLfloat>(at("glGetTexGenfv("), f, exact, [&](GLenum p, GLfloat* v) { gl.glGetTexGenfv(coord, p, v); },
                                fl, out);
        // glGetTexGeniv truncates: Mesa's value equal to the tracker's, or within one (and
        // the tolerance) of the tracker's exact one (out of range both give INT_MIN).
        GLint real_in[4] = {99, 99, 99, 99};
        gl.glGetTexGeniv(coord, pname, real_in);
        double scale = 1.0;
        for (int i = 0; i < 4; ++i) scale = std::max(scale, std::fabs(exact[i]));
        for (int i = 0; i < 4; ++i)
          if (real_in[i] != in[i] && std::fabs(double(real_in[i]) - exact[i]) > 1.0 + 1e-4 * scale) {
            out += at("glGetTexGeniv(")() + "): mesa [" + show_values(real_in, 4) + "] tracker [" + show_values(in, 4) +
                   "]\n";
            break;
          }
        t.get_error();
      } else {
        compare_one<GLdouble>(at("glGetTexGendv("), f, [&](GLenum p, GLdouble* v) { gl.glGetTexGendv(coord, p, v); },
                              [&](GLenum p, GLdouble* v) { return t.get_tex_gendv(coord, p, v); }, out);
        compare_errors(gl, t, at("glGetTexGendv("), out);
        compare_one<GLfloat>(at("glGetTexGenfv("), f, [&](GLenum p, GLfloat* v) { gl.glGetTexGenfv(coord, p, v); },
                             [&](GLenum p, GLfloat* v) { return t.get_tex_genfv(coord, p, v); }, out);
        compare_errors(gl, t, at("glGetTexGenfv("), out);
        compare_one<GLint>(at("glGetTexGeniv("), f, [&](GLenum p, GLint* v) { gl.glGetTexGeniv(coord, p, v); },
                           [&](GLenum p, GLint* v) { return t.get_tex_geniv(coord, p, v); }, out);
      }
      compare_errors(gl, t, at("glGetTexGen*v("), out);
    }
  }
}

// The current value of every generic attribute (0: GL_INVALID_OPERATION, and the first
// past GL_MAX_VERTEX_ATTRIBS: GL_INVALID_VALUE) through glGetVertexAttrib{f,i,d}v.
void compare_vertex_attribs(const GlsDispatch& gl, const Context& t, std::string& out) {
  const FieldInfo& f = kFields[field_for_vertex_attrib_pname(GL_CURRENT_VERTEX_ATTRIB)];
  for (GLuint i = 0; i <= t.unit_limit(kUnits_vertex_attrib) && out.size() < 2000; ++i) {
    const auto at = [i](const char* getter) {
      return [i, getter] { return getter + std::to_string(i) + ", GL_CURRENT_VERTEX_ATTRIB"; };
    };
    compare_one<GLfloat>(at("glGetVertexAttribfv("), f, [&](GLenum p, GLfloat* v) { gl.glGetVertexAttribfv(i, p, v); },
                         [&](GLenum p, GLfloat* v) { return t.get_vertex_attribfv(i, p, v); }, out);
    compare_errors(gl, t, at("glGetVertexAttribfv("), out);
    compare_one<GLint>(at("glGetVertexAttribiv("), f, [&](GLenum p, GLint* v) { gl.glGetVertexAttribiv(i, p, v); },
                       [&](GLenum p, GLint* v) { return t.get_vertex_attribiv(i, p, v); }, out);
    compare_errors(gl, t, at("glGetVertexAttribiv("), out);
    compare_one<GLdouble>(at("glGetVertexAttribdv("), f, [&](GLenum p, GLdouble* v) { gl.glGetVertexAttribdv(i, p, v); },
                          [&](GLenum p, GLdouble* v) { return t.get_vertex_attribdv(i, p, v); }, out);
    compare_errors(gl, t, at("glGetVertexAttribdv("), out);
  }
}

std::string compare_state(const GlsDispatch& gl, const Context& t) {
  std::string out;
  compare_vertex_attribs(gl, t, out);
  compare_tex_gen(gl, t, out);
  compare_tex_env(gl, t, out);
  compare_clip_planes(gl, t, out);
  compare_derived(gl, t, out);
  compare_lights(gl, t, out);
  compare_materials(gl, t, out);
  for (const FieldInfo& f : kFields) {
    if (f.indexed) compare_indexed(gl, t, f, out);
    if (!f.plain) continue;
    if (f.approximate) {
      compare_matrix(gl, t, f, out);
      compare_errors(gl, t, [&f] { return std::string(f.pname_name); }, out);
      continue;
    }
    compare_plain(gl, t, f, out);
    GLboolean mine = GL_FALSE;
    if (t.is_enabled(f.pname, &mine)) {
      const GLboolean real = gl.glIsEnabled(f.pname);
      if (real != mine)
        out += std::string("glIsEnabled(") + f.pname_name + "): mesa " + std::to_string(real) + " tracker " +
               std::to_string(mine) + "\n";
    }
    compare_errors(gl, t, [&f] { return std::string(f.pname_name); }, out);
    if (out.size() > 2000) break;
  }
  return out;
}

void clear_unbound_object_state(const GlsDispatch& gl, const NamePools& pools) {
  GLint buffers = 0;
  gl.glGetIntegerv(GL_MAX_TRANSFORM_FEEDBACK_BUFFERS, &buffers);
  for (const auto& [key, names] : pools.at("transform_feedback")) {
    for (GLuint name : names) {
      gl.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, name);
      for (GLint i = 0; i < buffers; ++i) gl.glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, GLuint(i), 0);
    }
  }
  gl.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
  gl.glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
}

namespace {

// One texture parameter pname through the four getters of one object (by target or by
// name); `real` and `mine` call the getter of a form (0 fv, 1 iv, 2 Iiv, 3 Iuiv).
template <typename Real, typename Mine, typename What>
void compare_tex_parameter(const GlsDispatch& gl, const Context& t, const TexParameterPname& p, Real real,
                           Mine mine, What what, std::string& out) {
  static const char* const kForms[] = {"fv", "iv", "Iiv", "Iuiv"};
  // Mesa's Iiv/Iuiv differ from iv only for the border color: asked for it and a few
  // others (an enum, a float, a vector), to keep the oracle's run time modest.
  const bool integer_forms = p.pname == GL_TEXTURE_BORDER_COLOR || p.pname == GL_TEXTURE_SWIZZLE_RGBA ||
                             p.pname == GL_TEXTURE_MIN_FILTER || p.pname == GL_TEXTURE_MIN_LOD;
  for (int form = 0; form < (integer_forms ? 4 : 2) && out.size() < 2000; ++form) {
    union {
      GLfloat f[4];
      GLint i[4];
    } r, m;
    for (int c = 0; c < 4; ++c) r.i[c] = m.i[c] = 0x7f7f7f7f;
    real(form, p.pname, &r);
    if (!mine(form, p.pname, &m)) {
      out += what(kForms[form]) + p.name + "): tracker does not answer\n";
      gl.glGetError();
      continue;
    }
    bool equal = true;
    for (int c = 0; c < 4; ++c) equal = equal && (form == 0 ? same(r.f[c], m.f[c]) : r.i[c] == m.i[c]);
    if (!equal)
      out += what(kForms[form]) + p.name + "): mesa [" +
             (form == 0 ? show_values(r.f, p.count) : show_values(r.i, p.count)) + "] tracker [" +
             (form == 0 ? show_values(m.f, p.count) : show_values(m.i, p.count)) + "]\n";
    compare_errors(gl, t, [&] { return what(kForms[form]) + p.name + ")"; }, out);
  }
}

}  // namespace

std::string compare_texture_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools) {
  std::string out;
  std::vector<GLuint> names = {0};
  for (const auto& [target, list] : pools.at("texture")) names.insert(names.end(), list.begin(), list.end());
  std::vector<bool> exists;
  for (GLuint name : names) {
    GLboolean mine = GL_FALSE;
    t.is_texture(name, &mine);
    exists.push_back(mine);
    if (gl.glIsTexture(name) != mine)
      out += "glIsTexture(" + std::to_string(name) + "): mesa " + std::to_string(!mine) + "\n";
  }
  using Out = void*;
  for (size_t n = 0; n < names.size(); ++n) {
    const GLuint name = names[n];
    const auto what = [name](const char* form) {
      return std::string("glGetTextureParameter") + form + "(" + std::to_string(name) + ", ";
    };
    // A name that is no texture (both agree, above): one pname for the error.
    for (size_t k = 0; k < (exists[n] ? kTexParameterPnameCount : 1); ++k)
      compare_tex_parameter(
          gl, t, kTexParameterPnames[k],
          [&](int form, GLenum p, Out o) {
            if (form == 0) gl.glGetTextureParameterfv(name, p, static_cast<GLfloat*>(o));
            else if (form == 1) gl.glGetTextureParameteriv(name, p, static_cast<GLint*>(o));
            else if (form == 2) gl.glGetTextureParameterIiv(name, p, static_cast<GLint*>(o));
            else gl.glGetTextureParameterIuiv(name, p, static_cast<GLuint*>(o));
          },
          [&](int form, GLenum p, Out o) {
            if (form == 0) return t.get_texture_parameterfv(name, p, static_cast<GLfloat*>(o));
            if (form == 1) return t.get_texture_parameteriv(name, p, static_cast<GLint*>(o));
            if (form == 2) return t.get_texture_parameter_iiv(name, p, static_cast<GLint*>(o));
            return t.get_texture_parameter_iuiv(name, p, static_cast<GLuint*>(o));
          },
          what, out);
  }
  std::vector<GLenum> targets;
  for (const auto& [target, list] : pools.at("texture")) targets.push_back(target);
  targets.push_back(GL_PROXY_TEXTURE_2D);
  targets.push_back(GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  for (GLenum target : targets) {
    const auto what = [target](const char* form) {
      return std::string("glGetTexParameter") + form + "(" + std::to_string(target) + ", ";
    };
    for (size_t k = 0; k < kTexParameterPnameCount; ++k)
      compare_tex_parameter(
          gl, t, kTexParameterPnames[k],
          [&](int form, GLenum p, Out o) {
            if (form == 0) gl.glGetTexParameterfv(target, p, static_cast<GLfloat*>(o));
            else if (form == 1) gl.glGetTexParameteriv(target, p, static_cast<GLint*>(o));
            else if (form == 2) gl.glGetTexParameterIiv(target, p, static_cast<GLint*>(o));
            else gl.glGetTexParameterIuiv(target, p, static_cast<GLuint*>(o));
          },
          [&](int form, GLenum p, Out o) {
            if (form == 0) return t.get_tex_parameterfv(target, p, static_cast<GLfloat*>(o));
            if (form == 1) return t.get_tex_parameteriv(target, p, static_cast<GLint*>(o));
            if (form == 2) return t.get_tex_parameter_iiv(target, p, static_cast<GLint*>(o));
            return t.get_tex_parameter_iuiv(target, p, static_cast<GLuint*>(o));
          },
          what, out);
  }
  return out;
}

void reset_texture_objects(const GlsDispatch* table, const NamePools& pools, const Context& current) {
  for (const auto& [target, names] : pools.at("texture")) table->glDeleteTextures(GLsizei(names.size()), names.data());
  for (int i = 0; i < TextureObjects::kTargetCount; ++i) {
    if (kTextureTargets[i] == GL_TEXTURE_BUFFER) continue;
    TextureObject initial;
    initial.initialize(kTextureTargets[i]);
    const TextureObject now = current.texture_objects().default_object(i);  // (the calls change it)
    emit_texture_parameters(now, initial, kTextureTargets[i], table);
  }
}

std::string compare_values(const Context& a, const Context& b) {
  const auto* pa = reinterpret_cast<const uint8_t*>(&a.values());
  const auto* pb = reinterpret_cast<const uint8_t*>(&b.values());
  for (const FieldInfo& f : kFields) {
    const size_t size = f.unit_stride ? size_t(f.unit_stride) * kItems[f.item].units
                                      : f.count * (f.type == Type::Double || f.type == Type::Int64 ? 8
                                                   : f.type == Type::Bool                            ? 1
                                                                                                     : 4);
    if (std::memcmp(pa + f.offset, pb + f.offset, size) != 0) return std::string("values differ in ") + f.pname_name;
  }
  return "";
}

void random_call(RandomArgs& r, const GlsDispatch* table) {
  constexpr int kinds = int(sizeof kRandomCalls / sizeof kRandomCalls[0]);
  // One call in 12 pushes or pops an attribute stack (attrib_stack_oracle.cpp).
  if (r.below(12) == 0) return random_attrib_stack_call(r, table);
  // One in 10 a display list call (display_list_oracle.cpp): the calls between glNewList
  // and glEndList are compiled, and later lists call earlier ones.
  if (r.below(10) == 0) return random_list_call(r, table);
  // One in 10 of the others: render mode, name stack, pixel maps (legacy_oracle.cpp).
  if (r.below(10) == 0) return random_legacy_call(r, table);
  // One in 40 of the others: an evaluator map (evaluator_map_oracle.cpp).
  if (r.below(40) == 0) return random_evaluator_map_call(r, table);
  kRandomCalls[r.below(kinds)](r, table);
}

int random_call_kinds() { return int(sizeof kRandomCalls / sizeof kRandomCalls[0]); }
const char* random_call_name(int kind) { return kRandomCallNames[kind]; }
void random_call_of_kind(int kind, RandomArgs& r, const GlsDispatch* table) { kRandomCalls[kind](r, table); }

const GlsDispatch* tracking_table() {
  static const GlsDispatch tracking = [] {
    GlsDispatch d{};
    install_tracking(&d);
    return d;
  }();
  return &tracking;
}

void random_calls_tracked(RandomArgs& r, Context& t, const GlsDispatch* child, int count) {
  Tracking& tr = current_tracking();
  tr = {&t, child};
  for (int i = 0; i < count; ++i) random_call(r, tracking_table());
  tr = {};
}

}  // namespace gls::state::test
