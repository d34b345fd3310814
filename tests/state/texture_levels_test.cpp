// Texture level images against Mesa (texture_levels.cpp): random glTexImage*/
// glTexStorage* sequences through the tracking dispatch into the tracker and OSMesa,
// glGetError after every call (where the tracker did not leave the call to GL), every
// level pname of every target, face, level and pool name after every sequence; and
// focused cases.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "glstream/gl_api_info.h"
#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

constexpr GLuint kNames[] = {901, 902, 903, 904, 905, 906};
constexpr GLuint kNeverGenerated = 907;  // glGetTextureLevelParameter: GL_INVALID_OPERATION
constexpr GLuint kUnpackBuffer = 950;
constexpr GLenum kBindTargets[] = {GL_TEXTURE_1D,       GL_TEXTURE_2D,        GL_TEXTURE_3D,
                                   GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY,  GL_TEXTURE_RECTANGLE,
                                   GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_2D_MULTISAMPLE};
// The targets of glGetTexLevelParameter: the image targets, GL_TEXTURE_CUBE_MAP (refused
// there), a proxy and the buffer target (left to GL).
constexpr GLenum kQueryTargets[] = {
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_RECTANGLE,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
    GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_CUBE_MAP, GL_PROXY_TEXTURE_2D, GL_TEXTURE_BUFFER};
constexpr GLint kQueryLevels[] = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 14};

// (internal format, format, type) triples as applications pass them: the tracker's
// (kTexImageFormats) and others (depth, packed, legacy, generic compressed, integer with
// a non-integer format) it leaves to GL.
constexpr TexImageFormat kOtherFormats[] = {
    {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT}, {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV},
    {3, GL_RGB, GL_UNSIGNED_BYTE},                               {GL_COMPRESSED_RGBA, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGBA32UI, GL_RGBA, GL_UNSIGNED_INT},                     {GL_RGB565, GL_RGB, GL_UNSIGNED_SHORT_5_6_5}};
constexpr GLenum kStorageFormats[] = {GL_RGBA8, GL_RGB8,   GL_R8,      GL_RG8,  GL_RGBA16F,
                                      GL_RGBA32F, GL_R32F, GL_SRGB8_ALPHA8, GL_RGBA8UI, GL_RGBA,
                                      GL_DEPTH_COMPONENT24, GL_RGB565, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT};

// Random level calls, logged for a failure's report.
class LevelCalls {
 public:
  explicit LevelCalls(uint64_t seed) : rng_(seed) {}
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  template <typename T, size_t N>
  T pick(const T (&list)[N]) {
    return list[below(int(N))];
  }
  TexImageFormat image_format() {
    return below(10) < 7 ? kTexImageFormats[below(int(kTexImageFormatCount))] : pick(kOtherFormats);
  }
  GLenum any_enum() { return GLenum(gls_enum_table[below(int(gls_enum_count))].value); }
  GLenum bind_target() { return below(20) ? pick(kBindTargets) : any_enum(); }
  // Now and then the default texture (which keeps what it gets, opaque storage too, for
  // the rest of the run).
  GLuint name() { return below(16) ? pick(kNames) : 0; }
  // A target of glTexImage<dims>D: mostly one it takes, now and then a proxy, another
  // dimension's or any enum.
  GLenum image_target(int dims) {
    static constexpr GLenum k1[] = {GL_TEXTURE_1D};
    static constexpr GLenum k2[] = {GL_TEXTURE_2D,
                                    GL_TEXTURE_1D_ARRAY,
                                    GL_TEXTURE_RECTANGLE,
                                    GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                                    GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                    GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};
    static constexpr GLenum k3[] = {GL_TEXTURE_3D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP_ARRAY};
    static constexpr GLenum kOther[] = {GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
                                        GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BUFFER, GL_PROXY_TEXTURE_1D};
    const int roll = below(100);
    if (roll < 88) return dims == 1 ? pick(k1) : dims == 2 ? pick(k2) : pick(k3);
    if (roll < 97) return pick(kOther);
    return any_enum();
  }
  GLenum storage_target(int dims) {
    const GLenum t = image_target(dims);
    return t >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && t <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z && below(4) ? GL_TEXTURE_CUBE_MAP
                                                                                                  : t;
  }
  GLsizei size() {
    static constexpr GLsizei kSizes[] = {1, 2, 3, 4, 6, 8, 12, 16, 32, 64, 0, 256, 257, -1};
    return below(10) ? kSizes[below(10)] : pick(kSizes);
  }
  GLint level() {
    static constexpr GLint kOdd[] = {-1, 8, 9, 14, 20};
    return below(8) ? below(4) : pick(kOdd);
  }

