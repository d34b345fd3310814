// The generated per-command test code, compiled once for every program that uses it (the
// wire tests, the seed maker, the fuzzer): ~2 MB of C++, built at -O1 (see CMakeLists.txt).
#include "wire_test_support.h"

namespace gls::wire::test {
#include "wire_test_cases.inc"
}  // namespace gls::wire::test
