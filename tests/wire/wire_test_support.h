// What the generated per-opcode test code (wire_test_cases.inc) needs: a Recorder that
// turns each call into bytes (every scalar, every array byte the size functions name),
// and an Rng that draws arguments. Shared by the round-trip test and the fuzzer.
#pragma once
#include <cstdint>
#include <cstring>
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
  void end() { calls.push_back(std::move(current_)); }

 private:
  std::vector<uint8_t> current_;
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

#include "wire_test_cases.inc"

}  // namespace gls::wire::test
