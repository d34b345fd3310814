// An OpenGL 3.3 core-profile program: glXCreateContextAttribsARB, a VAO with a
// VBO and an element buffer, GLSL 330 shaders, a std140 uniform block fed by a
// UBO bound with glBindBufferBase (updated with glBufferSubData between draws),
// rendering into an FBO (colour texture + depth renderbuffer) and then drawing
// that texture on a quad into the default framebuffer.
// GL 1.1 functions are called directly; everything newer is obtained through
// glXGetProcAddressARB, as core apps do.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "app_common.h"
#include "gl_program.h"

namespace {

const char* kProgram = "core33";

#define GL_FUNCTIONS(X)                                                              \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                                     \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                               \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                               \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                               \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                               \
  X(PFNGLBUFFERSUBDATAPROC, glBufferSubData)                                         \
  X(PFNGLBINDBUFFERBASEPROC, glBindBufferBase)                                       \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)                     \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                         \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                               \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, glGetUniformBlockIndex)                           \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, glUniformBlockBinding)                             \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                               \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                                                 \
  X(PFNGLUNIFORM1FPROC, glUniform1f)                                                 \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                                         \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                                     \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                                     \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)                           \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                               \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                                   \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                             \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)                     \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)

APPS_GL_TABLE(GL_FUNCTIONS);
Gl gl;

const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
layout(std140) uniform Transforms {
  mat4 mvp;
  vec4 tint;
};
out vec3 v_colour;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  v_colour = colour * tint.rgb;
}
)";
const char* kSceneFragment = R"(#version 330 core
in vec3 v_colour;
out vec4 fragment;
void main() { fragment = vec4(v_colour, 1.0); }
)";
const char* kQuadVertex = R"(#version 330 core
in vec2 position;
in vec2 uv;
out vec2 v_uv;
void main() {
  gl_Position = vec4(position, 0.0, 1.0);
  v_uv = uv;
}
)";
const char* kQuadFragment = R"(#version 330 core
uniform sampler2D image;
uniform float fade;
in vec2 v_uv;
out vec4 fragment;
void main() {
  vec3 c = texture(image, v_uv).rgb;
  // Darken towards the edges, so the quad is visibly a post-process.
  vec2 d = v_uv - vec2(0.5);
  fragment = vec4(c * (1.0 - fade * dot(d, d)) + vec3(0.0, 0.0, 0.08), 1.0);
}
)";

struct Mat4 {
  float m[16];  // column-major
};

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
      r.m[c * 4 + row] = s;
    }
  return r;
}

Mat4 perspective(float fovy_degrees, float aspect, float near, float far) {
  float f = 1.0f / std::tan(fovy_degrees * float(M_PI) / 360.0f);
  Mat4 r{};
  r.m[0] = f / aspect;
  r.m[5] = f;
  r.m[10] = (far + near) / (near - far);
  r.m[11] = -1.0f;
  r.m[14] = 2.0f * far * near / (near - far);
  return r;
}

Mat4 translate_rotate(float x, float y, float z, float yaw, float pitch) {
  float cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  // R = Rx(pitch) * Ry(yaw), then translation.
  Mat4 r{};
  r.m[0] = cy;
  r.m[1] = sp * sy;
  r.m[2] = -cp * sy;
  r.m[4] = 0;
  r.m[5] = cp;
  r.m[6] = sp;
  r.m[8] = sy;
  r.m[9] = -sp * cy;
  r.m[10] = cp * cy;
  r.m[12] = x;
  r.m[13] = y;
  r.m[14] = z;
  r.m[15] = 1;
  return r;
}

struct Scene {
  GLuint scene_program = 0, quad_program = 0;
  GLuint cube_vao = 0, cube_vbo = 0, cube_ebo = 0, ubo = 0;
  GLuint quad_vao = 0, quad_vbo = 0;
  GLuint fbo = 0, colour_texture = 0, depth_renderbuffer = 0;
  GLint fade_location = -1;
};

const int kFboSize = 128;
const GLuint kTransformsBinding = 1;

struct Transforms {  // std140 layout of the uniform block
  float mvp[16];
  float tint[4];
};

