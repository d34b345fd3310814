// LeakSanitizer suppressions for the network unit tests (sanitizer builds only).
//
// libzmq 4.3.4 (Debian 12) leaks a small allocation when a CURVE handshake is refused by
// the ZAP handler and the session is torn down before the refusal reaches the peer
// (a known class of libzmq leaks: zeromq/libzmq#954, #3262). It shows up in
// Curve.OnlyAcceptedKeysGetIn on some runs only, as one frame in libzmq.so (built without
// frame pointers, so the stack stops there). Only allocations whose stack is inside
// libzmq are suppressed; leaks of our own objects keep failing the test.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libzmq.so\n";
}
