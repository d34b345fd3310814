// The fake config table (see glx_configs.h). Each suitable real visual family (8-bit
// TrueColor channels, depth 24 or 32) gets these variants:
//   double- and single-buffered, each with depth 24 / stencil 8, depth 24 only, and
//   neither; and double-buffered, depth 24 / stencil 8, 4x multisample
// all RGBA8: the render SPU renders into its own RGBA8 buffers whatever the window's
// depth. Where the server has enough identical visuals (a GLX-capable server adds
// hundreds), every config gets its own, so a visual names exactly one config; otherwise
// configs share visuals and the last one handed out with a visual wins.
#include "glx_configs.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace gls::interposer {
namespace {

struct ScreenKey {
  std::string display;
  int screen;
  bool operator<(const ScreenKey& o) const {
    return display != o.display ? display < o.display : screen < o.screen;
  }
};

// GLX_DONT_CARE is 0xFFFFFFFF; attribute lists are ints.
constexpr int kDontCare = static_cast<int>(GLX_DONT_CARE);

std::mutex mutex;
// Never destroyed: app threads may still call GLX while the process exits.
// Built on first use (nothing runs at load time) and never destroyed.
std::map<ScreenKey, std::vector<const FakeConfig*>>& tables() {
  static auto* t = new std::map<ScreenKey, std::vector<const FakeConfig*>>;
  return *t;
}
std::map<std::pair<std::string, VisualID>, const FakeConfig*>& visual_configs() {
  static auto* t = new std::map<std::pair<std::string, VisualID>, const FakeConfig*>;
  return *t;
}
std::atomic<int> next_config_id{1};

std::string display_key(Display* dpy) {
  const char* s = DisplayString(dpy);
  return s ? s : "";
}

bool eight_bits(unsigned long mask) { return __builtin_popcountl(mask) == 8; }

struct Variant {
  int doublebuffer, depth, stencil, samples;
};
// Depth 24 without stencil too: apps like glmark2 reject configs carrying a stencil
// buffer they did not ask for.
constexpr Variant kVariants[] = {{1, 24, 8, 0}, {1, 24, 0, 0}, {1, 0, 0, 0}, {0, 24, 8, 0},
                                 {0, 24, 0, 0}, {0, 0, 0, 0},  {1, 24, 8, 4}};

std::vector<const FakeConfig*> build_table(Display* dpy, int screen) {
  XVisualInfo wanted{};
  wanted.screen = screen;
  wanted.c_class = TrueColor;
  int count = 0;
  XVisualInfo* visuals = XGetVisualInfo(dpy, VisualScreenMask | VisualClassMask, &wanted, &count);
  VisualID default_visual = XVisualIDFromVisual(DefaultVisual(dpy, screen));
  std::vector<const FakeConfig*> table;
  std::string key = display_key(dpy);
  for (int depth : {24, 32}) {
    std::vector<const XVisualInfo*> family;
    for (int i = 0; i < count; ++i) {
      const XVisualInfo& v = visuals[i];
      if (v.depth == depth && eight_bits(v.red_mask) && eight_bits(v.green_mask) && eight_bits(v.blue_mask))
        family.push_back(&v);
    }
    // The default visual first: the common case then needs no special colormap.
    std::stable_partition(family.begin(), family.end(),
                          [&](const XVisualInfo* v) { return v->visualid == default_visual; });
    if (family.empty()) continue;
    size_t k = 0;
    for (const Variant& variant : kVariants) {
      const XVisualInfo* v = family[k++ % family.size()];
      auto* c = new FakeConfig{kConfigMagic, next_config_id++, screen, v->visualid, v->depth,
                               8, 8, 8, 8, variant.depth, variant.stencil, variant.doublebuffer,
                               variant.samples ? 1 : 0, variant.samples};
      table.push_back(c);
      visual_configs().emplace(std::make_pair(key, v->visualid), c);  // first one wins
    }
  }
  if (visuals) XFree(visuals);
  if (table.empty())
    std::fprintf(stderr, "glstream: display %s screen %d has no 24/32-bit TrueColor visual; GLX has no configs\n",
                 key.c_str(), screen);
  return table;
}

// How glXChooseFBConfig compares an attribute (GLX 1.4 table 3.4).
enum class Rule { Minimum, Exact, Mask, Ignore };

struct Criterion {
  int attribute;
  int default_value;
  Rule rule;
};
constexpr Criterion kCriteria[] = {
    {GLX_FBCONFIG_ID, kDontCare, Rule::Exact},  // handled specially
    {GLX_BUFFER_SIZE, 0, Rule::Minimum},
    {GLX_LEVEL, 0, Rule::Exact},
    {GLX_DOUBLEBUFFER, kDontCare, Rule::Exact},
    {GLX_STEREO, False, Rule::Exact},
    {GLX_AUX_BUFFERS, 0, Rule::Minimum},
    {GLX_RED_SIZE, 0, Rule::Minimum},
    {GLX_GREEN_SIZE, 0, Rule::Minimum},
    {GLX_BLUE_SIZE, 0, Rule::Minimum},
    {GLX_ALPHA_SIZE, 0, Rule::Minimum},
    {GLX_DEPTH_SIZE, 0, Rule::Minimum},
    {GLX_STENCIL_SIZE, 0, Rule::Minimum},
    {GLX_ACCUM_RED_SIZE, 0, Rule::Minimum},
    {GLX_ACCUM_GREEN_SIZE, 0, Rule::Minimum},
    {GLX_ACCUM_BLUE_SIZE, 0, Rule::Minimum},
    {GLX_ACCUM_ALPHA_SIZE, 0, Rule::Minimum},
    {GLX_SAMPLE_BUFFERS, 0, Rule::Minimum},
    {GLX_SAMPLES, 0, Rule::Minimum},
    {GLX_RENDER_TYPE, GLX_RGBA_BIT, Rule::Mask},
    {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, Rule::Mask},
    {GLX_X_RENDERABLE, kDontCare, Rule::Exact},
    {GLX_X_VISUAL_TYPE, kDontCare, Rule::Exact},
    {GLX_CONFIG_CAVEAT, kDontCare, Rule::Exact},
    {GLX_TRANSPARENT_TYPE, GLX_NONE, Rule::Exact},
    {GLX_TRANSPARENT_INDEX_VALUE, kDontCare, Rule::Ignore},
    {GLX_TRANSPARENT_RED_VALUE, kDontCare, Rule::Ignore},
    {GLX_TRANSPARENT_GREEN_VALUE, kDontCare, Rule::Ignore},
    {GLX_TRANSPARENT_BLUE_VALUE, kDontCare, Rule::Ignore},
    {GLX_TRANSPARENT_ALPHA_VALUE, kDontCare, Rule::Ignore},
    {GLX_MAX_PBUFFER_WIDTH, 0, Rule::Ignore},
    {GLX_MAX_PBUFFER_HEIGHT, 0, Rule::Ignore},
    {GLX_MAX_PBUFFER_PIXELS, 0, Rule::Ignore},
    {GLX_VISUAL_ID, kDontCare, Rule::Exact},
    {GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB, kDontCare, Rule::Exact},
    {GLX_BIND_TO_TEXTURE_RGB_EXT, kDontCare, Rule::Exact},
    {GLX_BIND_TO_TEXTURE_RGBA_EXT, kDontCare, Rule::Exact},
};

const Criterion* criterion(int attribute) {
  for (const Criterion& c : kCriteria)
    if (c.attribute == attribute) return &c;
  return nullptr;
}

constexpr int kMaxPbufferSize = 8192;

// Requested values by criterion index; false on an unknown attribute.
bool parse_requests(const int* attribs, std::vector<int>& requested) {
  requested.resize(std::size(kCriteria));
  for (size_t i = 0; i < std::size(kCriteria); ++i) requested[i] = kCriteria[i].default_value;
  for (const int* a = attribs; a && a[0] != None; a += 2) {
    const Criterion* c = criterion(a[0]);
    if (!c) {
      std::fprintf(stderr, "glstream: glXChooseFBConfig: unknown attribute 0x%x; no configs match\n", a[0]);
      return false;
    }
    requested[c - kCriteria] = a[1];
  }
  return true;
}

bool matches(const FakeConfig& c, const std::vector<int>& requested) {
  for (size_t i = 0; i < std::size(kCriteria); ++i) {
    const Criterion& crit = kCriteria[i];
    int want = requested[i];
    if (crit.rule == Rule::Ignore || want == kDontCare) continue;
    int have = 0;
    config_attrib(c, crit.attribute, &have);
    switch (crit.rule) {
      case Rule::Minimum:
        if (have < want) return false;
        break;
      case Rule::Exact:
        if (have != want) return false;
        break;
      case Rule::Mask:
        if ((have & want) != want) return false;
        break;
      case Rule::Ignore:
        break;
    }
  }
  return true;
}

int requested_of(const std::vector<int>& requested, int attribute) {
  return requested[criterion(attribute) - kCriteria];
}

// GLX 1.4 §3.3.3 sort order: caveat, more requested colour bits, smaller buffer,
// single before double, fewer aux, sample buffers, samples, smaller depth, stencil,
// (accum and visual type are equal for all of ours), then id.
void sort_configs(std::vector<const FakeConfig*>& configs, const std::vector<int>& requested) {
  auto color_bits = [&](const FakeConfig& c) {
    int total = 0;
    const std::pair<int, int> channels[] = {{GLX_RED_SIZE, c.red}, {GLX_GREEN_SIZE, c.green},
                                            {GLX_BLUE_SIZE, c.blue}, {GLX_ALPHA_SIZE, c.alpha}};
    for (auto [attribute, bits] : channels) {
      int want = requested_of(requested, attribute);
      if (want != 0 && want != kDontCare) total += bits;
    }
    return total;
  };
  std::stable_sort(configs.begin(), configs.end(), [&](const FakeConfig* a, const FakeConfig* b) {
    if (int ca = color_bits(*a), cb = color_bits(*b); ca != cb) return ca > cb;
    int sa = a->red + a->green + a->blue + a->alpha, sb = b->red + b->green + b->blue + b->alpha;
    if (sa != sb) return sa < sb;
    if (a->doublebuffer != b->doublebuffer) return a->doublebuffer < b->doublebuffer;
    if (a->sample_buffers != b->sample_buffers) return a->sample_buffers < b->sample_buffers;
    if (a->samples != b->samples) return a->samples < b->samples;
    if (a->depth != b->depth) return a->depth < b->depth;
    if (a->stencil != b->stencil) return a->stencil < b->stencil;
    return a->id < b->id;
  });
}

}  // namespace

