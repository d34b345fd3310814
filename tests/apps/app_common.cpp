#include "app_common.h"

#include <png.h>
#include <poll.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace apps {
namespace {

[[noreturn]] void usage(const char* program, const std::string& message) {
  std::fprintf(stderr,
               "%s: %s\nusage: %s [--frames N] [--size WxH] [--out PATH.png] "
               "[--polygon-mode fill|line]\n",
               program, message.c_str(), program);
  std::exit(2);
}

bool parse_int(const char* text, int& value) {
  char* end = nullptr;
  long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v <= 0 || v > 16384) return false;
  value = static_cast<int>(v);
  return true;
}

// Waits (at most 5 s) for the window's MapNotify, so the first frame renders into
// a window the server has really mapped. Polls the connection instead of sleeping.
bool wait_for_map(Display* display, ::Window window, std::string& error) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    while (XPending(display) > 0) {
      XEvent event;
      XNextEvent(display, &event);
      if (event.type == MapNotify && event.xmap.window == window) return true;
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      error = "timed out after 5 s waiting for MapNotify of the test window";
      return false;
    }
    pollfd fd{ConnectionNumber(display), POLLIN, 0};
    poll(&fd, 1, static_cast<int>(left.count()));
  }
}

bool display_error(std::string& error) {
  const char* name = std::getenv("DISPLAY");
  error = name ? "cannot open X display '" + std::string(name) + "'"
               : std::string("cannot open an X display: DISPLAY is not set");
  return false;
}

bool create_x_window(Display* display, XVisualInfo* visual, const Options& options,
                     const char* title, Window& out, std::string& error) {
  ::Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes attributes{};
  attributes.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  attributes.border_pixel = 0;
  attributes.event_mask = StructureNotifyMask | ExposureMask;
  out.window = XCreateWindow(display, root, 0, 0, options.width, options.height, 0,
                             visual->depth, InputOutput, visual->visual,
                             CWBorderPixel | CWColormap | CWEventMask, &attributes);
  if (!out.window) {
    error = "XCreateWindow failed";
    return false;
  }
  out.colormap = attributes.colormap;
  out.width = options.width;
  out.height = options.height;
  XStoreName(display, out.window, title);
  XMapWindow(display, out.window);
  return wait_for_map(display, out.window, error);
}

}  // namespace

bool take_flag(int& argc, char** argv, const char* flag) {
  bool given = false;
  int kept = 0;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], flag) == 0) given = true;
    else argv[kept++] = argv[i];
  }
  argc = kept;
  return given;
}

Options parse_options(int argc, char** argv, const char* program) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(program, arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--frames") {
      if (!parse_int(value(), options.frames)) usage(program, "bad --frames value");
    } else if (arg == "--size") {
      std::string size = value();
      auto x = size.find('x');
      if (x == std::string::npos ||
          !parse_int(size.substr(0, x).c_str(), options.width) ||
          !parse_int(size.substr(x + 1).c_str(), options.height))
        usage(program, "bad --size value '" + size + "' (want WxH)");
    } else if (arg == "--out") {
      options.out = value();
    } else if (arg == "--polygon-mode") {
      std::string mode = value();
      if (mode == "line") options.polygon_line = true;
      else if (mode == "fill") options.polygon_line = false;
      else usage(program, "bad --polygon-mode '" + mode + "' (want fill or line)");
    } else {
      usage(program, "unknown argument '" + arg + "'");
    }
  }
  return options;
}

GLenum polygon_mode(const Options& options, GLenum wanted) {
  return options.polygon_line ? GL_LINE : wanted;
}

void apply_polygon_mode(const Options& options, GLenum wanted) {
  glPolygonMode(GL_FRONT_AND_BACK, polygon_mode(options, wanted));
}

bool create_legacy_window(const Options& options, const char* title, Window& out,
                          std::string& error) {
  out.display = XOpenDisplay(nullptr);
  if (!out.display) {
    return display_error(error);
  }
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                      GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, None};
  XVisualInfo* visual =
      glXChooseVisual(out.display, DefaultScreen(out.display), attributes);
  if (!visual) {
    error = "glXChooseVisual found no double-buffered RGB8 depth24 visual";
    return false;
  }
  bool ok = create_x_window(out.display, visual, options, title, out, error);
  if (ok) {
    out.context = glXCreateContext(out.display, visual, nullptr, True);
    if (!out.context) {
      error = "glXCreateContext failed";
      ok = false;
    } else if (!glXMakeCurrent(out.display, out.window, out.context)) {
      error = "glXMakeCurrent failed";
      ok = false;
    }
  }
  XFree(visual);
  return ok;
}