  // One call through `d`.
  void call(const GlsDispatch* d) {
    const int roll = below(100);
    if (roll < 20) {
      const GLenum target = bind_target();
      const GLuint texture = name();
      log("glBindTexture(" + e(target) + ", " + std::to_string(texture) + ")");
      d->glBindTexture(target, texture);
    } else if (roll < 24) {
      const GLenum unit = GL_TEXTURE0 + below(2);
      log("glActiveTexture(" + e(unit) + ")");
      d->glActiveTexture(unit);
    } else if (roll < 60) {
      const int dims = 1 + below(3);
      const GLenum target = image_target(dims);
      const GLint level = this->level();
      TexImageFormat f = image_format();
      if (below(10) == 0) f.format = image_format().format;
      if (below(10) == 0) f.type = image_format().type;
      GLsizei w = size(), h = below(3) ? w : size(), depth = size();
      if (target == GL_TEXTURE_CUBE_MAP_ARRAY && below(2)) depth = 6 * (1 + below(2));
      const GLint border = below(12) ? 0 : below(3);
      log("glTexImage" + std::to_string(dims) + "D(" + e(target) + ", " + std::to_string(level) + ", " +
          e(f.internal_format) + ", " + std::to_string(w) + ", " + std::to_string(h) + ", " +
          std::to_string(depth) + ", border " + std::to_string(border) + ", " + e(f.format) + ", " + e(f.type) + ")");
      if (dims == 1) d->glTexImage1D(target, level, f.internal_format, w, border, f.format, f.type, nullptr);
      if (dims == 2) d->glTexImage2D(target, level, f.internal_format, w, h, border, f.format, f.type, nullptr);
      if (dims == 3) d->glTexImage3D(target, level, f.internal_format, w, h, depth, border, f.format, f.type, nullptr);
    } else if (roll < 76) {
      const int dims = 1 + below(3);
      const bool by_name = below(4) == 0;
      const GLenum target = storage_target(dims);
      const GLuint texture = name();
      const GLsizei levels = below(10) ? 1 + below(5) : below(2) ? 0 : 12;
      const GLenum format = below(6) ? pick(kStorageFormats) : any_enum();
      GLsizei w = size(), h = below(3) ? w : size(), depth = size();
      if (target == GL_TEXTURE_CUBE_MAP_ARRAY && below(2)) depth = 6 * (1 + below(2));
      log(std::string(by_name ? "glTextureStorage" : "glTexStorage") + std::to_string(dims) + "D(" +
          (by_name ? std::to_string(texture) : e(target)) + ", " + std::to_string(levels) + ", " + e(format) + ", " +
          std::to_string(w) + ", " + std::to_string(h) + ", " + std::to_string(depth) + ")");
      if (dims == 1) by_name ? d->glTextureStorage1D(texture, levels, format, w) : d->glTexStorage1D(target, levels, format, w);
      if (dims == 2)
        by_name ? d->glTextureStorage2D(texture, levels, format, w, h) : d->glTexStorage2D(target, levels, format, w, h);
      if (dims == 3)
        by_name ? d->glTextureStorage3D(texture, levels, format, w, h, depth)
                : d->glTexStorage3D(target, levels, format, w, h, depth);
    } else if (roll < 86) {
      const GLenum target = bind_target();
      const GLenum pname = below(2) ? GL_TEXTURE_BASE_LEVEL : GL_TEXTURE_MAX_LEVEL;
      const GLint value = below(7);
      log("glTexParameteri(" + e(target) + ", " + e(pname) + ", " + std::to_string(value) + ")");
      d->glTexParameteri(target, pname, value);
    } else if (roll < 89) {
      const GLenum target = bind_target();
      log("glGenerateMipmap(" + e(target) + ")");
      d->glGenerateMipmap(target);
    } else if (roll < 90) {
      // 2D only: Mesa 22 crashes generating the mipmaps of an incomplete cube map at the
      // upload of one face.
      const GLenum target = GL_TEXTURE_2D;
      log("glTexParameteri(" + e(target) + ", GL_GENERATE_MIPMAP, 1)");
      d->glTexParameteri(target, GL_GENERATE_MIPMAP, 1);
    } else if (roll < 95) {
      const GLuint texture = name();
      log("glDeleteTextures(1, " + std::to_string(texture) + ")");
      d->glDeleteTextures(1, &texture);
    } else if (roll < 97) {
      const GLuint buffer = below(2) ? kUnpackBuffer : 0;
      log("glBindBuffer(GL_PIXEL_UNPACK_BUFFER, " + std::to_string(buffer) + ")");
      d->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    } else {
      const GLenum target = image_target(2);
      const GLint level = this->level();
      const GLsizei w = size();
      log("glCopyTexImage2D(" + e(target) + ", " + std::to_string(level) + ", GL_RGBA8, 0, 0, " + std::to_string(w) +
          ", " + std::to_string(w) + ", 0)");
      d->glCopyTexImage2D(target, level, GL_RGBA8, 0, 0, w, w, 0);
    }
  }
  std::string calls() const {
    std::string s;
    for (const auto& c : log_) s += "  " + c + "\n";
    return s;
  }

