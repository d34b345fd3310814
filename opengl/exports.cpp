// The exported GL entry points, one per gl.xml command plus the parallel API, generated
// from the API model. Each is one load of gls_head and an indirect tail jump:
//   mov gls_head(%rip),%rax ; jmp *OFFSET(%rax)
// (checked by the opengl_exports_tail_jump test).
#include "interposer.h"

#define GLS_FUNCTION(ret, name, params, args) \
  GLS_EXPORT ret name params { return gls_head->name args; }
#include "glstream/gl_app_functions.inc"
#undef GLS_FUNCTION

// Chromium's parallel API keeps its names so parallel apps written for it run unchanged.
GLS_EXPORT void glBarrierCreateCR(GLuint name, GLuint count) { return gls_head->glBarrierCreateCR(name, count); }
GLS_EXPORT void glBarrierExecCR(GLuint name) { return gls_head->glBarrierExecCR(name); }
GLS_EXPORT void glBarrierDestroyCR(GLuint name) { return gls_head->glBarrierDestroyCR(name); }
GLS_EXPORT void glSemaphoreCreateCR(GLuint name, GLuint count) { return gls_head->glSemaphoreCreateCR(name, count); }
GLS_EXPORT void glSemaphorePCR(GLuint name) { return gls_head->glSemaphorePCR(name); }
GLS_EXPORT void glSemaphoreVCR(GLuint name) { return gls_head->glSemaphoreVCR(name); }
GLS_EXPORT void glSemaphoreDestroyCR(GLuint name) { return gls_head->glSemaphoreDestroyCR(name); }

