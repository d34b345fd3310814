// Names that queries answer: the server's GL answers its own names, and the decoder turns
// them back into the client's before the reply leaves (NameSpaces::to_client,
// wire.toml [names_out], docs/decisions.md "Object names"). A fake server GL whose names
// differ from the client's answers the queries; the application's side is the packer
// with a round trip through a Decoder, as in the send SPU.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_names.h"
#include "glstream/wire_pack.h"

namespace gls::wire {
namespace {

// ---- NameSpaces on its own ---------------------------------------------------------

// Context ids no other test of this program uses (ClientNames is process-wide).
constexpr uint32_t kCtx = 2001, kSharing = 2002, kAlone = 2003;

std::unique_ptr<NameSpaces> with_contexts() {
  auto n = std::make_unique<NameSpaces>();
  n->groups().context_created(kCtx, 0);
  n->groups().context_created(kSharing, kCtx);
  n->groups().context_created(kAlone, 0);
  return n;
}

TEST(ReturnedNames, IdentityWhileNothingIsRenamed) {
  auto n = with_contexts();
  n->bind(kCtx, NameType::kTexture, 1, 1);
  EXPECT_EQ(n->to_client(kCtx, NameType::kTexture, 1), 1u);
  EXPECT_EQ(n->to_client(kCtx, NameType::kTexture, 7), 7u);
  EXPECT_EQ(n->to_client(kCtx, NameType::kTexture, 0), 0u);
}

TEST(ReturnedNames, ServerNamesMapBackPerScopeAndType) {
  auto n = with_contexts();
  // The server made shader 1 itself: the client's shaders 1 and 2 are its 2 and 3.
  n->bind(kCtx, NameType::kShaderProgram, 1, 2);
  n->bind(kCtx, NameType::kShaderProgram, 2, 3);
  EXPECT_EQ(n->to_client(kCtx, NameType::kShaderProgram, 2), 1u);
  EXPECT_EQ(n->to_client(kCtx, NameType::kShaderProgram, 3), 2u);
  EXPECT_EQ(n->to_client(kSharing, NameType::kShaderProgram, 3), 2u);  // the same share group
  // The server's own shader 1: the client's 1 is another object, so it has no name there.
  EXPECT_EQ(n->to_client(kCtx, NameType::kShaderProgram, 1), 0u);
  // Another object type, another share group: untouched.
  EXPECT_EQ(n->to_client(kCtx, NameType::kBuffer, 2), 2u);
  EXPECT_EQ(n->to_client(kAlone, NameType::kShaderProgram, 2), 2u);
  // A name beyond the renamed ones is the same number on both sides.
  EXPECT_EQ(n->to_client(kCtx, NameType::kShaderProgram, 9), 9u);
}

TEST(ReturnedNames, ContainerNamesArePerContext) {
  auto n = with_contexts();
  n->bind(kCtx, NameType::kFramebuffer, 1, 2);
  EXPECT_EQ(n->to_client(kCtx, NameType::kFramebuffer, 2), 1u);
  EXPECT_EQ(n->to_client(kSharing, NameType::kFramebuffer, 2), 2u);
}

TEST(ReturnedNames, AReusedServerNameAnswersItsNewClient) {
  auto n = with_contexts();
  n->bind(kCtx, NameType::kBuffer, 1, 5);
  EXPECT_EQ(n->to_client(kCtx, NameType::kBuffer, 5), 1u);
  // Buffer 1 deleted; GL hands 5 out again, for the client's 3.
  n->bind(kCtx, NameType::kBuffer, 3, 5);
  EXPECT_EQ(n->to_client(kCtx, NameType::kBuffer, 5), 3u);
  EXPECT_EQ(n->to_server(kCtx, NameType::kBuffer, 3), 5u);
  // ...and then for the client's 5 itself: the identity, nothing stored.
  n->bind(kCtx, NameType::kBuffer, 5, 5);
  EXPECT_EQ(n->to_client(kCtx, NameType::kBuffer, 5), 5u);
  EXPECT_EQ(n->to_server(kCtx, NameType::kBuffer, 5), 5u);
}

TEST(ReturnedNames, ARenamingReplacedByTheIdentityLeavesNoReverseEntry) {
  auto n = with_contexts();
  n->bind(kCtx, NameType::kTexture, 4, 8);
  n->bind(kCtx, NameType::kTexture, 4, 4);  // a create record for 4 again (a hostile stream)
  EXPECT_EQ(n->to_server(kCtx, NameType::kTexture, 4), 4u);
  EXPECT_EQ(n->to_client(kCtx, NameType::kTexture, 8), 8u);
  EXPECT_EQ(n->to_client(kCtx, NameType::kTexture, 4), 4u);
}

// ---- Replies through the decoder --------------------------------------------------

// The "server": every name the application's objects get is its own + 10 (textures,
// buffers, framebuffers, renderbuffers) or 50 + (shaders and programs).
constexpr GLuint kShift = 10;
GLuint next_shader = 50;
GLuint bound_texture = 0, bound_buffer = 0, current_program = 0, bound_framebuffer = 0;
GLuint attached_texture = 0;  // the one attachment of the bound framebuffer
GLuint attached_shaders[2] = {};

void GLAPIENTRY s_GenTextures(GLsizei n, GLuint* t) {
  static GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) t[i] = kShift + next++;
}
void GLAPIENTRY s_GenBuffers(GLsizei n, GLuint* b) {
  static GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) b[i] = kShift + next++;
}
void GLAPIENTRY s_GenFramebuffers(GLsizei n, GLuint* f) {
  static GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) f[i] = kShift + next++;
}
GLuint GLAPIENTRY s_CreateShader(GLenum) { return next_shader++; }
GLuint GLAPIENTRY s_CreateProgram() { return next_shader++; }
void GLAPIENTRY s_BindTexture(GLenum, GLuint t) { bound_texture = t; }
void GLAPIENTRY s_BindBuffer(GLenum, GLuint b) { bound_buffer = b; }
void GLAPIENTRY s_UseProgram(GLuint p) { current_program = p; }
void GLAPIENTRY s_BindFramebuffer(GLenum, GLuint f) { bound_framebuffer = f; }
void GLAPIENTRY s_FramebufferTexture2D(GLenum, GLenum, GLenum, GLuint t, GLint) { attached_texture = t; }
void GLAPIENTRY s_AttachShader(GLuint, GLuint s) {
  attached_shaders[attached_shaders[0] ? 1 : 0] = s;
}
// The answers GL gives: the bound names for the binding pnames, GL_VIEWPORT's numbers
// (which happen to equal server names) for a pname that is not a name.
GLint answer(GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_BINDING_2D: return GLint(bound_texture);
    case GL_ARRAY_BUFFER_BINDING: return GLint(bound_buffer);
    case GL_CURRENT_PROGRAM: return GLint(current_program);
    case GL_DRAW_FRAMEBUFFER_BINDING: return GLint(bound_framebuffer);
    case GL_TEXTURE_BINDING_3D: return 99;  // a texture the server made itself
    case GL_TEXTURE_BINDING_1D: return 1;   // one it made itself as 1, where the client's 1 is its 11
    default: return GLint(kShift + 1);
  }
}
void GLAPIENTRY s_GetIntegerv(GLenum pname, GLint* v) {
  if (pname == GL_VIEWPORT) {
    for (int i = 0; i < 4; ++i) v[i] = GLint(kShift + 1 + i);
    return;
  }
  v[0] = answer(pname);
}
void GLAPIENTRY s_GetFloatv(GLenum pname, GLfloat* v) {
  if (pname == GL_VIEWPORT) {
    for (int i = 0; i < 4; ++i) v[i] = GLfloat(kShift + 1 + i);
    return;
  }
  v[0] = GLfloat(answer(pname));
}
void GLAPIENTRY s_GetDoublev(GLenum pname, GLdouble* v) { v[0] = GLdouble(answer(pname)); }
void GLAPIENTRY s_GetInteger64v(GLenum pname, GLint64* v) { v[0] = answer(pname); }
void GLAPIENTRY s_GetIntegeri_v(GLenum target, GLuint, GLint* v) {
  if (target == GL_UNIFORM_BUFFER_BINDING) v[0] = GLint(bound_buffer);
}
void GLAPIENTRY s_GetAttachedShaders(GLuint, GLsizei max, GLsizei* count, GLuint* shaders) {
  GLsizei n = 0;
  for (GLuint s : attached_shaders)
    if (s && n < max) shaders[n++] = s;
  if (count) *count = n;
}
void GLAPIENTRY s_GetFramebufferAttachmentParameteriv(GLenum, GLenum, GLenum pname, GLint* v) {
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) *v = attached_texture ? GL_TEXTURE : GL_NONE;
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) *v = GLint(attached_texture);
}
void GLAPIENTRY s_ignore_context(GLuint, GLuint, const GLint*) {}
void GLAPIENTRY s_ignore_current(GLuint, GLuint, GLuint) {}

