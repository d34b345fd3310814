// GLX types and tokens for the fake GLX. <GL/glx.h> is Mesa's header; gl_api.h comes
// first and its include guards keep <GL/gl.h> itself out, so all GL types are ours.
// Its declarations are made default-visibility: the definitions in glx_*.cpp are our
// exported GLX entry points.
#pragma once
#include "glstream/gl_api.h"
#pragma GCC visibility push(default)
#include <GL/glx.h>
#pragma GCC visibility pop
#include "interposer.h"
