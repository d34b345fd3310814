// What the generated per-opcode test code (wire_test_cases.inc) needs: a Recorder that
// turns each call into bytes (every scalar, every array byte the size functions name),
// and an Rng that draws arguments. Shared by the round-trip test and the fuzzer.
#pragma once
#include <cstdint>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/wire_format.h"
#include "glstream/wire_model.h"
#include "glstream/wire_sizes.h"

namespace gls::wire::test {

class Recorder {
 public:
  std::vector<std::vector<uint8_t>> calls;
  void begin(uint32_t opcode) {
    current_.clear();
    scalar(opcode);
  }
  template <class T>
  void scalar(T v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    current_.insert(current_.end(), p, p + sizeof v);
  }
  // Reads every byte: under ASan an array shorter than its size function says is caught.
  void array(const void* p, int64_t bytes) {
    if (!p) return current_.push_back('N');
    if (bytes < 0) return current_.push_back('I');
    current_.push_back('A');
    scalar(bytes);
    const auto* b = static_cast<const uint8_t*>(p);
    current_.insert(current_.end(), b, b + bytes);
  }
  // An array of strings as GL reads it (wire_format.h string_length): each string's bytes.
  void strings(const char* const* s, int64_t count, const GLint* lengths) {
    if (!s) return current_.push_back('N');
    for (int64_t i = 0; i < (count < 0 ? 0 : count); ++i)
      array(s[i], static_cast<int64_t>(gls::wire::string_length(s, i, lengths)));
  }
  // Called after every call (the fuzzer pauses the decoder from here); may be null.
  void (*after_call)(void* user) = nullptr;
  void* after_call_user = nullptr;
  // Ends the call; returns a hash of its bytes, from which a query's answer is made.
  uint64_t end() {
    uint64_t h = 1469598103934665603ull;
    for (uint8_t b : current_) h = (h ^ b) * 1099511628211ull;
    calls.push_back(std::move(current_));
    if (after_call) after_call(after_call_user);
    return h;
  }
  // A query's outputs and return values: bytes that depend on the call's inputs.
  void fill(void* p, int64_t bytes, uint64_t seed) {
    auto* b = static_cast<uint8_t*>(p);
    for (int64_t i = 0; i < bytes; ++i) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      b[i] = static_cast<uint8_t>(seed >> 56);
    }
  }
  // A probed query's output (docs §3a): written whole, not at all, or its first half
  // (in units of `unit` bytes; whole-unit outputs, unit 0, are never cut), chosen by the
  // seed, as GL writes all, nothing (a refused query) or a prefix (fewer values).
  void fill_probed(void* p, int64_t bytes, uint64_t seed, uint32_t unit) {
    switch (seed % 4) {
      case 0: return;
      case 1:
        if (unit) return fill(p, bytes / unit / 2 * unit, seed);
        [[fallthrough]];
      default: return fill(p, bytes, seed);
    }
  }
  // A returned string (glGetString), kept for the program's life as GL promises; NULL
  // for some calls, as GL answers a bad enum.
  const GLubyte* answer_string(uint64_t seed) {
    if (seed % 7 == 0) return nullptr;
    strings_.push_back(std::to_string(seed));
    return reinterpret_cast<const GLubyte*>(strings_.back().c_str());
  }
  // Outputs of the direct and the packed call: the first difference is kept.
  std::string mismatch;
  void compare(const char* what, const void* a, const void* b, size_t bytes) {
    if (mismatch.empty() && bytes && std::memcmp(a, b, bytes) != 0) mismatch = std::string(what) + " differs";
  }
  void compare_strings(const char* what, const GLubyte* a, const GLubyte* b) {
    bool same = (!a && !b) || (a && b && std::strcmp(reinterpret_cast<const char*>(a), reinterpret_cast<const char*>(b)) == 0);
    if (mismatch.empty() && !same) mismatch = std::string(what) + " differs";
  }

 private:
  std::vector<uint8_t> current_;
  std::deque<std::string> strings_;
};

inline Recorder& recorder() {
  static Recorder r;
  return r;
}

class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(seed) {}
  uint64_t next() { return gen_(); }
  bool chance(int percent) { return next() % 100 < static_cast<uint64_t>(percent); }
  template <class T>
  T scalar() {
    if constexpr (std::is_floating_point_v<T>) {
      return static_cast<T>(static_cast<int64_t>(next() % 2000001) - 1000000) / T(64);
    } else {
      uint64_t v = next();
      T t;
      std::memcpy(&t, &v, sizeof t);
      return t;
    }
  }
  template <size_t N>
  uint32_t pick(const uint32_t (&keys)[N]) { return keys[next() % N]; }
  // Counts that size arrays: small, sometimes negative (GL reads nothing then).
  int64_t small_count(bool is_signed) {
    if (is_signed && chance(10)) return -static_cast<int64_t>(next() % 3 + 1);
    return static_cast<int64_t>(next() % 6);
  }
  std::vector<uint64_t> bytes(int64_t n) {
    std::vector<uint64_t> v(static_cast<size_t>((n + 7) / 8) + 1);
    for (auto& w : v) w = next();
    return v;
  }
  std::vector<char> c_string() {
    size_t n = next() % 12;
    std::vector<char> s(n + 1, 0);
    for (size_t i = 0; i < n; ++i) s[i] = static_cast<char>('a' + next() % 26);
    return s;
  }
  // `count` random strings (glShaderSource), and lengths for them: -1 (NUL-terminated),
  // the exact length or a shorter prefix.
  struct Strings {
    std::vector<std::vector<char>> texts;
    std::vector<const char*> pointers;
    std::vector<GLint> lengths(Rng& rng) const {
      std::vector<GLint> l;
      for (const auto& t : texts) {
        GLint n = static_cast<GLint>(t.size() - 1);
        l.push_back(rng.chance(30) ? -1 : static_cast<GLint>(rng.next() % (n + 1)));
      }
      return l;
    }
  };
  Strings strings(int64_t count) {
    Strings s;
    for (int64_t i = 0; i < (count < 0 ? 0 : count); ++i) s.texts.push_back(c_string());
    for (auto& t : s.texts) s.pointers.push_back(t.data());
    s.pointers.push_back(nullptr);  // data() of an empty list is still a valid array
    return s;
  }
  std::vector<GLint> attrib_list() {
    std::vector<GLint> a;
    size_t pairs = next() % 5;
    for (size_t i = 0; i < pairs; ++i) {
      a.push_back(static_cast<GLint>(next() % 1000 + 1));
      a.push_back(static_cast<GLint>(next()));
    }
    a.push_back(0);
    return a;
  }

 private:
  std::mt19937_64 gen_;
};

// Generated (wire_test_cases.inc, compiled once in wire_test_cases.cpp): a recording entry
// for every packable command, and a call of command `fn` with random arguments into a and
// b alike (false when the command has no generated case).
void fill_recorder(GlsDispatch* d);
bool random_call(int fn, Rng& rng, const GlsDispatch& a, const GlsDispatch& b);

}  // namespace gls::wire::test