 private:
  static std::string e(GLenum v) {
    const char* n = gls_enum_name(v, nullptr);
    return n ? n : std::to_string(v);
  }
  void log(std::string s) {
    static const bool trace = std::getenv("GLS_LEVEL_TRACE") != nullptr;  // each call before it runs
    if (trace) std::fprintf(stderr, "%s\n", s.c_str());
    log_.push_back(std::move(s));
  }
  std::mt19937_64 rng_;
  std::vector<std::string> log_;
};

struct LevelStats {
  long answered = 0, forwarded = 0;
};

// One level pname through the iv and fv getters: the tracker's answer (where it gives
// one) and error against Mesa's.
template <typename Real, typename Mine>
void compare_level_pname(const GlsDispatch& gl, const Context& t, const std::string& what, Real real, Mine mine,
                         LevelStats& stats, std::string& out) {
  GLint ri = 0x7f7f7f7f, mi = 0x7f7f7f7f;
  GLfloat rf = -7.0f, mf = -7.0f;
  const bool answered_i = mine(&mi), answered_f = mine(&mf);
  real(&ri);
  const GLenum real_error_i = gl.glGetError();
  real(&rf);
  const GLenum real_error_f = gl.glGetError();
  const GLenum mine_error = t.get_error();  // (the first of the two: the same check)
  ++(answered_i ? stats.answered : stats.forwarded);
  if (answered_i != answered_f) out += what + ": the tracker answers iv and fv differently\n";
  if (!answered_i) return;
  if (ri != mi) out += what + "iv: mesa " + std::to_string(ri) + " tracker " + std::to_string(mi) + "\n";
  if (rf != mf) out += what + "fv: mesa " + std::to_string(rf) + " tracker " + std::to_string(mf) + "\n";
  if (real_error_i != mine_error || real_error_f != mine_error)
    out += what + ": mesa raised " + std::to_string(real_error_i) + ", tracker " + std::to_string(mine_error) + "\n";
}

// Every level pname of every query target (the active unit's objects) and every pool
// name, at every level of kQueryLevels; the immutable-storage texture parameters.
std::string compare_levels(const GlsDispatch& gl, const Context& t, LevelStats& stats) {
  std::string out;
  for (GLenum target : kQueryTargets)
    for (GLint level : kQueryLevels)
      for (size_t k = 0; k < kTexLevelPnameCount && out.size() < 2000; ++k) {
        const TexLevelPname& p = kTexLevelPnames[k];
        compare_level_pname(
            gl, t,
            "glGetTexLevelParameter(" + std::string(gls_enum_name(target, nullptr)) + ", " + std::to_string(level) +
                ", " + p.name + ")",
            [&](auto* v) {
              if constexpr (std::is_same_v<decltype(*v), GLint&>)
                gl.glGetTexLevelParameteriv(target, level, p.pname, v);
              else gl.glGetTexLevelParameterfv(target, level, p.pname, v);
            },
            [&](auto* v) {
              if constexpr (std::is_same_v<decltype(*v), GLint&>)
                return t.get_tex_level_parameteriv(target, level, p.pname, v);
              else return t.get_tex_level_parameterfv(target, level, p.pname, v);
            },
            stats, out);
      }
  std::vector<GLuint> names(std::begin(kNames), std::end(kNames));
  names.push_back(kNeverGenerated);
  names.push_back(0);
  for (GLuint name : names) {
    for (GLint level : kQueryLevels)
      for (size_t k = 0; k < kTexLevelPnameCount && out.size() < 2000; ++k) {
        const TexLevelPname& p = kTexLevelPnames[k];
        compare_level_pname(
            gl, t,
            "glGetTextureLevelParameter(" + std::to_string(name) + ", " + std::to_string(level) + ", " + p.name + ")",
            [&](auto* v) {
              if constexpr (std::is_same_v<decltype(*v), GLint&>) gl.glGetTextureLevelParameteriv(name, level, p.pname, v);
              else gl.glGetTextureLevelParameterfv(name, level, p.pname, v);
            },
            [&](auto* v) {
              if constexpr (std::is_same_v<decltype(*v), GLint&>)
                return t.get_texture_level_parameteriv(name, level, p.pname, v);
              else return t.get_texture_level_parameterfv(name, level, p.pname, v);
            },
            stats, out);
      }
    static constexpr GLenum kStoragePnames[] = {GL_TEXTURE_IMMUTABLE_FORMAT, GL_TEXTURE_IMMUTABLE_LEVELS,
                                                GL_TEXTURE_VIEW_NUM_LEVELS,  GL_TEXTURE_VIEW_NUM_LAYERS,
                                                GL_TEXTURE_VIEW_MIN_LEVEL,   GL_TEXTURE_BASE_LEVEL,
                                                GL_TEXTURE_MAX_LEVEL,        GL_TEXTURE_TILING_EXT};
    for (GLenum pname : kStoragePnames) {
      GLint mine = 0x7f7f7f7f, real = 0x7f7f7f7f;
      const bool answered = t.get_texture_parameteriv(name, pname, &mine);
      gl.glGetTextureParameteriv(name, pname, &real);
      const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
      if (!answered) continue;  // an object the tracker leaves to GL
      if (mine != real || mine_error != real_error)
        out += "glGetTextureParameteriv(" + std::to_string(name) + ", " + gls_enum_name(pname, nullptr) + "): mesa " +
               std::to_string(real) + " (error " + std::to_string(real_error) + ") tracker " + std::to_string(mine) +
               " (error " + std::to_string(mine_error) + ")\n";
    }
  }
  return out;
}