const std::vector<const FakeConfig*>& screen_configs(Display* dpy, int screen) {
  std::lock_guard lock(mutex);
  ScreenKey key{display_key(dpy), screen};
  auto it = tables().find(key);
  if (it == tables().end()) it = tables().emplace(key, build_table(dpy, screen)).first;
  return it->second;
}

const FakeConfig* config_from_handle(GLXFBConfig handle) {
  auto* c = reinterpret_cast<const FakeConfig*>(handle);
  return c && c->magic == kConfigMagic ? c : nullptr;
}

std::vector<const FakeConfig*> choose_configs(Display* dpy, int screen, const int* attribs) {
  std::vector<int> requested;
  if (!parse_requests(attribs, requested)) return {};
  const auto& all = screen_configs(dpy, screen);
  // GLX_FBCONFIG_ID, when given, overrides every other attribute.
  if (int id = requested_of(requested, GLX_FBCONFIG_ID); id != kDontCare) {
    for (const FakeConfig* c : all)
      if (c->id == id) return {c};
    return {};
  }
  std::vector<const FakeConfig*> result;
  for (const FakeConfig* c : all)
    if (matches(*c, requested)) result.push_back(c);
  sort_configs(result, requested);
  return result;
}

const FakeConfig* choose_visual_config(Display* dpy, int screen, const int* attribs) {
  // Translate the glXChooseVisual list into glXChooseFBConfig terms.
  std::vector<int> fb = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_X_RENDERABLE, True};
  bool rgba = false, doublebuffer = false, stereo = false;
  for (const int* a = attribs; a && *a != None; ++a) {
    switch (*a) {
      case GLX_USE_GL: break;
      case GLX_RGBA: rgba = true; break;
      case GLX_DOUBLEBUFFER: doublebuffer = true; break;
      case GLX_STEREO: stereo = true; break;
      case GLX_BUFFER_SIZE: case GLX_LEVEL: case GLX_AUX_BUFFERS: case GLX_RED_SIZE:
      case GLX_GREEN_SIZE: case GLX_BLUE_SIZE: case GLX_ALPHA_SIZE: case GLX_DEPTH_SIZE:
      case GLX_STENCIL_SIZE: case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE:
      case GLX_ACCUM_BLUE_SIZE: case GLX_ACCUM_ALPHA_SIZE: case GLX_SAMPLE_BUFFERS:
      case GLX_SAMPLES: case GLX_VISUAL_ID:
        fb.push_back(a[0]);
        fb.push_back(a[1]);
        ++a;
        break;
      default:
        // GLX_EXT_visual_info / visual_rating tokens (X_VISUAL_TYPE, TRANSPARENT_*,
        // VISUAL_CAVEAT) and the other FBConfig attributes take a value, as above.
        if (!criterion(*a)) {
          std::fprintf(stderr, "glstream: glXChooseVisual: unknown attribute 0x%x; no visual matches\n", *a);
          return nullptr;
        }
        fb.push_back(a[0]);
        fb.push_back(a[1]);
        ++a;
        break;
    }
  }
  // Without GLX_RGBA the spec asks for color-index visuals, which we don't have.
  fb.insert(fb.end(), {GLX_RENDER_TYPE, rgba ? GLX_RGBA_BIT : GLX_COLOR_INDEX_BIT,
                       GLX_DOUBLEBUFFER, doublebuffer ? True : False, GLX_STEREO, stereo ? True : False, None});
  auto found = choose_configs(dpy, screen, fb.data());
  return found.empty() ? nullptr : found.front();
}

