// Every form of the current-attribute setters (glColor3ub, glNormal3s, glTexCoord2iv,
// glVertexAttrib4Nuiv... and their gl.xml aliases) that the tracker follows, called with
// edge and random values through the tracking dispatch into the tracker and OSMesa: the
// current values (GL_CURRENT_COLOR and the others, every texture coordinate set, every
// generic attribute) and the error equal Mesa's bit for bit after each call.
//
// The commands are found, not listed: every gl.xml command of those families that the
// tracking table fills; each is called generically (libffi, as the SPU host forwards
// calls), its arguments made from gl.xml's parameter kinds.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "loader_internal.h"
#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

const std::regex kFamilies(
    "gl(Color[34]|SecondaryColor3|Normal3|TexCoord[1-4]|MultiTexCoord[1-4]|Index|FogCoord|EdgeFlag|"
    "VertexAttrib[1-4]N?)(b|ub|s|us|i|ui|f|d)?v?(ARB|EXT)?");

// One argument's storage (scalars, or the array a pointer parameter points at).
struct Argument {
  alignas(8) unsigned char scalar[8] = {};
  std::vector<unsigned char> array;
  void* pointer = nullptr;
};

size_t kind_size(GlsValueKind kind) {
  switch (kind) {
    case GLS_KIND_BOOLEAN: case GLS_KIND_INT8: case GLS_KIND_UINT8: return 1;
    case GLS_KIND_INT16: case GLS_KIND_UINT16: return 2;
    case GLS_KIND_INT32: case GLS_KIND_UINT32: case GLS_KIND_ENUM: case GLS_KIND_BITFIELD: case GLS_KIND_FLOAT:
      return 4;
    default: return 8;
  }
}

// A value of `kind`: the type's extremes and neighbours of 0 half the time (where the
// conversions round), else uniform over the type (floats and doubles in [-2, 2] and a few
// out-of-range and special values).
void random_value(std::mt19937& rng, GlsValueKind kind, unsigned char* out) {
  auto pick = [&](auto lowest, auto highest) {
    using T = decltype(lowest);
    const T edges[] = {lowest, T(lowest + 1), T(-1), T(0), T(1), T(highest - 1), highest};
    T value = (rng() & 1) ? edges[rng() % std::size(edges)]
                          : T(std::uniform_int_distribution<long long>(lowest, highest)(rng));
    std::memcpy(out, &value, sizeof value);
  };
  switch (kind) {
    case GLS_KIND_BOOLEAN: { GLboolean b = GLboolean(rng() % 3); std::memcpy(out, &b, 1); return; }
    case GLS_KIND_INT8: return pick(std::numeric_limits<GLbyte>::lowest(), std::numeric_limits<GLbyte>::max());
    case GLS_KIND_UINT8: return pick(GLubyte(0), std::numeric_limits<GLubyte>::max());
    case GLS_KIND_INT16: return pick(std::numeric_limits<GLshort>::lowest(), std::numeric_limits<GLshort>::max());
    case GLS_KIND_UINT16: return pick(GLushort(0), std::numeric_limits<GLushort>::max());
    case GLS_KIND_INT32: return pick(std::numeric_limits<GLint>::lowest(), std::numeric_limits<GLint>::max());
    case GLS_KIND_UINT32: return pick(GLuint(0), std::numeric_limits<GLuint>::max());
    case GLS_KIND_FLOAT: case GLS_KIND_DOUBLE: {
      const double specials[] = {0.0, -0.0, 1.0, -1.0, 1e30, -1e30, 3.4e38, 1e300};
      double d = (rng() % 4 == 0) ? specials[rng() % std::size(specials)]
                                  : std::uniform_real_distribution<double>(-2, 2)(rng);
      if (kind == GLS_KIND_FLOAT && std::abs(d) > 3.4e38) d = 0.5;
      if (kind == GLS_KIND_FLOAT) {
        GLfloat f = GLfloat(d);
        std::memcpy(out, &f, sizeof f);
      } else {
        std::memcpy(out, &d, sizeof d);
      }
      return;
    }
    default: FAIL() << "no values for kind " << kind;
  }
}

