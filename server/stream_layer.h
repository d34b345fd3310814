// The dispatch table the server decodes client streams into: the chain's own table, with
// the commands the server handles itself replaced:
//   gls* window/context commands  -> ids translated per client process, then the chain
//   glBarrier*CR / glSemaphore*CR -> the serializer (they never reach the chain)
// GL entries carry no instance pointer, so the handler is process-wide; the server is
// single-threaded and sets it before decoding.
#pragma once
#include "glstream/gl_api.h"

namespace gls::server {

class StreamHandler {
 public:
  virtual ~StreamHandler() = default;
  virtual void context_create(GLuint context, GLuint share, const GLint* attribs) = 0;
  virtual void context_destroy(GLuint context) = 0;
  virtual void window_create(GLuint window, GLuint64 native, const GLchar* display, const GLint* attribs) = 0;
  virtual void window_destroy(GLuint window) = 0;
  virtual void window_size(GLuint window, GLint w, GLint h) = 0;
  virtual void window_position(GLuint window, GLint x, GLint y) = 0;
  virtual void window_show(GLuint window, GLboolean visible) = 0;
  virtual void make_current(GLuint draw, GLuint read, GLuint context) = 0;
  virtual void swap_buffers(GLuint window) = 0;
  virtual void swap_interval(GLuint window, GLint interval) = 0;
  enum class Sync { BarrierCreate, BarrierExec, BarrierDestroy, SemaphoreCreate, SemaphoreP, SemaphoreV, SemaphoreDestroy };
  virtual void sync(Sync what, GLuint name, GLuint count) = 0;
};

// Fills `layer` from `chain` and overrides the server's own commands.
void make_stream_layer(const GlsDispatch& chain, GlsDispatch* layer);
void set_stream_handler(StreamHandler* handler);

}  // namespace gls::server
