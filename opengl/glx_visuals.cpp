// The GLX entry points over the fake config table (glx_configs.cpp): visuals, FBConfigs
// and their attributes.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "glx_configs.h"

using namespace gls::interposer;

namespace {
// GLXBadFBConfig (glxproto.h), what Mesa answers for a config that is not one.
constexpr int kBadFBConfig = 9;
// An array the app frees with XFree (which is free()).
GLXFBConfig* config_array(const std::vector<const FakeConfig*>& configs, int* count) {
  *count = static_cast<int>(configs.size());
  if (configs.empty()) return nullptr;
  auto* out = static_cast<GLXFBConfig*>(std::malloc(configs.size() * sizeof(GLXFBConfig)));
  for (size_t i = 0; i < configs.size(); ++i) out[i] = to_handle(configs[i]);
  return out;
}
}  // namespace

GLS_EXPORT XVisualInfo* glXChooseVisual(Display* dpy, int screen, int* attribs) {
  const FakeConfig* c = choose_visual_config(dpy, screen, attribs);
  if (!c) return nullptr;
  remember_visual_choice(dpy, c);
  return visual_info_for(dpy, *c);
}

GLS_EXPORT int glXGetConfig(Display* dpy, XVisualInfo* vis, int attribute, int* value) {
  const FakeConfig* c = vis ? config_for_visual(dpy, vis->visualid) : nullptr;
  if (!c) {
    // GLX 1.4 §3.2.2: a visual without GL support answers GLX_USE_GL with False.
    if (attribute == GLX_USE_GL) {
      *value = False;
      return Success;
    }
    return GLX_BAD_VISUAL;
  }
  return config_attrib(*c, attribute, value);
}

GLS_EXPORT GLXFBConfig* glXChooseFBConfig(Display* dpy, int screen, const int* attribs, int* count) {
  return config_array(choose_configs(dpy, screen, attribs), count);
}

GLS_EXPORT GLXFBConfig* glXGetFBConfigs(Display* dpy, int screen, int* count) {
  return config_array(screen_configs(dpy, screen), count);
}

GLS_EXPORT int glXGetFBConfigAttrib(Display* dpy, GLXFBConfig config, int attribute, int* value) {
  const FakeConfig* c = config_from_handle(config);
  if (!c) return kBadFBConfig;
  return config_attrib(*c, attribute, value);
}

GLS_EXPORT XVisualInfo* glXGetVisualFromFBConfig(Display* dpy, GLXFBConfig config) {
  const FakeConfig* c = config_from_handle(config);
  if (!c) return nullptr;
  remember_visual_choice(dpy, c);
  return visual_info_for(dpy, *c);
}
