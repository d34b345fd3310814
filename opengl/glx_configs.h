// The fake GLX framebuffer configurations: built from the screen's real TrueColor
// visuals, so the XVisualInfo an app gets is one it can create windows with.
#pragma once
#include <vector>

#include "glx_common.h"

namespace gls::interposer {

struct FakeConfig {
  unsigned magic;  // kConfigMagic: GLXFBConfig handles from the app are checked
  int id;          // GLX_FBCONFIG_ID, unique in the process
  int screen;
  VisualID visual_id;
  int visual_depth;
  int red, green, blue, alpha;
  int depth, stencil;
  int doublebuffer;
  int sample_buffers, samples;
};
constexpr unsigned kConfigMagic = 0x676c7366;  // "glsf"

// Every config of a screen, in id order; built on first use, never freed (handles stay
// valid for the life of the process).
const std::vector<const FakeConfig*>& screen_configs(Display* dpy, int screen);

// nullptr unless `handle` is one of ours.
const FakeConfig* config_from_handle(GLXFBConfig handle);
inline GLXFBConfig to_handle(const FakeConfig* c) {
  return reinterpret_cast<GLXFBConfig>(const_cast<FakeConfig*>(c));
}

// glXChooseFBConfig's matching and sorting (GLX 1.4 §3.3.3). Returns nothing on an
// unknown attribute.
std::vector<const FakeConfig*> choose_configs(Display* dpy, int screen, const int* attribs);
// glXChooseVisual's rules (GLX 1.4 §3.3.3 for visuals): boolean tokens without values,
// single-buffered and color-index unless asked otherwise. The best match or nullptr.
const FakeConfig* choose_visual_config(Display* dpy, int screen, const int* attribs);

// GLX_BAD_ATTRIBUTE for an attribute we don't know.
int config_attrib(const FakeConfig& c, int attribute, int* value);

// The config a visual stands for: the one last handed out with it (glXChooseVisual,
// glXGetVisualFromFBConfig), else the first config built on it. nullptr if none.
const FakeConfig* config_for_visual(Display* dpy, VisualID visual);
void remember_visual_choice(Display* dpy, const FakeConfig* c);

// An XVisualInfo the app frees with XFree.
XVisualInfo* visual_info_for(Display* dpy, const FakeConfig& c);

// GLS_* visual bits (red..alpha, depth, stencil, doublebuffer, samples) appended to a
// GLS attribute list.
void append_visual_attribs(const FakeConfig& c, std::vector<GLint>& attribs);

}  // namespace gls::interposer
