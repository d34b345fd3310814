// Shared helpers for the native GL test programs: argument parsing, X window +
// GLX context setup, back-buffer readback and PNG writing.
//
// These programs are ordinary GL applications (they include <GL/gl.h> and link
// -lGL -lX11): they are the oracle glstream is compared against. Every program
// renders `frames` double-buffered frames whose content depends only on the frame
// index, reads the back buffer of the last frame before swapping, and writes it
// as a PNG. Any failure prints a message naming the program and returns non-zero.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace apps {

struct Options {
  int frames = 5;
  int width = 256;
  int height = 256;
  std::string out;            // empty: do not write a PNG
  bool polygon_line = false;  // --polygon-mode line
};

// Removes every `flag` (a program's own option, e.g. --local) from argv, shrinking argc,
// before parse_options sees the rest; true if it was given.
bool take_flag(int& argc, char** argv, const char* flag);

// Parses --frames N, --size WxH, --out PATH.png, --polygon-mode fill|line.
// On error prints usage to stderr and exits with status 2.
Options parse_options(int argc, char** argv, const char* program);

// The polygon mode the program uses wherever it would set one: GL_LINE under
// --polygon-mode line (what the wireframe SPU should produce), else `wanted`.
GLenum polygon_mode(const Options& options, GLenum wanted = GL_FILL);
void apply_polygon_mode(const Options& options, GLenum wanted = GL_FILL);

// A mapped X window with a current GLX context.
struct Window {
  Display* display = nullptr;
  ::Window window = 0;
  Colormap colormap = 0;
  GLXContext context = nullptr;
  int width = 0;
  int height = 0;
};

// Legacy path, like classic apps: glXChooseVisual + glXCreateContext + glXMakeCurrent.
// `display` may be null (then XOpenDisplay(NULL) is used; the Window owns it).
bool create_legacy_window(const Options& options, const char* title, Window& out,
                          std::string& error);
// Modern path: glXChooseFBConfig + glXCreateContextAttribsARB(major.minor, core)
// + glXMakeContextCurrent.
bool create_core_window(const Options& options, const char* title, int major,
                        int minor, Window& out, std::string& error);
void destroy_window(Window& window);

// Resolves a GL/GLX entry point through glXGetProcAddressARB (as real apps do).
// Exits with status 1 naming the function if it cannot be resolved.
void* get_proc(const char* name);
template <typename Fn>
Fn proc(const char* name) {
  return reinterpret_cast<Fn>(get_proc(name));
}

// Reads the current back buffer (glReadBuffer(GL_BACK), RGBA/UNSIGNED_BYTE) with a
// non-default GL_PACK_ALIGNMENT of 8, and returns tightly packed top-down rows.
// Restores the pack alignment to 4 afterwards.
std::vector<uint8_t> read_back_buffer(int width, int height);

// Writes top-down RGBA8 rows to a PNG file.
bool write_png(const std::string& path, int width, int height,
               const std::vector<uint8_t>& rgba, std::string& error);

// Inserts `suffix` before a trailing ".png" (or appends it).
std::string with_suffix(const std::string& path, const std::string& suffix);

// On the last frame reads the back buffer and writes options.out (if set), then
// swaps. Returns false (with message) on failure.
bool end_frame(const Options& options, const Window& window, int frame,
               const std::string& out_path, std::string& error);

// Checks glGetError() until it is clean; returns false and names every pending
// error if there was one.
bool check_gl_errors(const char* where, std::string& error);

// Prints "<program>: <message>" and returns 1 (for `return fail(...)`).
int fail(const char* program, const std::string& message);

}  // namespace apps