// The names' objects and the unpack buffer binding back to none (the default textures'
// images stay, in both).
void end_sequence(const GlsDispatch* track) {
  track->glDeleteTextures(GLsizei(std::size(kNames)), kNames);
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  track->glActiveTexture(GL_TEXTURE0);
}

}  // namespace

class StateTextureLevels : public TrackedMesaTest {};

// GLS_LEVEL_SEQUENCES=N runs N sequences (800 by default).
TEST_F(StateTextureLevels, RandomLevelSequencesMatchMesa) {
  const char* more = std::getenv("GLS_LEVEL_SEQUENCES");
  const long kSequences = more && *more ? std::strtol(more, nullptr, 10) : 800;
  // An unpack buffer of 64 bytes: glTexImage from it is left to GL (Mesa checks bounds).
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, kUnpackBuffer);
  track->glBufferData(GL_PIXEL_UNPACK_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  ASSERT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR));
  LevelStats stats;
  long calls = 0, left_to_gl = 0;
  for (long i = 0; i < kSequences; ++i) {
    LevelCalls r(uint64_t(i) + 9100000);
    const int length = 1 + r.below(16);
    for (int k = 0; k < length; ++k) {
      const uint64_t before = t.texture_calls_left_to_gl();
      r.call(track);
      ++calls;
      const GLenum real_error = gl->glGetError(), mine = t.get_error();
      if (t.texture_calls_left_to_gl() != before) {
        ++left_to_gl;  // its error is GL's alone
        continue;
      }
      ASSERT_EQ(real_error, mine) << "sequence " << i << ": glGetError after\n" << r.calls();
    }
    const std::string diff = compare_levels(*gl, t, stats);
    ASSERT_EQ(diff, "") << "sequence " << i << ":\n" << r.calls();
    end_sequence(track);
    ASSERT_EQ(gl->glGetError(), t.get_error());
  }
  std::printf("%ld sequences, %ld calls (%ld left to GL); %ld level queries answered, %ld left to GL\n", kSequences,
              calls, left_to_gl, stats.answered, stats.forwarded);
  // Every fifth call at least is one the tracker applies, and a third of the queries at
  // least are answered (proxies, buffers, levels past kKnownLevels, unknown levels and
  // opaque objects are left to GL; about half are answered).
  EXPECT_LT(left_to_gl, calls * 4 / 5) << "the random calls rarely reach what the tracker applies";
  EXPECT_GT(stats.answered * 2, stats.forwarded) << "too few level queries answered";
}