bool create_core_window(const Options& options, const char* title, int major,
                        int minor, Window& out, std::string& error) {
  out.display = XOpenDisplay(nullptr);
  if (!out.display) {
    return display_error(error);
  }
  int fb_attributes[] = {GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                         GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True,
                         GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                         GLX_DEPTH_SIZE, 24, None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(out.display, DefaultScreen(out.display),
                                           fb_attributes, &count);
  if (!configs || count == 0) {
    error = "glXChooseFBConfig found no double-buffered RGB8 depth24 config";
    return false;
  }
  GLXFBConfig config = configs[0];
  XFree(configs);
  XVisualInfo* visual = glXGetVisualFromFBConfig(out.display, config);
  if (!visual) {
    error = "glXGetVisualFromFBConfig returned no visual";
    return false;
  }
  bool ok = create_x_window(out.display, visual, options, title, out, error);
  XFree(visual);
  if (!ok) return false;

  auto create_context = proc<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
      "glXCreateContextAttribsARB");
  int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, major,
                              GLX_CONTEXT_MINOR_VERSION_ARB, minor,
                              GLX_CONTEXT_PROFILE_MASK_ARB,
                              GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
  out.context = create_context(out.display, config, nullptr, True, context_attributes);
  if (!out.context) {
    error = "glXCreateContextAttribsARB(" + std::to_string(major) + "." +
            std::to_string(minor) + " core) failed";
    return false;
  }
  if (!glXMakeContextCurrent(out.display, out.window, out.window, out.context)) {
    error = "glXMakeContextCurrent failed";
    return false;
  }
  return true;
}

void destroy_window(Window& window) {
  if (!window.display) return;
  glXMakeCurrent(window.display, None, nullptr);
  if (window.context) glXDestroyContext(window.display, window.context);
  if (window.window) XDestroyWindow(window.display, window.window);
  if (window.colormap) XFreeColormap(window.display, window.colormap);
  XCloseDisplay(window.display);
  window = Window{};
}

void* get_proc(const char* name) {
  void* fn = reinterpret_cast<void*>(
      glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
  if (!fn) {
    std::fprintf(stderr, "glXGetProcAddressARB(\"%s\") returned NULL\n", name);
    std::exit(1);
  }
  return fn;
}

std::vector<uint8_t> read_back_buffer(int width, int height) {
  // Alignment 8 makes each row padded whenever width*4 is not a multiple of 8, so
  // the stream must carry pack state faithfully for odd widths.
  const int alignment = 8;
  const size_t row_bytes = static_cast<size_t>(width) * 4;
  const size_t stride = (row_bytes + alignment - 1) / alignment * alignment;
  std::vector<uint8_t> padded(stride * height, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, padded.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  // GL rows are bottom-up; PNG rows are top-down.
  std::vector<uint8_t> rows(row_bytes * height);
  for (int y = 0; y < height; ++y)
    std::memcpy(&rows[row_bytes * (height - 1 - y)], &padded[stride * y], row_bytes);
  return rows;
}

bool write_png(const std::string& path, int width, int height,
               const std::vector<uint8_t>& rgba, std::string& error) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = width;
  image.height = height;
  image.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), width * 4,
                               nullptr)) {
    error = "cannot write PNG '" + path + "': " + image.message;
    return false;
  }
  return true;
}

std::string with_suffix(const std::string& path, const std::string& suffix) {
  const std::string ext = ".png";
  if (path.size() >= ext.size() &&
      path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + suffix + ext;
  return path + suffix;
}

bool end_frame(const Options& options, const Window& window, int frame,
               const std::string& out_path, std::string& error) {
  if (frame == options.frames - 1 && !out_path.empty()) {
    auto pixels = read_back_buffer(window.width, window.height);
    if (!check_gl_errors("reading back the last frame", error)) return false;
    if (!write_png(out_path, window.width, window.height, pixels, error)) return false;
  }
  glXSwapBuffers(window.display, window.window);
  return true;
}

bool check_gl_errors(const char* where, std::string& error) {
  std::string errors;
  for (int i = 0; i < 16; ++i) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04x", e);
    errors += (errors.empty() ? "" : ", ") + std::string(hex);
  }
  if (errors.empty()) return true;
  error = std::string("GL error(s) ") + errors + " after " + where;
  return false;
}

int fail(const char* program, const std::string& message) {
  std::fprintf(stderr, "%s: FAILED: %s\n", program, message.c_str());
  return 1;
}

}  // namespace apps
