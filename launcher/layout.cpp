// Where the launcher's companions are: everything relative to the binary itself, so the
// build tree and any install prefix work the same.
#include <system_error>

#include "commands.h"

namespace gls::launcher {

Layout layout() {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  Layout l;
  l.bin_dir = ec ? fs::current_path() : exe.parent_path();
  l.lib_dir = (l.bin_dir / ".." / "lib" / "glstream").lexically_normal();
  l.interposer = l.lib_dir / "libglstream_opengl.so";
  l.spu_dir = l.lib_dir / "spu";
  return l;
}

}  // namespace gls::launcher