GlsDispatch server{};
GlsDispatch packing{};
std::unique_ptr<Decoder> decoder;
std::vector<uint8_t> reply;
std::string failure;

PackContext& context() {
  static PackContext ctx;
  return ctx;
}

void decode_pending(PackContext& ctx) {
  auto parts = ctx.writer.pending_parts();
  auto keep = [](void*, std::span<const uint8_t> p) { reply.assign(p.begin(), p.end()); };
  auto r = decoder->decode(InMessage{parts}, 0, keep, nullptr);
  if (!r) failure = r.error().message;
  ctx.writer.clear();
}

Result<std::span<const uint8_t>> round_trip(PackContext& ctx) {
  reply.clear();
  decode_pending(ctx);
  return std::span<const uint8_t>(reply);
}

class ReturnedNamesReplies : public ::testing::Test {
 protected:
  void SetUp() override {
    server.glGenTextures = s_GenTextures;
    server.glGenBuffers = s_GenBuffers;
    server.glGenFramebuffers = s_GenFramebuffers;
    server.glCreateShader = s_CreateShader;
    server.glCreateProgram = s_CreateProgram;
    server.glBindTexture = s_BindTexture;
    server.glBindBuffer = s_BindBuffer;
    server.glUseProgram = s_UseProgram;
    server.glBindFramebuffer = s_BindFramebuffer;
    server.glFramebufferTexture2D = s_FramebufferTexture2D;
    server.glAttachShader = s_AttachShader;
    server.glGetIntegerv = s_GetIntegerv;
    server.glGetFloatv = s_GetFloatv;
    server.glGetDoublev = s_GetDoublev;
    server.glGetInteger64v = s_GetInteger64v;
    server.glGetIntegeri_v = s_GetIntegeri_v;
    server.glGetAttachedShaders = s_GetAttachedShaders;
    server.glGetFramebufferAttachmentParameteriv = s_GetFramebufferAttachmentParameteriv;
    server.glsContextCreate = s_ignore_context;
    server.glsMakeCurrent = s_ignore_current;
    decoder = std::make_unique<Decoder>(server, std::make_shared<NameSpaces>());
    set_pack_context_provider(context);
    context().fallback = &server;
    context().record_done = decode_pending;
    context().round_trip = round_trip;
    context().transport_failed = [](PackContext&, const Error& e) { failure = e.message; };
    context().unpackable = [](PackContext&, GlsFunctionId fn) { failure = gls_function_table[fn].name; };
    fill_pack_dispatch(&packing);
    failure.clear();
  }
};

