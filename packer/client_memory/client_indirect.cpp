// Indirect draws (gl(Multi)Draw{Arrays,Elements}Indirect(Count)): the draw parameters
// live in memory GL reads at the draw.
//   - In a bound DRAW_INDIRECT_BUFFER, with no client arrays enabled: `indirect` is an
//     offset and the call travels as it is (glsDrawIndirect); so does the *Count
//     commands' drawcount, an offset into the bound PARAMETER_BUFFER.
//   - In client memory (compatibility contexts), or with client arrays enabled (whose
//     referenced range the client must know to send it): the client reads the commands
//     (from a buffer with glGetBufferSubData) and sends them as one glsMultiDraw
//     (client_multi_draw.cpp), which the server draws as one multi-draw: gl_DrawID
//     counts the draws, as natively.
#include <cstring>
#include <vector>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

struct ArraysCommand {
  GLuint count, instance_count, first, base_instance;
};
// The elements commands are DrawElementsIndirectCommand, glsMultiDraw's layout.
using ElementsCommand = MultiDrawCommand;

constexpr uint64_t kMostIndirectBytes = 64ull << 20;  // a resolved multi-draw's commands

ContextState& st() { return current_state(); }
uint64_t offset_of(const void* p) { return uint64_t(reinterpret_cast<uintptr_t>(p)); }

// Reads `bytes` of commands: from the bound DRAW_INDIRECT_BUFFER at offset `indirect`, or
// from client memory. Empty when the size is absurd (GL would raise an error instead).
std::vector<uint8_t> read_commands(const void* indirect, uint64_t bytes) {
  std::vector<uint8_t> out;
  if (bytes == 0 || bytes > kMostIndirectBytes) return out;
  out.resize(bytes);
  if (st().binding(GL_DRAW_INDIRECT_BUFFER) != 0)
    packed.glGetBufferSubData(GL_DRAW_INDIRECT_BUFFER, GLintptr(offset_of(indirect)), GLsizeiptr(bytes), out.data());
  else
    std::memcpy(out.data(), indirect, bytes);
  return out;
}

// The *Count commands' draw count: a GLsizei at `offset` in the bound PARAMETER_BUFFER.
GLsizei parameter_count(GLintptr offset, GLsizei max_count) {
  GLsizei n = 0;
  packed.glGetBufferSubData(GL_PARAMETER_BUFFER, offset, sizeof n, &n);
  return n < max_count ? n : max_count;
}

// The commands of a resolved indirect draw as one glsMultiDraw (`opcode`: the
// application's command). False when they cannot travel: the caller hands the call to
// the fallback. Absurd sizes are GL's errors: nothing is drawn.
bool draw_arrays(uint32_t opcode, GLenum mode, const void* indirect, GLsizei drawcount, GLsizei stride) {
  if (drawcount <= 0) return true;
  if (drawcount > kMostMultiDraws) return false;
  const uint64_t step = stride ? uint64_t(stride) : sizeof(ArraysCommand);
  std::vector<uint8_t> cmds = read_commands(indirect, (uint64_t(drawcount) - 1) * step + sizeof(ArraysCommand));
  if (cmds.empty()) return true;
  std::vector<MultiDrawCommand> commands(static_cast<size_t>(drawcount));
  for (GLsizei i = 0; i < drawcount; ++i) {
    ArraysCommand c;
    std::memcpy(&c, cmds.data() + uint64_t(i) * step, sizeof c);
    commands[size_t(i)] = {c.count, c.instance_count, c.first, 0, c.base_instance};
  }
  return send_multi_draw(opcode, mode, 0, commands, nullptr, 0);
}

// The indices are in the bound element buffer: firstIndex counts in it.
bool draw_elements(uint32_t opcode, GLenum mode, GLenum type, const void* indirect, GLsizei drawcount,
                   GLsizei stride) {
  if (drawcount <= 0) return true;
  if (drawcount > kMostMultiDraws) return false;
  const uint64_t step = stride ? uint64_t(stride) : sizeof(ElementsCommand);
  std::vector<uint8_t> cmds = read_commands(indirect, (uint64_t(drawcount) - 1) * step + sizeof(ElementsCommand));
  if (cmds.empty()) return true;
  std::vector<MultiDrawCommand> commands(static_cast<size_t>(drawcount));
  for (GLsizei i = 0; i < drawcount; ++i)
    std::memcpy(&commands[size_t(i)], cmds.data() + uint64_t(i) * step, sizeof(ElementsCommand));
  return send_multi_draw(opcode, mode, type, commands, nullptr, 0);
}

// Whether the call can travel as an offset draw, and else whether the client can resolve it.
enum class Route { kOffsets, kResolve, kGlError };

Route route(bool elements, GLenum type, bool counted, const void* indirect) {
  ContextState& s = st();
  const bool in_buffer = s.binding(GL_DRAW_INDIRECT_BUFFER) != 0;
  if (!in_buffer && !indirect) return Route::kGlError;  // no commands to read (GL: an error)
  // What GL refuses (no element buffer, a bad index type, no parameter buffer) is left to
  // GL: sent as recorded when a buffer makes it an offset, else handed to the fallback.
  const bool gl_error = (elements && (s.current_vao->element_buffer == 0 || index_type_bytes(type) == 0)) ||
                        (counted && s.binding(GL_PARAMETER_BUFFER) == 0);
  if (in_buffer && (gl_error || !has_client_arrays(s))) return Route::kOffsets;
  return gl_error ? Route::kGlError : Route::kResolve;
}

