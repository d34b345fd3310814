// Each framebuffer's draw buffers and read buffer, validated and stored as Mesa 22.3's
// buffers.c does (glDrawBuffer, glDrawBuffers, glReadBuffer and their
// glNamedFramebuffer* forms), for the compatibility profile at version 4.5 without
// stereo visuals (llvmpipe's). The default framebuffer's depend on its visual
// (Limits::doublebuffer); unknown, they are left to GL.
#include "glstream/state/context.h"

namespace gls::state {

static_assert(kFramebufferDrawBuffers == int(kMaxDrawBuffers), "a framebuffer stores every draw buffer");

const FramebufferParameterPname kFramebufferBufferPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_DRAW_BUFFER),  GLS_PNAME(GL_DRAW_BUFFER0), GLS_PNAME(GL_DRAW_BUFFER1), GLS_PNAME(GL_DRAW_BUFFER2),
    GLS_PNAME(GL_DRAW_BUFFER3), GLS_PNAME(GL_DRAW_BUFFER4), GLS_PNAME(GL_DRAW_BUFFER5), GLS_PNAME(GL_DRAW_BUFFER6),
    GLS_PNAME(GL_DRAW_BUFFER7), GLS_PNAME(GL_READ_BUFFER),
#undef GLS_PNAME
};
const size_t kFramebufferBufferPnameCount = std::size(kFramebufferBufferPnames);

namespace {

// Mesa's BUFFER_BIT_* masks of the color buffers a buffer enum names.
constexpr uint32_t kFrontLeft = 1u << 0, kBackLeft = 1u << 1, kFrontRight = 1u << 2, kBackRight = 1u << 3;
constexpr int kColor0Bit = 4;  // GL_COLOR_ATTACHMENTi: bit kColor0Bit + i
constexpr uint32_t kNoSuchBuffer = 1u << 31;  // Mesa's 1 << BUFFER_COUNT: valid enum, never supported
constexpr uint32_t kBadMask = ~0u;             // not a buffer enum (GL_INVALID_ENUM)

// Mesa's _mesa_back_to_front_if_single_buffered.
GLenum back_to_front(GLenum buffer) {
  switch (buffer) {
    case GL_BACK: return GL_FRONT;
    case GL_BACK_RIGHT: return GL_FRONT_RIGHT;
    case GL_BACK_LEFT: return GL_FRONT_LEFT;
    default: return buffer;
  }
}

// Mesa's read_buffer_enum_to_index as a mask: 0 for an invalid enum.
uint32_t read_buffer_mask(GLenum buffer) {
  switch (buffer) {
    case GL_FRONT:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_FRONT_AND_BACK: return kFrontLeft;
    case GL_BACK:
    case GL_BACK_LEFT: return kBackLeft;
    case GL_RIGHT:
    case GL_FRONT_RIGHT: return kFrontRight;
    case GL_BACK_RIGHT: return kBackRight;
    case GL_AUX0:
    case GL_AUX1:
    case GL_AUX2:
    case GL_AUX3: return kNoSuchBuffer;
    default:
      if (buffer >= GL_COLOR_ATTACHMENT0 && buffer <= GL_COLOR_ATTACHMENT7)
        return 1u << (kColor0Bit + int(buffer - GL_COLOR_ATTACHMENT0));
      if (buffer >= GL_COLOR_ATTACHMENT8 && buffer <= GL_COLOR_ATTACHMENT31) return kNoSuchBuffer;
      return 0;
  }
}

}  // namespace

// Mesa's _mesa_initialize_window_framebuffer: the back buffer of a double-buffered visual.
void Context::init_window_buffers() {
  window_buffers_ = FramebufferBuffers{};
  window_buffers_.draw[0] = window_buffers_.read = limits_.doublebuffer == 1 ? GL_BACK : GL_FRONT;
}

FramebufferBuffers* Context::buffers_of(GLuint framebuffer) {
  if (!framebuffer) return limits_.doublebuffer < 0 ? nullptr : &window_buffers_;
  if (objects_left_to_gl_) return nullptr;
  FramebufferObject* fb = framebuffer_objects_.framebuffer(framebuffer);
  return fb ? &fb->buffers : nullptr;
}

// Mesa converts GL_BACK* to GL_FRONT* when the bound draw (or read) framebuffer is single
// buffered: a framebuffer object's visual is zeroed, so always for one.
bool Context::draw_buffer_single_buffered() const {
  return v.draw_framebuffer_binding[0] != 0 || limits_.doublebuffer != 1;
}

// Mesa's supported_buffer_bitmask.
uint32_t Context::supported_buffer_mask(GLuint framebuffer) const {
  if (framebuffer) return ((1u << limits_.max_color_attachments) - 1u) << kColor0Bit;
  return limits_.doublebuffer == 1 ? kFrontLeft | kBackLeft : kFrontLeft;
}

// Mesa's draw_buffer_enum_to_bitmask (after back_to_front of the bound draw framebuffer).
uint32_t Context::draw_buffer_mask(GLenum buffer) const {
  if (draw_buffer_single_buffered()) buffer = back_to_front(buffer);
  switch (buffer) {
    case GL_NONE: return 0;
    case GL_FRONT: return kFrontLeft | kFrontRight;
    case GL_BACK: return kBackLeft | kBackRight;
    case GL_RIGHT: return kFrontRight | kBackRight;
    case GL_LEFT: return kFrontLeft | kBackLeft;
    case GL_FRONT_AND_BACK: return kFrontLeft | kBackLeft | kFrontRight | kBackRight;
    default: {
      const uint32_t mask = read_buffer_mask(buffer);  // the enums naming one buffer
      return mask ? mask : kBadMask;
    }
  }
}

