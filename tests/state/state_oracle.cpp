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

template <typename T, typename Real, typename Mine>
void compare_one(const char* getter, const FieldInfo& f, Real real, Mine mine, std::string& out) {
  T r[16], m[16];
  for (int i = 0; i < 16; ++i) r[i] = m[i] = T(99);
  real(f.pname, r);
  if (!mine(f.pname, m)) {
    out += std::string(getter) + "(" + f.pname_name + "): tracker does not answer\n";
    return;
  }
  for (int i = 0; i < f.count; ++i) {
    if (!same(r[i], m[i])) {
      out += std::string(getter) + "(" + f.pname_name + "): mesa [" + show_values(r, f.count) + "] tracker [" +
             show_values(m, f.count) + "]\n";
      return;
    }
  }
}

}  // namespace

bool open_real_gl(RealGl& real, int count, std::string& error) {
  real.mesa = OsMesa::open(error);
  if (!real.mesa) return false;
  const GlsDispatch& gl = real.mesa->gl();
  for (int c = 0; c < count; ++c) {
    const int id = real.mesa->create_context(error);
    if (id < 0) return false;
    if (!real.mesa->make_current(id)) {
      error = "OSMesaMakeCurrent failed";
      return false;
    }
    real.contexts.push_back(id);
    NamePools pools;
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
      return false;
    }
    pools["program"][0] = {program};
    if (gl.glGetError() != GL_NO_ERROR) {
      error = "making the test objects raised a GL error";
      return false;
    }
    if (c == 0) real.pools = pools;
    else if (pools != real.pools) {
      error = "contexts got different object names";
      return false;
    }
  }
  real.mesa->make_current(real.contexts[0]);
  return true;
}

std::string compare_state(const GlsDispatch& gl, const Context& t) {
  std::string out;
  for (const FieldInfo& f : kFields) {
    compare_one<GLboolean>("glGetBooleanv", f, gl.glGetBooleanv,
                           [&](GLenum p, GLboolean* v) { return t.get_booleanv(p, v); }, out);
    compare_one<GLint>("glGetIntegerv", f, gl.glGetIntegerv,
                       [&](GLenum p, GLint* v) { return t.get_integerv(p, v); }, out);
    compare_one<GLint64>("glGetInteger64v", f, gl.glGetInteger64v,
                         [&](GLenum p, GLint64* v) { return t.get_integer64v(p, v); }, out);
    compare_one<GLfloat>("glGetFloatv", f, gl.glGetFloatv,
                         [&](GLenum p, GLfloat* v) { return t.get_floatv(p, v); }, out);
    compare_one<GLdouble>("glGetDoublev", f, gl.glGetDoublev,
                          [&](GLenum p, GLdouble* v) { return t.get_doublev(p, v); }, out);
    GLboolean mine = GL_FALSE;
    if (t.is_enabled(f.pname, &mine)) {
      const GLboolean real = gl.glIsEnabled(f.pname);
      if (real != mine)
        out += std::string("glIsEnabled(") + f.pname_name + "): mesa " + std::to_string(real) + " tracker " +
               std::to_string(mine) + "\n";
    }
    const GLenum e = gl.glGetError(), mine_error = t.get_error();
    if (e != mine_error)
      out += std::string("reading ") + f.pname_name + ": mesa raised " + std::to_string(e) + ", tracker " +
             std::to_string(mine_error) + "\n";
    if (out.size() > 2000) break;
  }
  return out;
}

std::string compare_values(const Context& a, const Context& b) {
  const auto* pa = reinterpret_cast<const uint8_t*>(&a.values());
  const auto* pb = reinterpret_cast<const uint8_t*>(&b.values());
  for (const FieldInfo& f : kFields) {
    const size_t size = f.unit_stride ? size_t(f.unit_stride) * kItems[f.item].units
                                      : f.count * (f.type == Type::Double ? 8 : f.type == Type::Bool ? 1 : 4);
    if (std::memcmp(pa + f.offset, pb + f.offset, size) != 0) return std::string("values differ in ") + f.pname_name;
  }
  return "";
}

void random_call(RandomArgs& r, const GlsDispatch* table) {
  constexpr int kinds = int(sizeof kRandomCalls / sizeof kRandomCalls[0]);
  kRandomCalls[r.below(kinds)](r, table);
}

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
