// Multi-draws the client resolves (docs/wire-protocol.md §5c): glMultiDrawElements
// (BaseVertex), whose index pointers GL reads at the draw, and the indirect draws whose
// commands the client read (client_indirect.cpp). Each travels as one glsMultiDraw,
// after the client arrays its commands reference, and the server makes it one
// multi-draw: gl_DrawID counts the draws, as natively.
#include <algorithm>
#include <vector>

#include "entries.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

constexpr uint64_t kNone = ~0ull;
// Client indices of one glMultiDrawElements, and indices read back from the element
// buffer to find the vertices the commands reference: at most this many bytes.
constexpr uint64_t kMostIndexBytes = 64ull << 20;

// Sends the client arrays the commands reference: the union of their vertex ranges, and
// of their instance ranges for arrays with a divisor. Indices in the element buffer are
// read back once, the span every command covers (commands GL skips, at offsets that are
// not whole indices, read none). False when that span is too large.
bool send_referenced_arrays(ContextState& s, GLenum type, std::span<const MultiDrawCommand> commands,
                            const uint8_t* indices, bool first_in_bytes) {
  const uint32_t size = type ? index_type_bytes(type) : 0;
  const auto drawn = [&](const MultiDrawCommand& c) {
    return c.count != 0 && c.instance_count != 0 &&
           (size == 0 || indices || element_offset_drawn(first_index_byte(c, size, first_in_bytes), size));
  };
  std::vector<uint8_t> fetched;
  uint64_t fetched_from = 0;
  if (size != 0 && !indices) {
    uint64_t lo = kNone, hi = 0;
    for (const MultiDrawCommand& c : commands) {
      if (!drawn(c)) continue;
      lo = std::min(lo, first_index_byte(c, size, first_in_bytes));
      hi = std::max(hi, first_index_byte(c, size, first_in_bytes) + uint64_t(c.count) * size);
    }
    if (lo == kNone) return true;  // nothing is drawn
    if (hi - lo > kMostIndexBytes) return false;
    fetched.resize(hi - lo);
    packed.glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(lo), GLsizeiptr(hi - lo), fetched.data());
    indices = fetched.data();
    fetched_from = lo;
  }
  std::vector<InstanceRange> instances;
  uint64_t lo = kNone, hi = 0;
  for (const MultiDrawCommand& c : commands) {
    if (!drawn(c)) continue;
    uint64_t first = c.first, vertices = c.count;
    if (size != 0 &&
        !indexed_vertex_range(s, type, indices + first_index_byte(c, size, first_in_bytes) - fetched_from, c.count,
                              c.base_vertex, &first, &vertices))
      continue;
    lo = std::min(lo, first);
    hi = std::max(hi, first + vertices);
    instances.push_back({c.instance_count, c.base_instance});
  }
  if (lo != kNone) send_client_arrays(s, lo, hi - lo, instances);
  return true;
}

}  // namespace

bool send_multi_draw(uint32_t opcode, GLenum mode, GLenum type, std::span<const MultiDrawCommand> commands,
                     const uint8_t* indices, uint64_t index_bytes) {
  ContextState& s = current_state();
  if (commands.size() > size_t(kMostMultiDraws)) return false;
  const bool first_in_bytes =
      opcode == wire::OP_glMultiDrawElements || opcode == wire::OP_glMultiDrawElementsBaseVertex;
  if (has_client_arrays(s) && !send_referenced_arrays(s, type, commands, indices, first_in_bytes)) return false;
  packed.glsMultiDraw(opcode, mode, type, GLsizei(commands.size()), reinterpret_cast<const GLuint*>(commands.data()),
                      GLsizeiptr(index_bytes), indices);
  return true;
}

MultiDrawRoute send_multi_draw_elements(uint32_t opcode, GLenum mode, const GLsizei* count, GLenum type,
                                        const void* const* indices, GLsizei drawcount, const GLint* base_vertex) {
  const uint32_t size = index_type_bytes(type);
  // GL's errors (a negative draw count, a bad type) and absent arrays: the fallback's GL.
  if (drawcount < 0 || size == 0 || drawcount > kMostMultiDraws || (drawcount > 0 && (!count || !indices)))
    return MultiDrawRoute::kFallback;
  const bool in_buffer = current_state().current_vao->element_buffer != 0;
  std::vector<MultiDrawCommand> commands(static_cast<size_t>(drawcount));
  std::vector<uint8_t> client;  // every draw's client indices, one after the other
  for (GLsizei i = 0; i < drawcount; ++i) {
    if (count[i] < 0) return MultiDrawRoute::kFallback;  // GL_INVALID_VALUE: nothing is drawn
    const uint64_t bytes = uint64_t(count[i]) * size;
    uint64_t first;  // the draw's pointer as a byte offset (multi_draw.h)
    if (in_buffer) {
      first = uint64_t(reinterpret_cast<uintptr_t>(indices[i]));
      if (first > UINT32_MAX) return MultiDrawRoute::kSplit;
    } else {
      // Address 0 is the application's bug: the split path reports it and skips that draw.
      if (bytes > 0 && !indices[i]) return MultiDrawRoute::kSplit;
      if (client.size() + bytes > kMostIndexBytes) return MultiDrawRoute::kFallback;
      first = client.size();
      const auto* p = static_cast<const uint8_t*>(indices[i]);
      client.insert(client.end(), p, p + bytes);
    }
    commands[i] = {GLuint(count[i]), 1, GLuint(first), base_vertex ? base_vertex[i] : 0, 0};
  }
  if (in_buffer && !element_offsets_one_multi_draw(commands, size)) return MultiDrawRoute::kSplit;
  const bool sent = in_buffer ? send_multi_draw(opcode, mode, type, commands, nullptr, 0)
                              : send_multi_draw(opcode, mode, type, commands, client.data(), client.size());
  return sent ? MultiDrawRoute::kSent : MultiDrawRoute::kFallback;
}

}  // namespace gls::client_memory