// Mesa's _mesa_drawbuffers: the enums as given, the rest GL_NONE.
void Context::set_draw_buffers(GLuint framebuffer, GLsizei n, const GLenum* buffers) {
  FramebufferBuffers* fb = buffers_of(framebuffer);
  for (int i = 0; i < kFramebufferDrawBuffers; ++i) fb->draw[i] = i < n ? buffers[i] : GL_NONE;
  fb->draw_known = true;
  if (!framebuffer) window_draw_buffers_known_ = true;
}

// glDrawBuffer, glNamedFramebufferDrawBuffer (the framebuffer looked up): Mesa's draw_buffer.
void Context::draw_buffer(GLuint framebuffer, GLenum buffer) {
  if (!buffers_of(framebuffer)) return;  // left to GL (errors too)
  if (buffer != GL_NONE) {
    const uint32_t mask = draw_buffer_mask(buffer);
    if (mask == kBadMask) return error(GL_INVALID_ENUM);
    if (!(mask & supported_buffer_mask(framebuffer))) return error(GL_INVALID_OPERATION);
  }
  set_draw_buffers(framebuffer, 1, &buffer);
}

// glDrawBuffers, glNamedFramebufferDrawBuffers: Mesa's draw_buffers.
void Context::draw_buffers(GLuint framebuffer, GLsizei n, const GLenum* buffers) {
  if (!buffers_of(framebuffer) || (n > 0 && !buffers)) return;
  if (n < 0 || n > limits_.max_draw_buffers) return error(GL_INVALID_VALUE);
  const uint32_t supported = supported_buffer_mask(framebuffer);
  uint32_t used = 0;
  for (GLsizei i = 0; i < n; ++i) {
    const GLenum b = buffers[i];
    // OpenGL 4.5: GL_BACK is allowed alone for the default framebuffer.
    if (b == GL_BACK && !framebuffer) {
      if (n != 1) return error(GL_INVALID_OPERATION);
    } else if (b == GL_FRONT || b == GL_LEFT || b == GL_RIGHT || b == GL_FRONT_AND_BACK || b == GL_BACK) {
      return error(GL_INVALID_ENUM);
    }
    uint32_t mask = draw_buffer_mask(b);
    if (mask == kBadMask) return error(GL_INVALID_ENUM);
    if (b == GL_NONE) continue;
    if (framebuffer && b >= GL_COLOR_ATTACHMENT0 + GLenum(limits_.max_draw_buffers))
      return error(GL_INVALID_OPERATION);
    mask &= supported;
    if (!mask || (mask & used)) return error(GL_INVALID_OPERATION);  // unsupported, or twice
    used |= mask;
  }
  set_draw_buffers(framebuffer, n, buffers);
}

// glReadBuffer, glNamedFramebufferReadBuffer: Mesa's read_buffer (back_to_front of the
// bound read framebuffer).
void Context::read_buffer(GLuint framebuffer, GLenum buffer) {
  FramebufferBuffers* fb = buffers_of(framebuffer);
  if (!fb) return;
  if (buffer != GL_NONE) {
    const bool single = v.read_framebuffer_binding[0] != 0 || limits_.doublebuffer != 1;
    const uint32_t mask = read_buffer_mask(single ? back_to_front(buffer) : buffer);
    if (!mask) return error(GL_INVALID_ENUM);
    if (!(mask & supported_buffer_mask(framebuffer))) return error(GL_INVALID_OPERATION);
  }
  fb->read = buffer;
  fb->read_known = true;
  if (!framebuffer) window_read_buffer_known_ = true;
}

// The glNamedFramebuffer*Buffer* forms: false, with GL_INVALID_OPERATION recorded for a
// name that is no framebuffer object (Mesa's _mesa_lookup_framebuffer_err), or where
// framebuffer objects are left to GL.
bool Context::named_framebuffer_for_buffers(GLuint framebuffer) {
  if (framebuffer && objects_left_to_gl_) return false;
  FramebufferObject* fb = nullptr;
  return framebuffer_of_name(framebuffer, &fb);
}

void Context::forget_popped_framebuffer_buffers(GLbitfield mask) {
  if (mask & GL_COLOR_BUFFER_BIT)
    if (FramebufferBuffers* fb = buffers_of(v.draw_framebuffer_binding[0])) fb->draw_known = false;
  if (mask & GL_PIXEL_MODE_BIT)
    if (FramebufferBuffers* fb = buffers_of(v.read_framebuffer_binding[0])) fb->read_known = false;
}

bool Context::framebuffer_buffer_query(GLenum pname, double* value) const {
  auto* self = const_cast<Context*>(this);
  if (pname == GL_READ_BUFFER) {
    const GLuint bound = v.read_framebuffer_binding[0];
    const FramebufferBuffers* fb = self->buffers_of(bound);
    if (!fb || !fb->read_known || (!bound && !window_read_buffer_known_)) return false;
    *value = double(fb->read);
    return true;
  }
  int i;
  if (pname == GL_DRAW_BUFFER) i = 0;
  else if (pname >= GL_DRAW_BUFFER0 && pname < GL_DRAW_BUFFER0 + GLenum(limits_.max_draw_buffers)) i = int(pname - GL_DRAW_BUFFER0);
  else return false;
  const GLuint bound = v.draw_framebuffer_binding[0];
  const FramebufferBuffers* fb = self->buffers_of(bound);
  if (!fb || !fb->draw_known || (!bound && !window_draw_buffers_known_)) return false;
  *value = double(fb->draw[i]);
  return true;
}

}  // namespace gls::state
