#include "glstream/net/message.h"

#include <cstring>

namespace gls::net {
namespace {

void delete_vector(void*, void* owner) { delete static_cast<std::vector<uint8_t>*>(owner); }

}  // namespace

OutgoingMessage& OutgoingMessage::operator=(OutgoingMessage&& other) noexcept {
  if (this != &other) {
    release_all();
    parts = std::move(other.parts);
    other.parts.clear();
  }
  return *this;
}

OutgoingMessage::~OutgoingMessage() { release_all(); }

void OutgoingMessage::release_all() {
  for (auto& p : parts)
    if (p.release) p.release(const_cast<void*>(p.data), p.owner);
  parts.clear();
}

size_t OutgoingMessage::bytes() const {
  size_t n = 0;
  for (const auto& p : parts) n += p.size;
  return n;
}

void OutgoingMessage::add_owned(std::vector<uint8_t>&& bytes) {
  parts.emplace_back();
  replace_part(parts.size() - 1, std::move(bytes));
}

void OutgoingMessage::replace_part(size_t i, std::vector<uint8_t>&& bytes) {
  OutgoingPart& p = parts[i];
  if (p.release) p.release(const_cast<void*>(p.data), p.owner);
  auto* owner = new std::vector<uint8_t>(std::move(bytes));
  p = {owner->data(), owner->size(), delete_vector, owner};
}

void OutgoingMessage::add_copy(const void* data, size_t size) {
  std::vector<uint8_t> copy(size);
  if (size) std::memcpy(copy.data(), data, size);
  add_owned(std::move(copy));
}

}  // namespace gls::net
