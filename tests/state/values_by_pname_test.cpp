// The "values by pname" setters (glMaterialfv, glLightfv, glFogfv, glTexEnvfv, glTexGenfv,
// glTexParameterfv, glPointParameterfv, ...) read only as many values as their pname holds:
// a display list's record, or an application's array for a scalar pname, holds no more
// (ASan found glLightfv reading 4 values of GL_SPOT_EXPONENT's record). Every GL enum goes
// in as the pname, with a heap array of exactly the values that pname holds (the largest
// count of a tracked field of that pname, or what the few pnames that set several fields
// take; 1 for every other enum): under ASan a read past it is a heap-buffer-overflow.
// Tracker only (no GL): what is tested is what the tracker reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <set>
#include <string>

#include "glstream/gl_api_info.h"
#include "state_oracle.h"

namespace gls::state::test {
namespace {

// The values `pname` holds as a setter's argument.
int values_of(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT_AND_DIFFUSE:  // (two 4-value fields)
    case GL_TEXTURE_BORDER_COLOR:  // (texture object state, not fields)
    case GL_TEXTURE_SWIZZLE_RGBA:
      return 4;
    default: break;
  }
  int n = 1;
  for (const FieldInfo& f : kFields)
    if (f.pname == pname) n = std::max(n, int(f.count));
  return n;
}

template <typename T>
std::unique_ptr<T[]> heap_values(GLenum pname) {
  const int n = values_of(pname);
  std::unique_ptr<T[]> v(new T[size_t(n)]);
  for (int i = 0; i < n; ++i) v[size_t(i)] = T(1);
  return v;
}

TEST(StateValuesByPname, SettersReadOnlyThePnamesValues) {
  std::set<GLenum> pnames;
  for (size_t i = 0; i < gls_enum_count; ++i)
    if (gls_enum_table[i].value <= 0xFFFFFFFFu) pnames.insert(GLenum(gls_enum_table[i].value));
  Context t = fresh_context();
  GLuint texture = 7;  // (glGenTextures is followed after GL wrote the names: these)
  t.glGenTextures(1, &texture);
  t.glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  // Each setter with its other arguments fixed to valid ones.
  using Call = std::function<void(GLenum)>;
  const std::pair<const char*, Call> setters[] = {
      {"glMaterialfv", [&](GLenum p) { t.glMaterialfv(GL_FRONT_AND_BACK, p, heap_values<GLfloat>(p).get()); }},
      {"glMaterialiv", [&](GLenum p) { t.glMaterialiv(GL_FRONT_AND_BACK, p, heap_values<GLint>(p).get()); }},
      {"glLightfv", [&](GLenum p) { t.glLightfv(GL_LIGHT1, p, heap_values<GLfloat>(p).get()); }},
      {"glLightiv", [&](GLenum p) { t.glLightiv(GL_LIGHT1, p, heap_values<GLint>(p).get()); }},
      {"glLightModelfv", [&](GLenum p) { t.glLightModelfv(p, heap_values<GLfloat>(p).get()); }},
      {"glLightModeliv", [&](GLenum p) { t.glLightModeliv(p, heap_values<GLint>(p).get()); }},
      {"glFogfv", [&](GLenum p) { t.glFogfv(p, heap_values<GLfloat>(p).get()); }},
      {"glFogiv", [&](GLenum p) { t.glFogiv(p, heap_values<GLint>(p).get()); }},
      {"glPointParameterfv", [&](GLenum p) { t.glPointParameterfv(p, heap_values<GLfloat>(p).get()); }},
      {"glPointParameteriv", [&](GLenum p) { t.glPointParameteriv(p, heap_values<GLint>(p).get()); }},
      {"glPatchParameterfv", [&](GLenum p) { t.glPatchParameterfv(p, heap_values<GLfloat>(p).get()); }},
      {"glTexGenfv", [&](GLenum p) { t.glTexGenfv(GL_S, p, heap_values<GLfloat>(p).get()); }},
      {"glTexGeniv", [&](GLenum p) { t.glTexGeniv(GL_T, p, heap_values<GLint>(p).get()); }},
      {"glTexGendv", [&](GLenum p) { t.glTexGendv(GL_Q, p, heap_values<GLdouble>(p).get()); }},
      {"glTexParameterfv", [&](GLenum p) { t.glTexParameterfv(GL_TEXTURE_2D, p, heap_values<GLfloat>(p).get()); }},
      {"glTexParameteriv", [&](GLenum p) { t.glTexParameteriv(GL_TEXTURE_3D, p, heap_values<GLint>(p).get()); }},
      {"glTexParameterIiv", [&](GLenum p) { t.glTexParameterIiv(GL_TEXTURE_2D, p, heap_values<GLint>(p).get()); }},
      {"glTexParameterIuiv", [&](GLenum p) { t.glTexParameterIuiv(GL_TEXTURE_1D, p, heap_values<GLuint>(p).get()); }},
      {"glTextureParameterfv", [&](GLenum p) { t.glTextureParameterfv(texture, p, heap_values<GLfloat>(p).get()); }},
      {"glTextureParameteriv", [&](GLenum p) { t.glTextureParameteriv(texture, p, heap_values<GLint>(p).get()); }},
  };
  long calls = 0;
  for (const auto& [name, call] : setters) {
    for (GLenum p : pnames) {
      SCOPED_TRACE(std::string(name) + " " + std::to_string(p));
      call(p);
      ++calls;
    }
  }
  // The texture environment of each of its targets.
  for (GLenum target : {GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL, GL_POINT_SPRITE})
    for (GLenum p : pnames) {
      t.glTexEnvfv(target, p, heap_values<GLfloat>(p).get());
      t.glTexEnviv(target, p, heap_values<GLint>(p).get());
      calls += 2;
    }
  t.get_error();
  EXPECT_GT(calls, 20L * long(pnames.size()));  // every setter saw every enum
}

}  // namespace
}  // namespace gls::state::test