constexpr GLuint kApp = 2101;
const GLint kNoAttribs[] = {0};

TEST_F(ReturnedNamesReplies, BindingsAnswerTheClientsNames) {
  packing.glsContextCreate(kApp, 0, kNoAttribs);
  packing.glsMakeCurrent(1, 1, kApp);
  GLuint t[2], b[1];
  packing.glGenTextures(2, t);
  packing.glGenBuffers(1, b);
  packing.glBindTexture(GL_TEXTURE_2D, t[1]);
  packing.glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  ASSERT_EQ(bound_texture, kShift + t[1]);  // the server's own names are in use there
  GLint i = -1;
  packing.glGetIntegerv(GL_TEXTURE_BINDING_2D, &i);
  EXPECT_EQ(i, GLint(t[1]));
  packing.glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &i);
  EXPECT_EQ(i, GLint(b[0]));
  GLfloat f = -1;
  packing.glGetFloatv(GL_TEXTURE_BINDING_2D, &f);
  EXPECT_EQ(f, GLfloat(t[1]));
  GLdouble d = -1;
  packing.glGetDoublev(GL_TEXTURE_BINDING_2D, &d);
  EXPECT_EQ(d, GLdouble(t[1]));
  GLint64 l = -1;
  packing.glGetInteger64v(GL_ARRAY_BUFFER_BINDING, &l);
  EXPECT_EQ(l, GLint64(b[0]));
  packing.glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &i);
  EXPECT_EQ(i, GLint(b[0]));
  // A texture the server made itself, with a number no client texture was renamed from.
  packing.glGetIntegerv(GL_TEXTURE_BINDING_3D, &i);
  EXPECT_EQ(i, 99);
  // ...and one whose number is the client's texture 1, which is another object: the
  // client has no name for it (docs/decisions.md "Object names").
  packing.glGetIntegerv(GL_TEXTURE_BINDING_1D, &i);
  EXPECT_EQ(i, 0);
  // GL_VIEWPORT's values are not names: they come back as GL wrote them, although
  // kShift + 1 is the server's name of the client's texture 1.
  GLint viewport[4];
  packing.glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], GLint(kShift + 1));
  GLfloat viewport_f[4];
  packing.glGetFloatv(GL_VIEWPORT, viewport_f);
  EXPECT_EQ(viewport_f[3], GLfloat(kShift + 4));
  EXPECT_EQ(failure, "");
}