// A value of `kind` at `at`, exactly (floats with every digit).
std::string shown(GlsValueKind kind, const unsigned char* at) {
  char text[64];
  auto as = [&](auto value) {
    std::memcpy(&value, at, sizeof value);
    return value;
  };
  switch (kind) {
    case GLS_KIND_BOOLEAN: case GLS_KIND_UINT8: return std::to_string(as(GLubyte(0)));
    case GLS_KIND_INT8: return std::to_string(as(GLbyte(0)));
    case GLS_KIND_INT16: return std::to_string(as(GLshort(0)));
    case GLS_KIND_UINT16: return std::to_string(as(GLushort(0)));
    case GLS_KIND_INT32: return std::to_string(as(GLint(0)));
    case GLS_KIND_UINT32: return std::to_string(as(GLuint(0)));
    case GLS_KIND_FLOAT: std::snprintf(text, sizeof text, "%.9g", double(as(GLfloat(0)))); return text;
    case GLS_KIND_DOUBLE: std::snprintf(text, sizeof text, "%.17g", as(GLdouble(0))); return text;
    default: return "?";
  }
}

class StateCurrentAttribVariants : public TrackedMesaTest {
 protected:
  // The current values of both sides; "" when equal bit for bit (NaN aside: none made).
  std::string compare_current_values() {
    std::string out;
    auto compare_floats = [&](const std::string& what, const GLfloat* mesa, const GLfloat* mine, int count) {
      if (std::memcmp(mesa, mine, sizeof(GLfloat) * count) == 0) return;
      out += what + ": Mesa";
      for (int k = 0; k < count; ++k) out += " " + std::to_string(mesa[k]);
      out += ", tracker";
      for (int k = 0; k < count; ++k) out += " " + std::to_string(mine[k]);
      out += "\n";
    };
    const struct { GLenum pname; const char* name; int count; } pnames[] = {
        {GL_CURRENT_COLOR, "GL_CURRENT_COLOR", 4}, {GL_CURRENT_SECONDARY_COLOR, "GL_CURRENT_SECONDARY_COLOR", 4},
        {GL_CURRENT_NORMAL, "GL_CURRENT_NORMAL", 3}, {GL_CURRENT_INDEX, "GL_CURRENT_INDEX", 1},
        {GL_CURRENT_FOG_COORD, "GL_CURRENT_FOG_COORD", 1}, {GL_EDGE_FLAG, "GL_EDGE_FLAG", 1}};
    for (const auto& p : pnames) {
      GLfloat mesa[4] = {}, mine[4] = {};
      gl->glGetFloatv(p.pname, mesa);
      EXPECT_TRUE(t.get_floatv(p.pname, mine)) << p.name;
      compare_floats(p.name, mesa, mine, p.count);
    }
    for (int unit = 0; unit < 8; ++unit) {
      track->glActiveTexture(GL_TEXTURE0 + unit);
      GLfloat mesa[4] = {}, mine[4] = {};
      gl->glGetFloatv(GL_CURRENT_TEXTURE_COORDS, mesa);
      EXPECT_TRUE(t.get_floatv(GL_CURRENT_TEXTURE_COORDS, mine));
      compare_floats("GL_CURRENT_TEXTURE_COORDS of unit " + std::to_string(unit), mesa, mine, 4);
    }
    track->glActiveTexture(GL_TEXTURE0);
    for (GLuint index = 1; index < 16; ++index) {
      GLfloat mesa[4] = {}, mine[4] = {};
      gl->glGetVertexAttribfv(index, GL_CURRENT_VERTEX_ATTRIB, mesa);
      EXPECT_TRUE(t.get_vertex_attribfv(index, GL_CURRENT_VERTEX_ATTRIB, mine));
      compare_floats("GL_CURRENT_VERTEX_ATTRIB of " + std::to_string(index), mesa, mine, 4);
    }
    const GLenum mesa_error = gl->glGetError(), mine_error = t.get_error();
    if (mesa_error != mine_error)
      out += "error: Mesa " + std::to_string(mesa_error) + ", tracker " + std::to_string(mine_error) + "\n";
    return out;
  }

