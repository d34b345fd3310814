// The chain, built lazily on the first GLX call that needs it. Nothing here runs at load
// time: LD_PRELOAD reaches every child process (sh, timeout, ...), which must stay
// untouched (platform-facts §1, pitfalls 3 and 4).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "glstream/chain.h"
#include "interposer.h"

namespace gls::interposer {
namespace {

std::once_flag chain_once;
// Owned by the process; destroyed at exit (teardown) so SPUs can flush.
SpuRegistry* registry = nullptr;
Chain* chain = nullptr;

void teardown() {
  // The app's own atexit handlers may run after this one and still call GL or GLX:
  // they get the silent stubs, never a destroyed chain.
  silence_no_context_reports();
  __atomic_store_n(&gls_head, no_context_table(), __ATOMIC_RELEASE);
  delete chain;
  chain = nullptr;
  // The registry stays: SPU libraries remain loaded (their code may still run at exit).
}

void build() {
  registry = new SpuRegistry();
  auto result = build_chain_from_environment(*registry);
  if (!result) {
    std::fprintf(stderr, "glstream: cannot build the chain: %s\n", result.error().message.c_str());
    std::fflush(stderr);
    std::exit(1);
  }
  chain = result.value().release();
  __atomic_store_n(&gls_head, chain->head(), __ATOMIC_RELEASE);
  std::atexit(teardown);
}

}  // namespace

void ensure_chain() { std::call_once(chain_once, build); }

}  // namespace gls::interposer
