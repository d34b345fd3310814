/* The exported entry points by GlsFunctionId, for GetProcAddress and the dlsym hook.
 * C, for its designated array initialisers ([GLS_FN_glClear] = &glClear). */
#include "glstream/gl_api.h"

#define GLS_FUNCTION(ret, name, params, args) extern ret name params;
#include "glstream/gl_app_functions.inc"
#undef GLS_FUNCTION
extern void glBarrierCreateCR(GLuint, GLuint);
extern void glBarrierExecCR(GLuint);
extern void glBarrierDestroyCR(GLuint);
extern void glSemaphoreCreateCR(GLuint, GLuint);
extern void glSemaphorePCR(GLuint);
extern void glSemaphoreVCR(GLuint);
extern void glSemaphoreDestroyCR(GLuint);

/* Hidden (the library builds with -fvisibility=hidden); declared in interposer.h. */
void* const gls_interposer_export_by_id[GLS_FUNCTION_COUNT] = {
#define GLS_FUNCTION(ret, name, params, args) [GLS_FN_##name] = (void*)&name,
#include "glstream/gl_app_functions.inc"
#undef GLS_FUNCTION
    [GLS_FN_glBarrierCreateCR] = (void*)&glBarrierCreateCR,
    [GLS_FN_glBarrierExecCR] = (void*)&glBarrierExecCR,
    [GLS_FN_glBarrierDestroyCR] = (void*)&glBarrierDestroyCR,
    [GLS_FN_glSemaphoreCreateCR] = (void*)&glSemaphoreCreateCR,
    [GLS_FN_glSemaphorePCR] = (void*)&glSemaphorePCR,
    [GLS_FN_glSemaphoreVCR] = (void*)&glSemaphoreVCR,
    [GLS_FN_glSemaphoreDestroyCR] = (void*)&glSemaphoreDestroyCR,
};
