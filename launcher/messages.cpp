#include <cstdio>
#include <sstream>

#include "commands.h"

namespace gls::launcher {

namespace {
void print_prefixed(const char* prefix, const std::string& message) {
  std::istringstream lines(message);
  for (std::string line; std::getline(lines, line);) std::fprintf(stderr, "%s%s\n", prefix, line.c_str());
  std::fflush(stderr);
}
}  // namespace

void print_error(const std::string& message) { print_prefixed("glstream: error: ", message); }
void print_note(const std::string& message) { print_prefixed("glstream: ", message); }

}  // namespace gls::launcher