bool create_scene(Scene& s, std::string& error) {
  s.scene_program = apps::link_program(kSceneVertex, kSceneFragment, "scene", {}, error);
  // The quad shader has no layout qualifiers.
  s.quad_program = apps::link_program(kQuadVertex, kQuadFragment, "quad", {{0, "position"}, {1, "uv"}}, error);
  if (!s.scene_program || !s.quad_program) return false;

  GLuint block = gl.glGetUniformBlockIndex(s.scene_program, "Transforms");
  if (block == GL_INVALID_INDEX) {
    error = "uniform block 'Transforms' not found";
    return false;
  }
  gl.glUniformBlockBinding(s.scene_program, block, kTransformsBinding);
  gl.glUseProgram(s.quad_program);
  gl.glUniform1i(gl.glGetUniformLocation(s.quad_program, "image"), 0);
  s.fade_location = gl.glGetUniformLocation(s.quad_program, "fade");

  // A cube with a colour per corner: 8 interleaved vertices, 36 indices.
  const float cube[8][6] = {{-1, -1, -1, 0.1f, 0.1f, 0.9f}, {1, -1, -1, 0.9f, 0.1f, 0.1f},
                            {1, 1, -1, 0.9f, 0.9f, 0.1f},   {-1, 1, -1, 0.1f, 0.9f, 0.1f},
                            {-1, -1, 1, 0.9f, 0.1f, 0.9f},  {1, -1, 1, 0.1f, 0.9f, 0.9f},
                            {1, 1, 1, 0.95f, 0.95f, 0.95f}, {-1, 1, 1, 0.5f, 0.3f, 0.1f}};
  const uint16_t indices[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  gl.glGenVertexArrays(1, &s.cube_vao);
  gl.glBindVertexArray(s.cube_vao);
  gl.glGenBuffers(1, &s.cube_vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, s.cube_vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof cube, cube, GL_STATIC_DRAW);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<void*>(3 * sizeof(float)));
  gl.glEnableVertexAttribArray(0);
  gl.glEnableVertexAttribArray(1);
  gl.glGenBuffers(1, &s.cube_ebo);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.cube_ebo);  // recorded in the VAO
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);

  gl.glGenBuffers(1, &s.ubo);
  gl.glBindBuffer(GL_UNIFORM_BUFFER, s.ubo);
  gl.glBufferData(GL_UNIFORM_BUFFER, sizeof(Transforms), nullptr, GL_DYNAMIC_DRAW);
  gl.glBindBufferBase(GL_UNIFORM_BUFFER, kTransformsBinding, s.ubo);

  // The post-process quad: a triangle strip, slightly inset from the window.
  const float quad[4][4] = {{-0.9f, -0.9f, 0, 0}, {0.9f, -0.9f, 1, 0},
                            {-0.9f, 0.9f, 0, 1},  {0.9f, 0.9f, 1, 1}};
  gl.glGenVertexArrays(1, &s.quad_vao);
  gl.glBindVertexArray(s.quad_vao);
  gl.glGenBuffers(1, &s.quad_vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, s.quad_vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  gl.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                           reinterpret_cast<void*>(2 * sizeof(float)));
  gl.glEnableVertexAttribArray(0);
  gl.glEnableVertexAttribArray(1);
  gl.glBindVertexArray(0);

  // The offscreen target.
  glGenTextures(1, &s.colour_texture);
  glBindTexture(GL_TEXTURE_2D, s.colour_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kFboSize, kFboSize, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.glGenRenderbuffers(1, &s.depth_renderbuffer);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, s.depth_renderbuffer);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kFboSize, kFboSize);
  gl.glGenFramebuffers(1, &s.fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                            s.colour_texture, 0);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                               s.depth_renderbuffer);
  GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error = "the FBO is incomplete: status " + std::to_string(status);
    return false;
  }
  return apps::check_gl_errors("creating the scene", error);
}

void draw_frame(const apps::Options& options, int frame, const Scene& s) {
  // Pass 1: two spinning cubes into the FBO; the UBO is rewritten between draws.
  gl.glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  glViewport(0, 0, kFboSize, kFboSize);
  glClearColor(0.15f, 0.12f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  apps::apply_polygon_mode(options);
  gl.glUseProgram(s.scene_program);
  gl.glBindVertexArray(s.cube_vao);
  gl.glBindBuffer(GL_UNIFORM_BUFFER, s.ubo);
  Mat4 projection = perspective(50.0f, 1.0f, 0.5f, 20.0f);
  for (int k = 0; k < 2; ++k) {
    float angle = 0.21f * frame + 1.3f * k;
    Mat4 model = translate_rotate(k ? 1.1f : -0.9f, k ? -0.6f : 0.5f, -5.0f - k, angle,
                                  0.4f + 0.15f * k);
    Mat4 mvp = multiply(projection, model);
    Transforms t{};
    std::memcpy(t.mvp, mvp.m, sizeof t.mvp);
    t.tint[0] = k ? 1.0f : 0.7f;
    t.tint[1] = 1.0f;
    t.tint[2] = k ? 0.6f : 1.0f;
    t.tint[3] = 1.0f;
    gl.glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof t, &t);
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, nullptr);
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);

  // Pass 2: the FBO texture on a quad in the default framebuffer.
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.0f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glUseProgram(s.quad_program);
  gl.glUniform1f(s.fade_location, 1.0f + 0.25f * (frame % 4));
  gl.glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.colour_texture);
  gl.glBindVertexArray(s.quad_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl.glBindVertexArray(0);
}

void destroy_scene(Scene& s) {
  gl.glDeleteFramebuffers(1, &s.fbo);
  gl.glDeleteRenderbuffers(1, &s.depth_renderbuffer);
  glDeleteTextures(1, &s.colour_texture);
  GLuint buffers[] = {s.cube_vbo, s.cube_ebo, s.ubo, s.quad_vbo};
  gl.glDeleteBuffers(4, buffers);
  GLuint arrays[] = {s.cube_vao, s.quad_vao};
  gl.glDeleteVertexArrays(2, arrays);
  gl.glDeleteProgram(s.scene_program);
  gl.glDeleteProgram(s.quad_program);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_core_window(options, kProgram, 3, 3, window, error))
    return apps::fail(kProgram, error);
  gl.load();
  Scene scene;
  if (!create_scene(scene, error)) return apps::fail(kProgram, error);
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, scene);
    if (!apps::end_frame(options, window, frame, options.out, error))
      return apps::fail(kProgram, error);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  destroy_scene(scene);
  apps::destroy_window(window);
  return 0;
}