int config_attrib(const FakeConfig& c, int attribute, int* value) {
  switch (attribute) {
    case GLX_USE_GL: *value = True; return Success;
    case GLX_RGBA: *value = True; return Success;
    case GLX_BUFFER_SIZE: *value = c.red + c.green + c.blue + c.alpha; return Success;
    case GLX_LEVEL: *value = 0; return Success;
    case GLX_DOUBLEBUFFER: *value = c.doublebuffer; return Success;
    case GLX_STEREO: *value = False; return Success;
    case GLX_AUX_BUFFERS: *value = 0; return Success;
    case GLX_RED_SIZE: *value = c.red; return Success;
    case GLX_GREEN_SIZE: *value = c.green; return Success;
    case GLX_BLUE_SIZE: *value = c.blue; return Success;
    case GLX_ALPHA_SIZE: *value = c.alpha; return Success;
    case GLX_DEPTH_SIZE: *value = c.depth; return Success;
    case GLX_STENCIL_SIZE: *value = c.stencil; return Success;
    case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE: case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE: *value = 0; return Success;
    case GLX_SAMPLE_BUFFERS: *value = c.sample_buffers; return Success;
    case GLX_SAMPLES: *value = c.samples; return Success;
    case GLX_FBCONFIG_ID: *value = c.id; return Success;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_BIT; return Success;
    case GLX_DRAWABLE_TYPE: *value = GLX_WINDOW_BIT | GLX_PBUFFER_BIT; return Success;
    case GLX_X_RENDERABLE: *value = True; return Success;
    case GLX_VISUAL_ID: *value = static_cast<int>(c.visual_id); return Success;
    case GLX_X_VISUAL_TYPE: *value = GLX_TRUE_COLOR; return Success;
    case GLX_CONFIG_CAVEAT: *value = GLX_NONE; return Success;
    case GLX_TRANSPARENT_TYPE: *value = GLX_NONE; return Success;
    case GLX_TRANSPARENT_INDEX_VALUE: case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE: case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: *value = 0; return Success;
    case GLX_MAX_PBUFFER_WIDTH: case GLX_MAX_PBUFFER_HEIGHT: *value = kMaxPbufferSize; return Success;
    case GLX_MAX_PBUFFER_PIXELS: *value = kMaxPbufferSize * kMaxPbufferSize; return Success;
    case GLX_SCREEN: *value = c.screen; return Success;
    case GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB: *value = False; return Success;
    case GLX_BIND_TO_TEXTURE_RGB_EXT: case GLX_BIND_TO_TEXTURE_RGBA_EXT: *value = False; return Success;
    default: return GLX_BAD_ATTRIBUTE;
  }
}