TEST_F(ReturnedNamesReplies, ArraysProgramsAndAttachments) {
  constexpr GLuint kOther = 2102;
  packing.glsContextCreate(kOther, 0, kNoAttribs);
  packing.glsMakeCurrent(1, 1, kOther);
  const GLuint vs = packing.glCreateShader(GL_VERTEX_SHADER);
  const GLuint fs = packing.glCreateShader(GL_FRAGMENT_SHADER);
  const GLuint program = packing.glCreateProgram();
  packing.glAttachShader(program, vs);
  packing.glAttachShader(program, fs);
  packing.glUseProgram(program);
  ASSERT_NE(current_program, program);  // renamed on the server
  GLuint shaders[4] = {7, 7, 7, 7};
  GLsizei count = -1;
  packing.glGetAttachedShaders(program, 4, &count, shaders);
  ASSERT_EQ(count, 2);
  EXPECT_EQ(shaders[0], vs);
  EXPECT_EQ(shaders[1], fs);
  EXPECT_EQ(shaders[2], 7u);  // not written by GL: the application's memory as it was
  GLint i = -1;
  packing.glGetIntegerv(GL_CURRENT_PROGRAM, &i);
  EXPECT_EQ(i, GLint(program));

  GLuint fbo = 0, tex = 0;
  packing.glGenFramebuffers(1, &fbo);
  packing.glGenTextures(1, &tex);
  packing.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  packing.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  packing.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &i);
  EXPECT_EQ(i, GLint(fbo));
  packing.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                                GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &i);
  EXPECT_EQ(i, GLint(tex));
  packing.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                                GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &i);
  EXPECT_EQ(i, GL_TEXTURE);  // the type itself is not a name
  EXPECT_EQ(failure, "");
}

}  // namespace
}  // namespace gls::wire
