// Server-side object names: translation of client names (docs/decisions.md "Object names").
#include "glstream/wire_decoder.h"

#include <type_traits>

namespace gls::wire {

uint32_t NameSpaces::to_server(uint32_t context, NameType type, uint32_t client) const {
  if (client == 0 || !any_renamed_.load(std::memory_order_relaxed)) return client;
  std::lock_guard lock(mutex_);
  auto scope = renamed_.find({groups_.scope(context, type), type});
  if (scope == renamed_.end()) return client;
  auto it = scope->second.find(client);
  return it == scope->second.end() ? client : it->second;
}

uint32_t NameSpaces::to_client(uint32_t context, NameType type, uint32_t server) const {
  if (server == 0 || !any_renamed_.load(std::memory_order_relaxed)) return server;
  std::lock_guard lock(mutex_);
  const auto key = std::make_pair(groups_.scope(context, type), type);
  auto back = client_of_.find(key);
  if (back != client_of_.end()) {
    auto it = back->second.find(server);
    if (it != back->second.end()) return it->second;
  }
  // Not GL's answer for any renamed client name: the same number on both sides, unless
  // the client's object of that number lives under another server name.
  auto scope = renamed_.find(key);
  return scope != renamed_.end() && scope->second.count(server) ? 0 : server;
}

void NameSpaces::bind(uint32_t context, NameType type, uint32_t client, uint32_t server) {
  std::lock_guard lock(mutex_);
  auto key = std::make_pair(groups_.scope(context, type), type);
  auto& forward = renamed_[key];
  auto& back = client_of_[key];
  // An older renaming of this client name, and an older client of this server name (an
  // object GL deleted, whose name it handed out again), no longer hold.
  if (auto old = forward.find(client); old != forward.end()) {
    if (auto b = back.find(old->second); b != back.end() && b->second == client) back.erase(b);
    forward.erase(old);
  }
  back.erase(server);
  if (client == server) return;  // identity: nothing stored
  forward[client] = server;
  back[server] = client;
  any_renamed_.store(true, std::memory_order_relaxed);
}

GLsync NameSpaces::sync(uint64_t id) const {
  if (id == 0) return nullptr;
  std::lock_guard lock(mutex_);
  auto it = syncs_.find(id);
  // An id never created: GL's answer to a bad sync (GL_INVALID_VALUE) comes from NULL.
  return it == syncs_.end() ? nullptr : it->second;
}

void NameSpaces::bind_sync(uint64_t id, GLsync server) {
  std::lock_guard lock(mutex_);
  syncs_[id] = server;
}

uint32_t RecordContext::name(NameType type, uint32_t client) const {
  return names ? names->to_server(current_context, type, client) : client;
}

const GLuint* RecordContext::names_array(NameType type, const GLuint* client, uint64_t count,
                                         std::vector<GLuint>& scratch) const {
  if (!names || !client) return client;
  for (uint64_t i = 0; i < count; ++i) {
    GLuint s = names->to_server(current_context, type, client[i]);
    if (s != client[i] && scratch.empty()) scratch.assign(client, client + count);
    if (!scratch.empty()) scratch[i] = s;
  }
  return scratch.empty() ? client : scratch.data();
}

GLsync RecordContext::sync(uint64_t id) const {
  if (!names) return reinterpret_cast<GLsync>(static_cast<uintptr_t>(id));
  return names->sync(id);
}

namespace {
// A name as GL converts it to T, and back (names are far below 2^24: floats hold them).
template <typename T>
bool as_name(T v, uint32_t* name) {
  if constexpr (std::is_integral_v<T>) {
    if constexpr (std::is_signed_v<T>)
      if (v < 0) return false;
    if (static_cast<uint64_t>(v) > 0xFFFFFFFFu) return false;
  } else {
    if (!(v >= 0 && v <= T(4294967295.0)) || T(static_cast<uint32_t>(v)) != v) return false;
  }
  *name = static_cast<uint32_t>(v);
  return true;
}

template <typename T>
void translate_back(const NameSpaces* names, uint32_t context, NameType type, T* values, uint64_t count) {
  if (!names || !values) return;
  for (uint64_t i = 0; i < count; ++i) {
    uint32_t server;
    if (as_name(values[i], &server)) values[i] = static_cast<T>(names->to_client(context, type, server));
  }
}
}  // namespace

void RecordContext::names_to_client(NameType type, GLuint* values, uint64_t count) const {
  translate_back(names, current_context, type, values, count);
}
void RecordContext::names_to_client(NameType type, GLint* values, uint64_t count) const {
  translate_back(names, current_context, type, values, count);
}
void RecordContext::names_to_client(NameType type, GLint64* values, uint64_t count) const {
  translate_back(names, current_context, type, values, count);
}
void RecordContext::names_to_client(NameType type, GLfloat* values, uint64_t count) const {
  translate_back(names, current_context, type, values, count);
}
void RecordContext::names_to_client(NameType type, GLdouble* values, uint64_t count) const {
  translate_back(names, current_context, type, values, count);
}

void RecordContext::created(NameType type, const GLuint* client, const GLuint* server, uint64_t count) {
  if (!names) return;
  for (uint64_t i = 0; i < count; ++i)
    if (client[i]) names->bind(current_context, type, client[i], server[i]);
}

void RecordContext::sync_created(uint64_t id, GLsync server) {
  if (names) names->bind_sync(id, server);
}

void RecordContext::lists_created(const GlsDispatch& d, GLuint client_base, GLuint server_base, GLsizei range) {
  // A client may ask for any range; making lists costs a call each, so a hostile range
  // is not honoured beyond this (those names become lists at their glNewList, as GL
  // allows; only glIsList before that differs).
  constexpr GLsizei kMaxListsMade = 1 << 16;
  if (client_base == server_base || client_base == 0 || range <= 0 || range > kMaxListsMade) return;
  if (client_base > 0xFFFFFFFFu - static_cast<GLuint>(range)) return;
  for (GLsizei i = 0; i < range; ++i) {
    d.glNewList(client_base + static_cast<GLuint>(i), GL_COMPILE);
    d.glEndList();
  }
}

void RecordContext::context_created(uint32_t context, uint32_t share_context) {
  if (names) names->groups().context_created(context, share_context);
}

void RecordContext::context_destroyed(uint32_t context) {
  if (names) names->groups().context_destroyed(context);
}

}  // namespace gls::wire
