#include "options.h"

namespace gls::render {

const GlsOptionDecl k_options[] = {
    {.name = "backend", .type = GLS_OPTION_ENUM, .default_value = "\"auto\"",
     .help = "real GL to render with: auto (glx if $DISPLAY opens, else egl, else osmesa), glx, egl, osmesa",
     .choices = "auto|glx|egl|osmesa"},
    {.name = "own_window", .type = GLS_OPTION_BOOL, .default_value = "false",
     .help = "glx: render into a window of our own instead of the app's X window"},
    {.name = "window_geometry", .type = GLS_OPTION_INT_VECTOR, .default_value = "[0, 0, 0, 0]",
     .help = "own windows: x, y, width, height; width/height 0 follow the app's window size",
     .count = 4, .min_value = -100000, .max_value = 100000},
    {.name = "window_title", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "own windows: title; empty gives \"glstream: <node>\""},
    {.name = "vsync", .type = GLS_OPTION_BOOL, .default_value = "false",
     .help = "glx: honour the app's swap interval (false: swap interval 0, never wait for vblank)"},
    {.name = "save_frames", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "write frames as PNG to this path pattern with one integer conversion, e.g. \"out/frame-%05d.png\""},
    {.name = "save_which", .type = GLS_OPTION_STRING, .default_value = "\"all\"",
     .help = "frames save_frames writes: \"all\", \"last\" (written at exit), or a list like \"0,5,10-20\""},
    {.name = "exit_after_frames", .type = GLS_OPTION_INT, .default_value = "0",
     .help = "end the process with exit(0) after this many frames (0: never); saved frames are flushed first",
     .min_value = 0, .max_value = 1e12},
};
const size_t k_option_count = sizeof k_options / sizeof k_options[0];

}  // namespace gls::render
