// Random arguments for the generated random setter calls (random_calls.inc): mostly
// valid values, sometimes invalid ones (any GL enum, out-of-range numbers) so that
// error semantics are compared too. Every call is logged so a failure can show it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/gl_api_info.h"
#include "glstream/state/context.h"

namespace gls::state::test {

// Object names the test created in the real context, by pool and key (a texture's target).
using NamePools = std::map<std::string, std::map<GLenum, std::vector<GLuint>>>;

class RandomArgs {
 public:
  RandomArgs(uint64_t seed, const NamePools& pools) : rng_(seed), pools_(pools) {}

  GLenum enum_of(std::initializer_list<GLenum> valid) {
    const int roll = below(100);
    if (roll < 88) return valid.begin()[below(int(valid.size()))];
    if (roll < 96) return GLenum(gls_enum_table[below(int(gls_enum_count))].value);
    return GLenum(below(0x10000));
  }
  // enum_of, never one of `excluded` (a call whose errors only the real GL knows).
  GLenum enum_except(std::initializer_list<GLenum> valid, std::initializer_list<GLenum> excluded) {
    for (;;) {
      const GLenum e = enum_of(valid);
      if (std::find(excluded.begin(), excluded.end(), e) == excluded.end()) return e;
    }
  }
  long long integer(long long lo, long long hi) { return std::uniform_int_distribution<long long>(lo, hi)(rng_); }
  double real(double lo, double hi) {
    static const double special[] = {0.0, 1.0, 0.5, -1.0, 2.0, 0.25};
    if (below(4) == 0) {
      const double s = special[below(6)];
      if (s >= lo && s <= hi) return s;
    }
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int boolean() { return below(10) == 0 ? below(256) : below(2); }
  GLuint name(const std::string& pool, GLenum key) {
    if (below(5) == 0) return 0;
    auto p = pools_.find(pool);
    if (p == pools_.end() || p->second.empty()) return 0;
    auto k = p->second.find(key);
    const std::vector<GLuint>& names = k != p->second.end() ? k->second : p->second.begin()->second;
    return names.empty() ? 0 : names[below(int(names.size()))];
  }
  // A name of any key of the pool (a texture of any target), or 0 now and then.
  GLuint any_name(const std::string& pool) {
    auto p = pools_.find(pool);
    if (below(8) == 0 || p == pools_.end() || p->second.empty()) return 0;
    auto k = p->second.begin();
    std::advance(k, below(int(p->second.size())));
    return k->second.empty() ? 0 : k->second[below(int(k->second.size()))];
  }
  // A value for glTexParameter's `pname`: mostly one it takes, sometimes any GL enum or a
  // small number; floats for integer pnames now and then off the integer (rounding).
  template <typename T>
  T tex_param_value(GLenum pname) {
    const int roll = below(100);
    if (roll < 6) return T(gls_enum_table[below(int(gls_enum_count))].value);
    if (roll < 10) return T(integer(-3, 3));
    const double x = tex_param_number(pname);
    if constexpr (std::is_floating_point_v<T>) {
      if (below(10) == 0) return T(x + real(-0.6, 0.6));
    }
    return T(x);
  }
  // Four values: a border color (floats in [-2, 2] or integers of any size), a swizzle
  // of four, or one value and three unused.
  template <typename T>
  void tex_param_vector(GLenum pname, T* out) {
    if (pname == GL_TEXTURE_BORDER_COLOR && below(10) != 0) {
      for (int c = 0; c < 4; ++c) {
        if constexpr (std::is_floating_point_v<T>) out[c] = T(real(-2.0, 2.0));
        else out[c] = T(integer(std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
      }
      return;
    }
    const GLenum each = pname == GL_TEXTURE_SWIZZLE_RGBA ? GL_TEXTURE_SWIZZLE_R : pname;
    for (int c = 0; c < 4; ++c) out[c] = tex_param_value<T>(each);
  }
  GLenum texture_unit() {
    const int roll = below(100);
    if (roll < 80) return GL_TEXTURE0 + below(8);
    if (roll < 92) return GL_TEXTURE0 + below(192);
    if (roll < 96) return GL_TEXTURE0 + 192 + below(10);
    return GLenum(below(0x10000));
  }
  template <typename T>
  T pick(std::initializer_list<std::function<T()>> makers) {
    return makers.begin()[below(int(makers.size()))]();
  }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  // Before a matrix operation: with GL_TEXTURE the matrix mode, the active unit of the
  // tracked context goes below GL_MAX_TEXTURE_COORDS (8), logged as a call. Mesa 22 has
  // stacks for 32 units and corrupts memory for the others (see state_items.py).
  void before_matrix_operation(const GlsDispatch* out) {
    const Context* c = current_tracking().context;
    if (c && c->list_recorder()) {
      // Compiled into a display list, executed wherever the list is called: on the
      // modelview stack, whatever unit is active then.
      log("glMatrixMode", {show(GLenum(GL_MODELVIEW))});
      out->glMatrixMode(GL_MODELVIEW);
      return;
    }
    if (!c || c->values().matrix_mode[0] != GL_TEXTURE || c->active_unit() < 8) return;
    const GLenum unit = GL_TEXTURE0 + GLenum(below(8));
    log("glActiveTexture", {show(unit)});
    out->glActiveTexture(unit);
  }

  // After glMaterial* and glColor*: a material query into the real GL only (the
  // tracking child), as any query or draw an application makes. Mesa 22 applies their
  // values to the material at its next flush of current values, with the
  // GL_COLOR_MATERIAL settings of that time (see glMaterialfv in state_items.py).
  // Raises no error (the pending one, if any, stays). Logged.
  void flush_material() {
    const Tracking& t = current_tracking();
    if (!t.child) return;
    log("glGetMaterialfv(GL_FRONT, GL_SHININESS) (Mesa only)", {});
    GLfloat shininess = 0;
    t.child->glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
  }

  // Before a call that transforms by the inverse of the modelview (glClipPlane), logged
  // as calls: an ill-conditioned modelview (condition number over 100 in the infinity
  // norm, or singular) is replaced by the identity (float inverses of such a matrix,
  // Mesa's and the tracker's, differ beyond any fixed tolerance); a well-conditioned one
  // is loaded again after an identity. Mesa 22 caches the inverse and, for a rotation or
  // a uniform scale, writes only its top three rows, keeping the bottom row of an
  // earlier inverse (of a projective matrix: a wrong plane); glLoadIdentity resets the
  // cache. The tracker's values do not change.
  void before_inverse_use(const GlsDispatch* out) {
    const Context* c = current_tracking().context;
    if (!c) return;
    const GLenum mode = c->values().matrix_mode[0];
    GLfloat m[16];
    std::copy(c->values().modelview_top, c->values().modelview_top + 16, m);
    const bool keep = well_conditioned(m);
    log(keep ? "glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glLoadMatrixf(the modelview); glMatrixMode"
             : "glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glMatrixMode",
        {show(mode)});
    out->glMatrixMode(GL_MODELVIEW);
    out->glLoadIdentity();
    if (keep) out->glLoadMatrixf(m);
    out->glMatrixMode(mode);
  }
  static bool well_conditioned(const GLfloat* m) {
    double a[4][8];
    double norm = 0;
    for (int r = 0; r < 4; ++r) {
      double row = 0;
      for (int k = 0; k < 4; ++k) {
        a[r][k] = m[r + 4 * k];
        a[r][k + 4] = r == k;
        row += std::fabs(a[r][k]);
      }
      norm = std::max(norm, row);
    }
    for (int k = 0; k < 4; ++k) {
      int p = k;
      for (int r = k + 1; r < 4; ++r)
        if (std::fabs(a[r][k]) > std::fabs(a[p][k])) p = r;
      if (std::fabs(a[p][k]) < 1e-9) return false;
      std::swap(a[k], a[p]);
      for (int r = 0; r < 4; ++r) {
        if (r == k) continue;
        const double f = a[r][k] / a[k][k];
        for (int j = 0; j < 8; ++j) a[r][j] -= f * a[k][j];
      }
    }
    double inverse_norm = 0;
    for (int r = 0; r < 4; ++r) {
      double row = 0;
      for (int k = 0; k < 4; ++k) row += std::fabs(a[r][k + 4] / a[r][r]);
      inverse_norm = std::max(inverse_norm, row);
    }
    return norm * inverse_norm <= 100.0;
  }

  std::string show(double x) { return std::to_string(x); }
  std::string show(long long x) { return std::to_string(x); }
  std::string show(long x) { return std::to_string(x); }
  std::string show(GLenum x) {
    const char* n = gls_enum_name(x, nullptr);
    return n ? std::string(n) + "/" + std::to_string(x) : std::to_string(x);
  }
  std::string show(GLint x) { return std::to_string(x); }
  std::string show(GLboolean x) { return std::to_string(int(x)); }
  std::string show(GLushort x) { return std::to_string(int(x)); }
  std::string show(GLfloat x) { return std::to_string(x); }
  std::string show(const void* p) { return p ? "(void*)" + std::to_string(reinterpret_cast<uintptr_t>(p)) : "nullptr"; }
  template <typename T>
  std::string show(const T* p) {
    std::string s = "{";
    for (int i = 0; i < 4; ++i) s += (i ? ", " : "") + show(p[i]);
    return s + "}";
  }
  void log(const char* command, std::initializer_list<std::string> args) {
    std::string line = command;
    line += "(";
    int i = 0;
    for (const auto& a : args) line += (i++ ? ", " : "") + a;
    calls.push_back(line + ")");
  }
  std::vector<std::string> calls;

 private:
  double tex_param_number(GLenum pname) {
    static const std::map<GLenum, std::vector<GLenum>> kValues = {
        {GL_TEXTURE_MIN_FILTER, {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                 GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR}},
        {GL_TEXTURE_MAG_FILTER, {GL_NEAREST, GL_LINEAR}},
        {GL_TEXTURE_WRAP_S, {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_REPEAT, GL_MIRRORED_REPEAT,
                             GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE, GL_MIRROR_CLAMP_TO_BORDER_EXT}},
        {GL_TEXTURE_COMPARE_MODE, {GL_NONE, GL_COMPARE_REF_TO_TEXTURE}},
        {GL_TEXTURE_COMPARE_FUNC, {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
                                   GL_ALWAYS}},
        {GL_DEPTH_TEXTURE_MODE, {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED}},
        {GL_DEPTH_STENCIL_TEXTURE_MODE, {GL_DEPTH_COMPONENT, GL_STENCIL_INDEX}},
        {GL_TEXTURE_SWIZZLE_R, {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE}},
        {GL_TEXTURE_SRGB_DECODE_EXT, {GL_DECODE_EXT, GL_SKIP_DECODE_EXT}},
        {GL_TEXTURE_REDUCTION_MODE_ARB, {GL_WEIGHTED_AVERAGE_ARB, GL_MIN, GL_MAX}},
        {GL_TEXTURE_CUBE_MAP_SEAMLESS, {GL_FALSE, GL_TRUE}},
        {GL_GENERATE_MIPMAP, {GL_FALSE, GL_TRUE, 2}},
        {GL_TEXTURE_TILING_EXT, {GL_OPTIMAL_TILING_EXT, GL_LINEAR_TILING_EXT}},
    };
    GLenum key = pname;
    if (pname == GL_TEXTURE_WRAP_T || pname == GL_TEXTURE_WRAP_R) key = GL_TEXTURE_WRAP_S;
    if (pname >= GL_TEXTURE_SWIZZLE_G && pname <= GL_TEXTURE_SWIZZLE_A) key = GL_TEXTURE_SWIZZLE_R;
    if (auto v = kValues.find(key); v != kValues.end()) return double(v->second[below(int(v->second.size()))]);
    switch (pname) {
      case GL_TEXTURE_BASE_LEVEL:
      case GL_TEXTURE_MAX_LEVEL: return below(8) == 0 ? 1000.0 : double(integer(-2, 12));
      case GL_TEXTURE_MAX_ANISOTROPY: return real(0.0, 20.0);
      case GL_TEXTURE_PRIORITY: return real(-0.5, 1.5);
      case GL_TEXTURE_BORDER_COLOR: return real(-2.0, 2.0);
      default: return real(-20.0, 20.0);  // the LODs, the LOD bias, pnames GL refuses
    }
  }

  std::mt19937_64 rng_;
  const NamePools& pools_;
};

// A count from the environment (GLS_STATE_SEQUENCES...), or the fallback.
inline long env_or(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

// A failed sequence: its seed, how to replay it alone, and its calls.
inline std::string replay_text(uint64_t seed, const RandomArgs& r, const char* seed_variable) {
  std::string s = "seed " + std::to_string(seed) + " (replay: " + seed_variable + "=" + std::to_string(seed) + "), calls:\n";
  for (const auto& c : r.calls) s += "  " + c + "\n";
  return s;
}

}  // namespace gls::state::test
