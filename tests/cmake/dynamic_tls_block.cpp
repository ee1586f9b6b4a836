// A shared library with a thread-local block, for dynamic_tls_probe.cpp. dlopen'ed, so each
// thread's copy is dynamic TLS, allocated by glibc with malloc on the thread's first access.
#include <cstdlib>

namespace {
// 48 bytes: with ASan's 16-byte chunk header a 64-byte chunk, so every 64th such block
// starts 16 bytes past a page boundary (the address the runtime misreads).
thread_local void* block[6];
}  // namespace

// Stores a fresh heap allocation only in this thread's block and returns the block.
extern "C" __attribute__((visibility("default"))) void* TouchDynamicTls() {
  block[0] = std::malloc(100);
  return block;
}