  // One call of `fn` with random arguments through the tracking dispatch; its text.
  std::string call_randomly(int fn, std::mt19937& rng) {
    const GlsFunctionInfo& info = gls_function_table[fn];
    std::vector<Argument> args(info.param_count);
    std::vector<void*> arg_pointers(info.param_count);
    std::string text = std::string(info.name) + "(";
    for (uint32_t k = 0; k < info.param_count; ++k) {
      const GlsParamInfo& param = gls_param_table[info.first_param + k];
      Argument& a = args[k];
      const std::string name = param.name;
      if (param.kind == GLS_KIND_POINTER) {
        const size_t size = kind_size(param.pointee);
        a.array.resize(4 * size);
        text += "{";
        for (int c = 0; c < 4; ++c) {
          random_value(rng, param.pointee, a.array.data() + c * size);
          text += (c ? ", " : "") + shown(param.pointee, a.array.data() + c * size);
        }
        text += "}";
        a.pointer = a.array.data();
        std::memcpy(a.scalar, &a.pointer, sizeof a.pointer);
      } else if (name == "target") {  // glMultiTexCoord: a unit, now and then one past the sets
        const GLenum unit = GL_TEXTURE0 + GLenum(rng() % 9);
        std::memcpy(a.scalar, &unit, sizeof unit);
        text += "GL_TEXTURE" + std::to_string(unit - GL_TEXTURE0);
      } else if (name == "index") {  // a generic attribute: 0 (glVertex) to one past the last
        const GLuint index = GLuint(rng() % 17);
        std::memcpy(a.scalar, &index, sizeof index);
        text += std::to_string(index);
      } else {
        random_value(rng, param.kind, a.scalar);
        text += shown(param.kind, a.scalar);
      }
      arg_pointers[k] = a.scalar;
      text += k + 1 < info.param_count ? ", " : ")";
    }
    GlsCall call{GlsFunctionId(fn), arg_pointers.data(), nullptr};
    forward_call(track, &call);
    return text;
  }
};

TEST_F(StateCurrentAttribVariants, EveryFormSetsTheValuesMesaSets) {
  auto* slots = reinterpret_cast<void* const*>(track);
  auto* mesa_slots = reinterpret_cast<void* const*>(gl);
  std::mt19937 rng(20261218);
  int forms = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    if (!std::regex_match(gls_function_table[fn].name, kFamilies) || !slots[fn]) continue;
    if (!mesa_slots[fn]) continue;  // an alias Mesa does not export (none expected; counted below)
    ++forms;
    std::string previous = "(none)";
    for (int round = 0; round < 60; ++round) {
      const std::string call = call_randomly(fn, rng);
      const std::string differ = compare_current_values();
      ASSERT_EQ(differ, "") << "after " << call << ", before it " << previous;
      previous = call;
    }
  }
  // The families' forms of GL 4.6 and their ARB/EXT aliases (not a count to keep: at
  // least every core form is there).
  EXPECT_GT(forms, 200);
  EXPECT_EQ(compare_state(*gl, t), "");
}

// The families have no form left that the tracker does not follow (glVertexAttribI*/L*
// keep integers and doubles, not in these families: forwarded).
TEST_F(StateCurrentAttribVariants, NoFormOfTheFamiliesIsLeftUntracked) {
  auto* slots = reinterpret_cast<void* const*>(track);
  std::string untracked;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    const std::string name = gls_function_table[fn].name;
    if (std::regex_match(name, kFamilies) && !slots[fn] && name.find("NV") == std::string::npos) untracked += name + " ";
  }
  EXPECT_EQ(untracked, "");
}

}  // namespace
}  // namespace gls::state::test
