// glGetString/glGetStringi/GL_NUM_EXTENSIONS answered from the strings a server gives in
// its handshake: filled from a real Mesa context, the local answers (and errors) must be
// Mesa's, through the local-query dispatch with no child to ask.
#include <gtest/gtest.h>

#include <cstring>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

std::string text(const GLubyte* s) { return s ? reinterpret_cast<const char*>(s) : "(null)"; }

ServerStrings strings_of(const GlsDispatch& gl) {
  ServerStrings s;
  s.vendor = text(gl.glGetString(GL_VENDOR));
  s.renderer = text(gl.glGetString(GL_RENDERER));
  s.version = text(gl.glGetString(GL_VERSION));
  s.shading_language_version = text(gl.glGetString(GL_SHADING_LANGUAGE_VERSION));
  s.extensions_string = text(gl.glGetString(GL_EXTENSIONS));
  GLint n = 0;
  gl.glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) s.extensions.push_back(text(gl.glGetStringi(GL_EXTENSIONS, GLuint(i))));
  return s;
}

TEST(StateStrings, LocalAnswersEqualTheServersGl) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  Context t = fresh_context();
  bool answered = true;
  EXPECT_EQ(t.get_string(GL_VERSION, &answered), nullptr);
  EXPECT_FALSE(answered) << "answered before the handshake";
  t.set_server_strings(strings_of(gl));
  ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  ASSERT_GT(t.values().viewport[0][2], 0.0f);

  GlsDispatch local{};  // no child: every answer must be local
  install_local_queries(&local);
  current_tracking() = {&t, nullptr};
  for (GLenum name : {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION, GL_EXTENSIONS}) {
    EXPECT_EQ(text(local.glGetString(name)), text(gl.glGetString(name))) << name;
    EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
  }
  GLint n = 0, mine = -1;
  gl.glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  local.glGetIntegerv(GL_NUM_EXTENSIONS, &mine);
  EXPECT_EQ(mine, n);
  EXPECT_GT(n, 0);
  GLint64 mine64 = -1;
  GLfloat minef = -1;
  GLboolean mineb = GL_FALSE;
  local.glGetInteger64v(GL_NUM_EXTENSIONS, &mine64);
  local.glGetFloatv(GL_NUM_EXTENSIONS, &minef);
  local.glGetBooleanv(GL_NUM_EXTENSIONS, &mineb);
  EXPECT_EQ(mine64, n);
  EXPECT_EQ(minef, GLfloat(n));
  EXPECT_EQ(mineb, GL_TRUE);
  for (GLint i = 0; i < n; ++i)
    ASSERT_EQ(text(local.glGetStringi(GL_EXTENSIONS, GLuint(i))), text(gl.glGetStringi(GL_EXTENSIONS, GLuint(i))));
  // Errors as Mesa raises them.
  struct Case {
    bool indexed;
    GLenum name;
    GLuint index;
  };
  for (const Case c : {Case{false, 0x1234, 0}, Case{true, GL_EXTENSIONS, GLuint(n)}, Case{true, GL_VENDOR, 0},
                       Case{true, GL_EXTENSIONS, 0xFFFFFFFFu}}) {
    const GLubyte* real_s = c.indexed ? gl.glGetStringi(c.name, c.index) : gl.glGetString(c.name);
    const GLenum real_error = gl.glGetError();
    const GLubyte* mine_s = c.indexed ? local.glGetStringi(c.name, c.index) : local.glGetString(c.name);
    EXPECT_EQ(mine_s == nullptr, real_s == nullptr) << c.name << " " << c.index;
    EXPECT_EQ(t.get_error(), real_error) << c.name << " " << c.index;
  }
  current_tracking() = {};
}

}  // namespace
}  // namespace gls::state::test