void GLAPIENTRY DrawArraysIndirect(GLenum mode, const void* indirect) {
  switch (route(false, 0, false, indirect)) {
    case Route::kOffsets: return packed.glsDrawIndirect(OP_glDrawArraysIndirect, mode, 0, offset_of(indirect), 1, 0, 0);
    case Route::kResolve:
      if (draw_arrays(OP_glDrawArraysIndirect, mode, indirect, 1, 0)) return;
      [[fallthrough]];
    case Route::kGlError: return cannot_pack(GLS_FN_glDrawArraysIndirect).fallback->glDrawArraysIndirect(mode, indirect);
  }
}
void GLAPIENTRY DrawElementsIndirect(GLenum mode, GLenum type, const void* indirect) {
  switch (route(true, type, false, indirect)) {
    case Route::kOffsets:
      return packed.glsDrawIndirect(OP_glDrawElementsIndirect, mode, type, offset_of(indirect), 1, 0, 0);
    case Route::kResolve:
      if (draw_elements(OP_glDrawElementsIndirect, mode, type, indirect, 1, 0)) return;
      [[fallthrough]];
    case Route::kGlError:
      return cannot_pack(GLS_FN_glDrawElementsIndirect).fallback->glDrawElementsIndirect(mode, type, indirect);
  }
}
void GLAPIENTRY MultiDrawArraysIndirect(GLenum mode, const void* indirect, GLsizei n, GLsizei stride) {
  switch (route(false, 0, false, indirect)) {
    case Route::kOffsets:
      return packed.glsDrawIndirect(OP_glMultiDrawArraysIndirect, mode, 0, offset_of(indirect), n, 0, stride);
    case Route::kResolve:
      if (draw_arrays(OP_glMultiDrawArraysIndirect, mode, indirect, n, stride)) return;
      [[fallthrough]];
    case Route::kGlError:
      return cannot_pack(GLS_FN_glMultiDrawArraysIndirect).fallback->glMultiDrawArraysIndirect(mode, indirect, n, stride);
  }
}
void GLAPIENTRY MultiDrawElementsIndirect(GLenum mode, GLenum type, const void* indirect, GLsizei n, GLsizei stride) {
  switch (route(true, type, false, indirect)) {
    case Route::kOffsets:
      return packed.glsDrawIndirect(OP_glMultiDrawElementsIndirect, mode, type, offset_of(indirect), n, 0, stride);
    case Route::kResolve:
      if (draw_elements(OP_glMultiDrawElementsIndirect, mode, type, indirect, n, stride)) return;
      [[fallthrough]];
    case Route::kGlError:
      return cannot_pack(GLS_FN_glMultiDrawElementsIndirect)
          .fallback->glMultiDrawElementsIndirect(mode, type, indirect, n, stride);
  }
}
void GLAPIENTRY MultiDrawArraysIndirectCount(GLenum mode, const void* indirect, GLintptr count, GLsizei max,
                                             GLsizei stride) {
  switch (route(false, 0, true, indirect)) {
    case Route::kOffsets:
      return packed.glsDrawIndirect(OP_glMultiDrawArraysIndirectCount, mode, 0, offset_of(indirect), count, max, stride);
    case Route::kResolve:
      if (draw_arrays(OP_glMultiDrawArraysIndirectCount, mode, indirect, parameter_count(count, max), stride)) return;
      [[fallthrough]];
    case Route::kGlError:
      return cannot_pack(GLS_FN_glMultiDrawArraysIndirectCount)
          .fallback->glMultiDrawArraysIndirectCount(mode, indirect, count, max, stride);
  }
}
void GLAPIENTRY MultiDrawElementsIndirectCount(GLenum mode, GLenum type, const void* indirect, GLintptr count,
                                               GLsizei max, GLsizei stride) {
  switch (route(true, type, true, indirect)) {
    case Route::kOffsets:
      return packed.glsDrawIndirect(OP_glMultiDrawElementsIndirectCount, mode, type, offset_of(indirect), count, max,
                                    stride);
    case Route::kResolve:
      if (draw_elements(OP_glMultiDrawElementsIndirectCount, mode, type, indirect, parameter_count(count, max), stride))
        return;
      [[fallthrough]];
    case Route::kGlError:
      return cannot_pack(GLS_FN_glMultiDrawElementsIndirectCount)
          .fallback->glMultiDrawElementsIndirectCount(mode, type, indirect, count, max, stride);
  }
}

}  // namespace

void fill_indirect_entries(GlsDispatch* d) {
  d->glDrawArraysIndirect = DrawArraysIndirect;
  d->glDrawElementsIndirect = DrawElementsIndirect;
  d->glMultiDrawArraysIndirect = MultiDrawArraysIndirect;
  d->glMultiDrawElementsIndirect = MultiDrawElementsIndirect;
  d->glMultiDrawArraysIndirectAMD = MultiDrawArraysIndirect;
  d->glMultiDrawElementsIndirectAMD = MultiDrawElementsIndirect;
  d->glMultiDrawArraysIndirectCount = MultiDrawArraysIndirectCount;
  d->glMultiDrawElementsIndirectCount = MultiDrawElementsIndirectCount;
  d->glMultiDrawArraysIndirectCountARB = MultiDrawArraysIndirectCount;
  d->glMultiDrawElementsIndirectCountARB = MultiDrawElementsIndirectCount;
}

}  // namespace gls::client_memory
