// Fake GLX contexts and make-current. A context is an id announced to the chain with
// glsContextCreate; make-current is glsMakeCurrent on the calling thread.
#include <atomic>
#include <cstdio>
#include <mutex>
#include <vector>

#include "glx_state.h"

namespace gls::interposer {
namespace {

std::mutex mutex;
std::atomic<GLuint> next_context_id{1};

void release_locked(FakeContext* c);

// The thread's current state; when the thread ends, its context is no longer current
// anywhere (so a deferred glXDestroyContext can happen).
struct ThreadCurrent {
  CurrentState state;
  ~ThreadCurrent() {
    if (!state.context) return;
    std::lock_guard lock(mutex);
    release_locked(state.context);
  }
};
thread_local ThreadCurrent thread_current;

FakeContext* context_from_handle(GLXContext handle) {
  auto* c = reinterpret_cast<FakeContext*>(handle);
  return c && c->magic == kContextMagic ? c : nullptr;
}

struct Request {
  int major = 0, minor = 0;  // 0: not asked (legacy context)
  bool core = false;
  int flags = 0;
  int render_type = GLX_RGBA_TYPE;
};

GLXContext create_context(Display* dpy, const FakeConfig* config, int screen, GLXContext share,
                          const Request& request) {
  ensure_chain();
  FakeContext* share_context = context_from_handle(share);
  if (share && !share_context) {
    std::fprintf(stderr, "glstream: context creation: share context %p is not a glstream context\n",
                 static_cast<void*>(share));
    return nullptr;
  }
  auto* c = new FakeContext{kContextMagic, next_context_id++, share_context ? share_context->id : 0u,
                            config, screen, request.render_type};
  std::vector<GLint> attribs;
  if (request.major > 0) {
    attribs.insert(attribs.end(), {GLS_CONTEXT_MAJOR_VERSION, request.major, GLS_CONTEXT_MINOR_VERSION,
                                   request.minor});
    // GLX_ARB_create_context_profile: the profile mask only means something from 3.2.
    bool profiles = request.major > 3 || (request.major == 3 && request.minor >= 2);
    attribs.insert(attribs.end(), {GLS_CONTEXT_PROFILE_CORE, profiles && request.core ? 1 : 0});
  }
  if (request.flags) attribs.insert(attribs.end(), {GLS_CONTEXT_FLAGS, request.flags});
  if (config) append_visual_attribs(*config, attribs);
  attribs.push_back(0);
  gls_head->glsContextCreate(c->id, c->share_id, attribs.data());
  return reinterpret_cast<GLXContext>(c);
}

const FakeConfig* default_config(Display* dpy, int screen) {
  const auto& all = screen_configs(dpy, screen);
  return all.empty() ? nullptr : all.front();
}

// Called with `mutex` held: takes `c` off one thread and destroys it if it was waiting.
void release_locked(FakeContext* c) {
  if (!c) return;
  if (--c->current_on == 0 && c->destroyed) {
    gls_head->glsContextDestroy(c->id);
    c->magic = 0;
    delete c;
  }
}

Bool make_current(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext handle) {
  CurrentState& cur = thread_current.state;
  if (!handle) {
    if (draw != None || read != None) {
      std::fprintf(stderr, "glstream: glXMakeCurrent: a drawable without a context\n");
      return False;
    }
    if (cur.context) {
      gls_head->glsMakeCurrent(0, 0, 0);
      std::lock_guard lock(mutex);
      release_locked(cur.context);
    }
    cur = CurrentState{};
    return True;
  }
  FakeContext* c = context_from_handle(handle);
  if (!c || c->destroyed) {
    std::fprintf(stderr, "glstream: glXMakeCurrent: %p is not a live glstream context\n",
                 static_cast<void*>(handle));
    return False;
  }
  GLuint draw_id = prepare_drawable(dpy, draw, c->config);
  GLuint read_id = read == draw ? draw_id : prepare_drawable(dpy, read, c->config);
  if ((draw != None && !draw_id) || (read != None && !read_id)) return False;
  {
    std::lock_guard lock(mutex);
    if (cur.context != c) {
      // GLX 1.4 §3.3.7: a context is current to one thread at a time (BadAccess).
      if (c->current_on > 0) {
        std::fprintf(stderr, "glstream: glXMakeCurrent: context %u is current on another thread\n", c->id);
        return False;
      }
      ++c->current_on;
      // The previous context is released below, after the chain has switched.
    }
  }
  gls_head->glsMakeCurrent(draw_id, read_id, c->id);
  FakeContext* previous = cur.context;
  cur = CurrentState{c, draw, read, dpy};
  if (previous && previous != c) {
    std::lock_guard lock(mutex);
    release_locked(previous);
  }
  return True;
}

}  // namespace

CurrentState& current() { return thread_current.state; }

}  // namespace gls::interposer

using namespace gls::interposer;

GLS_EXPORT GLXContext glXCreateContext(Display* dpy, XVisualInfo* vis, GLXContext share, Bool direct) {
  const FakeConfig* config = vis ? config_for_visual(dpy, vis->visualid) : nullptr;
  if (!config) {
    std::fprintf(stderr, "glstream: glXCreateContext: visual 0x%lx is not a GLX visual\n",
                 vis ? vis->visualid : 0ul);
    return nullptr;
  }
  return create_context(dpy, config, vis->screen, share, Request{});
}

