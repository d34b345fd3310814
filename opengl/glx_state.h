// Contexts, drawables and the per-thread current state of the fake GLX. The app never
// gets a real context: each GLX object is an id the chain hears about through the
// gls* window/context protocol (glstream.xml).
#pragma once
#include "glx_configs.h"

namespace gls::interposer {

struct FakeContext {
  unsigned magic;  // kContextMagic
  GLuint id;
  GLuint share_id;
  const FakeConfig* config;  // nullptr for a context made without one
  int screen;
  int render_type;
  // Under the contexts mutex: glXDestroyContext on a context still current somewhere
  // is deferred until the last thread releases it (GLX 1.4 §3.3.7).
  int current_on = 0;
  bool destroyed = false;
};
constexpr unsigned kContextMagic = 0x676c7363;  // "glsc"

// The calling thread's current state (glXGetCurrent*).
struct CurrentState {
  FakeContext* context = nullptr;
  GLXDrawable draw = None;
  GLXDrawable read = None;
  Display* display = nullptr;
};
CurrentState& current();

// The chain's window id for `drawable`, created in the chain (glsWindowCreate) on first
// use with the drawable's config or else `context_config`; its size is brought up to
// date (glsWindowSize). 0 for None.
GLuint prepare_drawable(Display* dpy, GLXDrawable drawable, const FakeConfig* context_config);

}  // namespace gls::interposer