const FakeConfig* config_for_visual(Display* dpy, VisualID visual) {
  for (int s = 0; s < ScreenCount(dpy); ++s) screen_configs(dpy, s);  // builds the visual map
  std::lock_guard lock(mutex);
  auto it = visual_configs().find({display_key(dpy), visual});
  return it == visual_configs().end() ? nullptr : it->second;
}

void remember_visual_choice(Display* dpy, const FakeConfig* c) {
  std::lock_guard lock(mutex);
  visual_configs()[{display_key(dpy), c->visual_id}] = c;
}

XVisualInfo* visual_info_for(Display* dpy, const FakeConfig& c) {
  XVisualInfo wanted{};
  wanted.visualid = c.visual_id;
  wanted.screen = c.screen;
  int count = 0;
  return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &wanted, &count);
}

void append_visual_attribs(const FakeConfig& c, std::vector<GLint>& attribs) {
  attribs.insert(attribs.end(), {GLS_RED_SIZE, c.red, GLS_GREEN_SIZE, c.green, GLS_BLUE_SIZE, c.blue,
                                 GLS_ALPHA_SIZE, c.alpha, GLS_DEPTH_SIZE, c.depth, GLS_STENCIL_SIZE,
                                 c.stencil, GLS_DOUBLEBUFFER, c.doublebuffer, GLS_SAMPLES, c.samples});
}

}  // namespace gls::interposer
