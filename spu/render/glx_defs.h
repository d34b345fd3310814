// The few GLX types and constants the glx backend needs (values from the GLX 1.4 spec and
// GLX_ARB_create_context), declared here because <GL/glx.h> drags in <GL/gl.h>, which
// glstream code must not include. Functions come from the real glXGetProcAddressARB.
#pragma once
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace gls::render::glx {

typedef struct __GLXFBConfigRec* GLXFBConfig;
typedef struct __GLXcontextRec* GLXContext;
typedef XID GLXDrawable;
typedef XID GLXPbuffer;

constexpr int DOUBLEBUFFER = 5, RED_SIZE = 8, GREEN_SIZE = 9, BLUE_SIZE = 10, ALPHA_SIZE = 11,
              DEPTH_SIZE = 12, STENCIL_SIZE = 13, ACCUM_RED_SIZE = 14, CONFIG_CAVEAT = 0x20,
              NONE = 0x8000, VISUAL_ID = 0x800B, DRAWABLE_TYPE = 0x8010, RENDER_TYPE = 0x8011,
              X_RENDERABLE = 0x8012, WINDOW_BIT = 0x1, PBUFFER_BIT = 0x4, RGBA_BIT = 0x1,
              PRESERVED_CONTENTS = 0x801B, LARGEST_PBUFFER = 0x801C, PBUFFER_HEIGHT = 0x8040,
              PBUFFER_WIDTH = 0x8041, SAMPLES = 100001, CONTEXT_MAJOR_VERSION = 0x2091,
              CONTEXT_MINOR_VERSION = 0x2092, CONTEXT_FLAGS = 0x2094,
              CONTEXT_PROFILE_MASK = 0x9126, CONTEXT_CORE_PROFILE_BIT = 0x1,
              CONTEXT_COMPATIBILITY_PROFILE_BIT = 0x2;

using GetProcAddressFn = void (*(*)(const unsigned char*))(void);
using ChooseFBConfigFn = GLXFBConfig* (*)(Display*, int, const int*, int*);
using GetFBConfigsFn = GLXFBConfig* (*)(Display*, int, int*);
using GetFBConfigAttribFn = int (*)(Display*, GLXFBConfig, int, int*);
using GetVisualFromFBConfigFn = XVisualInfo* (*)(Display*, GLXFBConfig);
using CreateContextAttribsFn = GLXContext (*)(Display*, GLXFBConfig, GLXContext, Bool, const int*);
using DestroyContextFn = void (*)(Display*, GLXContext);
using MakeContextCurrentFn = Bool (*)(Display*, GLXDrawable, GLXDrawable, GLXContext);
using SwapBuffersFn = void (*)(Display*, GLXDrawable);
using CreatePbufferFn = GLXPbuffer (*)(Display*, GLXFBConfig, const int*);
using DestroyPbufferFn = void (*)(Display*, GLXPbuffer);
using QueryExtensionsStringFn = const char* (*)(Display*, int);
using SwapIntervalEXTFn = void (*)(Display*, GLXDrawable, int);
using SwapIntervalMESAFn = int (*)(unsigned);

}  // namespace gls::render::glx
