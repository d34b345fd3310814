#include "stream_layer.h"

namespace gls::server {
namespace {

StreamHandler* handler = nullptr;
using S = StreamHandler::Sync;

void GLAPIENTRY context_create(GLuint c, GLuint s, const GLint* a) { handler->context_create(c, s, a); }
void GLAPIENTRY context_destroy(GLuint c) { handler->context_destroy(c); }
void GLAPIENTRY window_create(GLuint w, GLuint64 n, const GLchar* d, const GLint* a) { handler->window_create(w, n, d, a); }
void GLAPIENTRY window_destroy(GLuint w) { handler->window_destroy(w); }
void GLAPIENTRY window_size(GLuint w, GLint x, GLint y) { handler->window_size(w, x, y); }
void GLAPIENTRY window_position(GLuint w, GLint x, GLint y) { handler->window_position(w, x, y); }
void GLAPIENTRY window_show(GLuint w, GLboolean v) { handler->window_show(w, v); }
void GLAPIENTRY make_current(GLuint d, GLuint r, GLuint c) { handler->make_current(d, r, c); }
void GLAPIENTRY swap_buffers(GLuint w) { handler->swap_buffers(w); }
void GLAPIENTRY swap_interval(GLuint w, GLint i) { handler->swap_interval(w, i); }
void GLAPIENTRY barrier_create(GLuint n, GLuint c) { handler->sync(S::BarrierCreate, n, c); }
void GLAPIENTRY barrier_exec(GLuint n) { handler->sync(S::BarrierExec, n, 0); }
void GLAPIENTRY barrier_destroy(GLuint n) { handler->sync(S::BarrierDestroy, n, 0); }
void GLAPIENTRY semaphore_create(GLuint n, GLuint c) { handler->sync(S::SemaphoreCreate, n, c); }
void GLAPIENTRY semaphore_p(GLuint n) { handler->sync(S::SemaphoreP, n, 0); }
void GLAPIENTRY semaphore_v(GLuint n) { handler->sync(S::SemaphoreV, n, 0); }
void GLAPIENTRY semaphore_destroy(GLuint n) { handler->sync(S::SemaphoreDestroy, n, 0); }

}  // namespace

void make_stream_layer(const GlsDispatch& chain, GlsDispatch* t) {
  *t = chain;
  t->glsContextCreate = context_create;
  t->glsContextDestroy = context_destroy;
  t->glsWindowCreate = window_create;
  t->glsWindowDestroy = window_destroy;
  t->glsWindowSize = window_size;
  t->glsWindowPosition = window_position;
  t->glsWindowShow = window_show;
  t->glsMakeCurrent = make_current;
  t->glsSwapBuffers = swap_buffers;
  t->glsSwapInterval = swap_interval;
  t->glBarrierCreateCR = barrier_create;
  t->glBarrierExecCR = barrier_exec;
  t->glBarrierDestroyCR = barrier_destroy;
  t->glSemaphoreCreateCR = semaphore_create;
  t->glSemaphorePCR = semaphore_p;
  t->glSemaphoreVCR = semaphore_v;
  t->glSemaphoreDestroyCR = semaphore_destroy;
}

void set_stream_handler(StreamHandler* h) { handler = h; }

}  // namespace gls::server