GLS_EXPORT GLXContext glXCreateNewContext(Display* dpy, GLXFBConfig fbconfig, int render_type,
                                          GLXContext share, Bool direct) {
  const FakeConfig* config = config_from_handle(fbconfig);
  if (!config) {
    std::fprintf(stderr, "glstream: glXCreateNewContext: %p is not a glstream GLXFBConfig\n",
                 static_cast<void*>(fbconfig));
    return nullptr;
  }
  if (render_type != GLX_RGBA_TYPE) {
    std::fprintf(stderr, "glstream: glXCreateNewContext: render type 0x%x unsupported (RGBA only)\n", render_type);
    return nullptr;
  }
  Request request;
  request.render_type = render_type;
  return create_context(dpy, config, config->screen, share, request);
}

GLS_EXPORT GLXContext glXCreateContextAttribsARB(Display* dpy, GLXFBConfig fbconfig, GLXContext share,
                                                 Bool direct, const int* attribs) {
  const FakeConfig* config = nullptr;
  int screen = DefaultScreen(dpy);
  if (fbconfig) {
    config = config_from_handle(fbconfig);
    if (!config) {
      std::fprintf(stderr, "glstream: glXCreateContextAttribsARB: %p is not a glstream GLXFBConfig\n",
                   static_cast<void*>(fbconfig));
      return nullptr;
    }
    screen = config->screen;
  }
  Request request;
  request.major = 1;
  request.minor = 0;
  bool asked_version = false;
  for (const int* a = attribs; a && a[0] != None; a += 2) {
    switch (a[0]) {
      case GLX_CONTEXT_MAJOR_VERSION_ARB: request.major = a[1]; asked_version = true; break;
      case GLX_CONTEXT_MINOR_VERSION_ARB: request.minor = a[1]; asked_version = true; break;
      case GLX_CONTEXT_FLAGS_ARB: request.flags = a[1]; break;
      case GLX_CONTEXT_PROFILE_MASK_ARB:
        if (a[1] & GLX_CONTEXT_CORE_PROFILE_BIT_ARB) {
          request.core = true;
        } else if (!(a[1] & GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB)) {
          std::fprintf(stderr, "glstream: glXCreateContextAttribsARB: profile mask 0x%x unsupported\n", a[1]);
          return nullptr;
        }
        break;
      case GLX_RENDER_TYPE:
        if (a[1] != GLX_RGBA_TYPE) {
          std::fprintf(stderr, "glstream: glXCreateContextAttribsARB: render type 0x%x unsupported\n", a[1]);
          return nullptr;
        }
        break;
      case GLX_SCREEN: screen = a[1]; break;
      default:
        std::fprintf(stderr, "glstream: glXCreateContextAttribsARB: attribute 0x%x ignored\n", a[0]);
        break;
    }
  }
  // The default 1.0 asks for nothing in particular: the chain picks (as for
  // glXCreateContext). Versions above what the renderer has pass through; it clamps.
  if (!asked_version || (request.major == 1 && request.minor == 0)) request.major = request.minor = 0;
  if (!config) config = default_config(dpy, screen);
  return create_context(dpy, config, screen, share, request);
}

GLS_EXPORT void glXDestroyContext(Display* dpy, GLXContext handle) {
  FakeContext* c = context_from_handle(handle);
  if (!c) return;
  std::lock_guard lock(mutex);
  if (c->destroyed) return;
  c->destroyed = true;
  if (c->current_on == 0) {
    gls_head->glsContextDestroy(c->id);
    c->magic = 0;
    delete c;
  }
}

GLS_EXPORT Bool glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
  return make_current(dpy, drawable, drawable, ctx);
}

GLS_EXPORT Bool glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
  return make_current(dpy, draw, read, ctx);
}

GLS_EXPORT GLXContext glXGetCurrentContext(void) {
  return reinterpret_cast<GLXContext>(thread_current.state.context);
}
GLS_EXPORT GLXDrawable glXGetCurrentDrawable(void) { return thread_current.state.draw; }
GLS_EXPORT GLXDrawable glXGetCurrentReadDrawable(void) { return thread_current.state.read; }
GLS_EXPORT Display* glXGetCurrentDisplay(void) { return thread_current.state.display; }

GLS_EXPORT Bool glXIsDirect(Display* dpy, GLXContext ctx) { return True; }

GLS_EXPORT int glXQueryContext(Display* dpy, GLXContext handle, int attribute, int* value) {
  FakeContext* c = context_from_handle(handle);
  if (!c) return GLX_BAD_CONTEXT;
  switch (attribute) {
    case GLX_FBCONFIG_ID: *value = c->config ? c->config->id : 0; return Success;
    case GLX_RENDER_TYPE: *value = c->render_type; return Success;
    case GLX_SCREEN: *value = c->screen; return Success;
    default: return GLX_BAD_ATTRIBUTE;
  }
}

GLS_EXPORT void glXCopyContext(Display* dpy, GLXContext src, GLXContext dst, unsigned long mask) {
  static std::atomic<bool> reported{false};
  if (!reported.exchange(true))
    std::fprintf(stderr, "glstream: glXCopyContext is not supported by glstream's GLX; call ignored\n");
}
