#include "glstream/wire_names.h"

namespace gls::wire {

const char* name_type_label(NameType t) {
  switch (t) {
    case NameType::kTexture: return "texture";
    case NameType::kBuffer: return "buffer";
    case NameType::kRenderbuffer: return "renderbuffer";
    case NameType::kSampler: return "sampler";
    case NameType::kShaderProgram: return "shader/program";
    case NameType::kSync: return "sync";
    case NameType::kDisplayList: return "display list";
    case NameType::kFramebuffer: return "framebuffer";
    case NameType::kVertexArray: return "vertex array";
    case NameType::kQuery: return "query";
    case NameType::kTransformFeedback: return "transform feedback";
    case NameType::kProgramPipeline: return "program pipeline";
    case NameType::kCount: break;
  }
  return "?";
}

void ContextGroups::context_created(uint32_t context, uint32_t share_context) {
  std::lock_guard lock(mutex_);
  uint32_t root = context;
  if (share_context) {
    auto it = group_of_.find(share_context);
    root = it == group_of_.end() ? share_context : it->second;
  }
  group_of_[context] = root;
}

void ContextGroups::context_destroyed(uint32_t context) {
  // The group lives on while another member does; its names stay valid for them.
  std::lock_guard lock(mutex_);
  group_of_.erase(context);
}

uint64_t ContextGroups::scope(uint32_t context, NameType type) const {
  // Container names are per context; the others per share group. The top bit keeps
  // the two kinds of scope apart.
  if (is_per_context(type)) return (uint64_t{1} << 63) | context;
  std::lock_guard lock(mutex_);
  auto it = group_of_.find(context);
  return it == group_of_.end() ? context : it->second;
}

ClientNames& ClientNames::process() {
  static ClientNames names;
  return names;
}

uint32_t ClientNames::allocate(uint32_t context, NameType type, int64_t count) {
  if (count <= 0) return 0;
  const auto key = std::make_pair(groups_.scope(context, type), type);
  std::lock_guard lock(mutex_);
  uint64_t& next = next_.try_emplace(key, 1).first->second;
  if (next + static_cast<uint64_t>(count) > 0xFFFFFFFFull) return 0;  // namespace exhausted
  const uint32_t first = static_cast<uint32_t>(next);
  next += static_cast<uint64_t>(count);
  return first;
}

uint64_t ClientNames::allocate_sync() {
  std::lock_guard lock(mutex_);
  return next_sync_++;
}

}  // namespace gls::wire