// Images of every kind of target and immutable storage, then every level pname through
// the local query entries with no child: the values equal Mesa's.
TEST_F(StateTextureLevels, LocalAnswersNeedNoChild) {
  const GLuint cube = 911, array = 912, stored = 913, stored_3d = 914;
  track->glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  track->glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 1, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  track->glBindTexture(GL_TEXTURE_1D_ARRAY, array);
  track->glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_R32F, 64, 5, 0, GL_RED, GL_FLOAT, nullptr);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, stored);
  track->glTexStorage3D(GL_TEXTURE_2D_ARRAY, 4, GL_RGBA16F, 32, 8, 3);
  track->glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 9);  // clamped to the levels
  track->glBindTexture(GL_TEXTURE_3D, stored_3d);
  track->glTextureStorage3D(stored_3d, 3, GL_RGBA8, 16, 4, 8);
  track->glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // immutable
  EXPECT_EQ(gl->glGetError(), t.get_error());
  GlsDispatch local{};
  install_local_queries(&local);
  current_tracking() = {&t, nullptr};  // every answer must come from the tracker
  for (GLuint name : {cube, array, stored, stored_3d})
    for (GLint level = 0; level < 5; ++level)
      for (size_t k = 0; k < kTexLevelPnameCount; ++k) {
        GLint mine = -7, real = -8;
        local.glGetTextureLevelParameteriv(name, level, kTexLevelPnames[k].pname, &mine);
        gl->glGetTextureLevelParameteriv(name, level, kTexLevelPnames[k].pname, &real);
        EXPECT_EQ(mine, real) << name << " level " << level << " " << kTexLevelPnames[k].name;
      }
  for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; ++face) {
    GLfloat mine = -7, real = -8;
    local.glGetTexLevelParameterfv(face, 1, GL_TEXTURE_WIDTH, &mine);
    gl->glGetTexLevelParameterfv(face, 1, GL_TEXTURE_WIDTH, &real);
    EXPECT_EQ(mine, real) << gls_enum_name(face, nullptr);
  }
  for (GLenum pname : {GL_TEXTURE_IMMUTABLE_FORMAT, GL_TEXTURE_IMMUTABLE_LEVELS, GL_TEXTURE_MAX_LEVEL,
                       GL_TEXTURE_VIEW_NUM_LAYERS}) {
    GLint mine = -7, real = -8;
    local.glGetTextureParameteriv(stored, pname, &mine);
    gl->glGetTextureParameteriv(stored, pname, &real);
    EXPECT_EQ(mine, real) << gls_enum_name(pname, nullptr);
  }
  GLint width = 0;
  local.glGetTexLevelParameteriv(GL_TEXTURE_1D_ARRAY, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 64);
  EXPECT_EQ(gl->glGetError(), t.get_error());
}

// Calls the tracker does not apply leave their levels to GL: mipmap generation (the
// whole object), a compressed or copied image, a format not listed, an unpack buffer.
TEST_F(StateTextureLevels, UnfollowedCallsLeaveLevelsToGl) {
  const GLuint mipmapped = 921, copied = 922, unlisted = 923, from_buffer = 924;
  GLint v = 0;
  track->glBindTexture(GL_TEXTURE_2D, mipmapped);
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_TRUE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v));
  track->glGenerateMipmap(GL_TEXTURE_2D);
  EXPECT_FALSE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &v)) << "generated levels: GL's";
  track->glBindTexture(GL_TEXTURE_2D, copied);
  track->glCopyTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 0, 0, 4, 4, 0);
  EXPECT_FALSE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &v)) << "a copied image: GL's";
  track->glBindTexture(GL_TEXTURE_2D, unlisted);
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB565, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, nullptr);
  EXPECT_FALSE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v)) << "a format not listed";
  EXPECT_TRUE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &v)) << "other levels stay known";
  EXPECT_EQ(v, 0);
  track->glBindTexture(GL_TEXTURE_2D, from_buffer);
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 925);
  track->glBufferData(GL_PIXEL_UNPACK_BUFFER, 16, nullptr, GL_STATIC_DRAW);
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // past its end
  EXPECT_EQ(gl->glGetError(), GLenum(GL_INVALID_OPERATION)) << "Mesa checks the buffer's bounds";
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR)) << "left to GL";
  EXPECT_FALSE(t.get_tex_level_parameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v));
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  // Through the local entries the forwarded answers are GL's own.
  GlsDispatch local{};
  install_local_queries(&local);
  for (GLuint name : {mipmapped, copied, unlisted, from_buffer})
    for (GLint level = 0; level < 4; ++level) {
      GLint mine = -7, real = -8;
      local.glGetTextureLevelParameteriv(name, level, GL_TEXTURE_WIDTH, &mine);
      gl->glGetTextureLevelParameteriv(name, level, GL_TEXTURE_WIDTH, &real);
      EXPECT_EQ(mine, real) << name << " level " << level;
    }
  EXPECT_EQ(gl->glGetError(), t.get_error());
}

}  // namespace gls::state::test
