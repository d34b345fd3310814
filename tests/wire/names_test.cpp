// Object names: the client allocates them (no round trip) and the decoder translates
// every later use to the names the server's GL chose, per share group (per context for
// container objects); GLsync travels as an id.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_names.h"
#include "glstream/wire_pack.h"

namespace gls::wire {
namespace {

// The "server": a GL whose names differ from the client's.
GLuint next_server_texture = 100;
GLuint bound_texture = 0;
std::vector<GLuint> deleted;
GLuint attached_program = 0, attached_shader = 0;
GLuint bound_framebuffer = 0;
GLsync waited = nullptr;
int lists_made = 0;

void GLAPIENTRY server_GenTextures(GLsizei n, GLuint* t) {
  for (GLsizei i = 0; i < n; ++i) t[i] = next_server_texture++;
}
void GLAPIENTRY server_BindTexture(GLenum, GLuint t) { bound_texture = t; }
void GLAPIENTRY server_DeleteTextures(GLsizei n, const GLuint* t) { deleted.assign(t, t + n); }
GLuint GLAPIENTRY server_CreateShader(GLenum) { return 50; }
GLuint GLAPIENTRY server_CreateProgram() { return 60; }
void GLAPIENTRY server_AttachShader(GLuint p, GLuint s) { attached_program = p, attached_shader = s; }
void GLAPIENTRY server_GenFramebuffers(GLsizei n, GLuint* f) {
  for (GLsizei i = 0; i < n; ++i) f[i] = 9;
}
void GLAPIENTRY server_BindFramebuffer(GLenum, GLuint f) { bound_framebuffer = f; }
GLsync GLAPIENTRY server_FenceSync(GLenum, GLbitfield) { return reinterpret_cast<GLsync>(uintptr_t{0x1234}); }
void GLAPIENTRY server_WaitSync(GLsync s, GLbitfield, GLuint64) { waited = s; }
GLuint GLAPIENTRY server_GenLists(GLsizei) { return 77; }
void GLAPIENTRY server_NewList(GLuint, GLenum) { ++lists_made; }
void GLAPIENTRY server_EndList() {}
void GLAPIENTRY server_ignore_context(GLuint, GLuint, const GLint*) {}
void GLAPIENTRY server_ignore_current(GLuint, GLuint, GLuint) {}

GlsDispatch server{};
GlsDispatch packing{};
std::shared_ptr<NameSpaces> names = std::make_shared<NameSpaces>();
std::unique_ptr<Decoder> decoder;
std::string failure;

PackContext& context() {
  static PackContext ctx;
  return ctx;
}

void decode_now(PackContext& ctx) {
  auto parts = ctx.writer.pending_parts();
  auto r = decoder->decode(InMessage{parts}, 0, nullptr, nullptr);
  if (!r) failure = r.error().message;
  ctx.writer.clear();
}

class Names : public ::testing::Test {
 protected:
  void SetUp() override {
    server.glGenTextures = server_GenTextures;
    server.glBindTexture = server_BindTexture;
    server.glDeleteTextures = server_DeleteTextures;
    server.glCreateShader = server_CreateShader;
    server.glCreateProgram = server_CreateProgram;
    server.glAttachShader = server_AttachShader;
    server.glGenFramebuffers = server_GenFramebuffers;
    server.glBindFramebuffer = server_BindFramebuffer;
    server.glFenceSync = server_FenceSync;
    server.glWaitSync = server_WaitSync;
    server.glGenLists = server_GenLists;
    server.glNewList = server_NewList;
    server.glEndList = server_EndList;
    server.glsContextCreate = server_ignore_context;
    server.glsMakeCurrent = server_ignore_current;
    decoder = std::make_unique<Decoder>(server, names);
    set_pack_context_provider(context);
    context().fallback = &server;
    context().record_done = decode_now;
    context().unpackable = [](PackContext&, GlsFunctionId fn) { failure = gls_function_table[fn].name; };
    fill_pack_dispatch(&packing);
    failure.clear();
  }
};

// Context ids no other test of this program uses (ClientNames is process-wide).
constexpr GLuint kFirst = 1001, kShared = 1002, kOther = 1003;
const GLint kNoAttribs[] = {0};

TEST_F(Names, UsesAreTranslatedPerShareGroup) {
  packing.glsContextCreate(kFirst, 0, kNoAttribs);
  packing.glsContextCreate(kShared, kFirst, kNoAttribs);
  packing.glsContextCreate(kOther, 0, kNoAttribs);
  packing.glsMakeCurrent(1, 1, kFirst);
  GLuint t[2] = {};
  packing.glGenTextures(2, t);
  EXPECT_EQ(t[0], 1u);  // the client's names, at once
  EXPECT_EQ(t[1], 2u);
  packing.glBindTexture(GL_TEXTURE_2D, t[1]);
  EXPECT_EQ(bound_texture, 101u);  // GL's name for it
  packing.glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(bound_texture, 0u);

  packing.glsMakeCurrent(1, 1, kShared);  // same share group: same textures
  packing.glBindTexture(GL_TEXTURE_2D, t[0]);
  EXPECT_EQ(bound_texture, 100u);
  packing.glsMakeCurrent(1, 1, kOther);  // another group: its own namespace
  packing.glBindTexture(GL_TEXTURE_2D, 1);
  EXPECT_EQ(bound_texture, 1u);

  packing.glsMakeCurrent(1, 1, kShared);
  packing.glDeleteTextures(2, t);
  EXPECT_EQ(deleted, (std::vector<GLuint>{100, 101}));
  EXPECT_EQ(failure, "");
}

TEST_F(Names, ShadersProgramsSyncsAndContainers) {
  packing.glsMakeCurrent(1, 1, kFirst);
  GLuint shader = packing.glCreateShader(GL_VERTEX_SHADER);
  GLuint program = packing.glCreateProgram();
  EXPECT_NE(shader, program);  // one namespace for both, as in GL
  packing.glAttachShader(program, shader);
  EXPECT_EQ(attached_program, 60u);
  EXPECT_EQ(attached_shader, 50u);

  GLsync s = packing.glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  EXPECT_NE(s, nullptr);
  packing.glWaitSync(s, 0, GL_TIMEOUT_IGNORED);
  EXPECT_EQ(waited, reinterpret_cast<GLsync>(uintptr_t{0x1234}));

  GLuint fbo = 0;
  packing.glGenFramebuffers(1, &fbo);
  packing.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  EXPECT_EQ(bound_framebuffer, 9u);
  packing.glsMakeCurrent(1, 1, kShared);  // framebuffers are per context, not shared
  packing.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  EXPECT_EQ(bound_framebuffer, fbo);
  EXPECT_EQ(failure, "");
}

TEST_F(Names, DisplayListsKeepTheClientsNames) {
  packing.glsMakeCurrent(1, 1, kOther);
  lists_made = 0;
  GLuint base = packing.glGenLists(3);
  EXPECT_NE(base, 0u);
  // GL chose 77: the client's three names are made lists too, and used verbatim.
  EXPECT_EQ(lists_made, 3);
  EXPECT_EQ(failure, "");
}

}  // namespace
}  // namespace gls::wire
