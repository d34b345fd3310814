// Display lists (display_lists.cpp): what the tracker needs to follow glNewList/glEndList
// and glCallList(s) as Mesa 22.3's dlist.c does (state_tracker/README.md "Display lists").
//
// A list holds the tracked calls compiled into it as wire records (the packer's
// pack_<command>, pointer arguments copied as GL reads them at compile time); calling it
// decodes them (the unpacker) into the tracking dispatch, so every command the tracker
// follows is recorded and replayed with no per-command code here.
#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "glstream/gl_api.h"

namespace gls::wire {
class Writer;
}

namespace gls::state {

// Mesa's MAX_LIST_NESTING (GL_MAX_LIST_NESTING, the same on every Mesa driver).
constexpr int kMaxListNesting = 64;

struct DisplayList {
  std::vector<uint64_t> words;  // wire records, 8-aligned
  size_t bytes = 0;
  // False when a tracked call compiled into it could not be recorded (the packer refused
  // it): calling it makes the tracker lose its state (Context::take_lost_list()).
  bool followed = true;
};

// A share group's lists, by name (glNewList takes any name; glGenLists makes empty ones,
// which glIsList counts and glCallList runs as nothing).
class DisplayLists {
 public:
  const std::shared_ptr<const DisplayList>* find(GLuint name) const {
    auto it = lists_.find(name);
    return it == lists_.end() ? nullptr : &it->second;
  }
  void set(GLuint name, std::shared_ptr<const DisplayList> list) { lists_[name] = std::move(list); }
  void erase(GLuint name) { lists_.erase(name); }
  size_t size() const { return lists_.size(); }
  template <typename F>
  void for_each(F f) const {
    for (const auto& entry : lists_) f(entry.first);
  }

 private:
  std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists_;
};

// The list being compiled (GL_LIST_INDEX, GL_LIST_MODE) and the calls being executed.
struct ListCompilation {
  GLuint name = 0;  // 0: not compiling
  GLenum mode = 0;
  std::shared_ptr<wire::Writer> writer;  // the records so far
  bool followed = true;
  int call_depth = 0;  // lists being executed (glCallList inside glCallList...)
};

}  // namespace gls::state
