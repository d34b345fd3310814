// Feedback and selection: glFeedbackBuffer / glSelectBuffer name application memory GL
// writes while the render mode is GL_FEEDBACK / GL_SELECT. The client keeps the pointer
// and sends only the size (glsRenderBuffer): the server's layer gives its GL a buffer of
// that size. When glRenderMode leaves FEEDBACK or SELECT, glsRenderMode returns GL's
// answer and the values GL wrote, which the client copies into the application's buffer.
#include <algorithm>
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

struct RenderBuffers {
  GLenum mode = GL_RENDER;
  GLfloat* feedback = nullptr;
  GLsizei feedback_size = 0;
  GLuint* selection = nullptr;
  GLsizei selection_size = 0;
};

// Per client context (the buffers are context state).
std::mutex buffers_mutex;
std::unordered_map<uint32_t, RenderBuffers> buffers_of_context;

RenderBuffers& buffers() {
  std::lock_guard lock(buffers_mutex);
  return buffers_of_context[current_state().id];  // node-based: the reference stays valid
}

constexpr GLsizei kMostValues = 1 << 24;  // what the server's layer accepts (64 MiB)

void GLAPIENTRY FeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  RenderBuffers& b = buffers();
  // GL refuses a negative size, and any call while in feedback mode: the state stays.
  if (size >= 0 && size <= kMostValues && b.mode != GL_FEEDBACK) b.feedback = buffer, b.feedback_size = size;
  packed.glsRenderBuffer(OP_glFeedbackBuffer, size, type);
}
void GLAPIENTRY SelectBuffer(GLsizei size, GLuint* buffer) {
  RenderBuffers& b = buffers();
  if (size >= 0 && size <= kMostValues && b.mode != GL_SELECT) b.selection = buffer, b.selection_size = size;
  packed.glsRenderBuffer(OP_glSelectBuffer, size, 0);
}

GLint GLAPIENTRY RenderMode(GLenum mode) {
  RenderBuffers& b = buffers();
  const GLenum leaving = b.mode;
  const bool valid = mode == GL_RENDER || mode == GL_FEEDBACK || mode == GL_SELECT;
  if (valid) b.mode = mode;
  if (leaving != GL_FEEDBACK && leaving != GL_SELECT) return packed.glRenderMode(mode);
  PackContext& ctx = current_pack_context();
  const bool feedback = leaving == GL_FEEDBACK;
  void* app = feedback ? static_cast<void*>(b.feedback) : static_cast<void*>(b.selection);
  const GLsizei size = feedback ? b.feedback_size : b.selection_size;
  if (!ctx.round_trip || !gls_wire_function_info[GLS_FN_glsRenderMode].packable) {
    // Records executed as they are packed (loopback): the server's GL wrote the
    // layer's buffer, which is this process's; ask the next table.
    cannot_pack(GLS_FN_glRenderMode);
    return ctx.fallback->glRenderMode(mode);
  }
  std::vector<uint8_t> values(size_t(size) * 4);
  GLint written = 0;
  const GLint ret = packed.glsRenderMode(mode, GLsizeiptr(values.size()), &written, values.data());
  const size_t n = size_t(std::clamp<GLint>(written, 0, size));
  if (app && n) std::memcpy(app, values.data(), n * 4);
  return ret;
}

}  // namespace

void fill_render_mode_entries(GlsDispatch* d) {
  d->glFeedbackBuffer = FeedbackBuffer;
  d->glSelectBuffer = SelectBuffer;
  d->glRenderMode = RenderMode;
}

}  // namespace gls::client_memory
