// Checks that LeakSanitizer's exit check survives dynamic TLS blocks at any address and
// still sees what they point to (cmake/sanitizer_default_options.cpp says what fails).
// Starts threads that each touch a dlopen'ed library's thread-local block and keep a heap
// allocation only there, then returns while they wait: the leak check at exit must suspend
// them and scan their blocks. A crash of the tracer or a reported leak fails the test
// (nonzero exit); so does a run in which no block landed on the misread address.
#include <dlfcn.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>

namespace {
constexpr int kThreads = 300;
constexpr std::uintptr_t kPage = 4096;
constexpr std::uintptr_t kMisreadOffset = 16;  // sizeof the pre-2.25 glibc header

using Touch = void* (*)();
Touch touch = nullptr;
std::atomic<int> started{0};
std::atomic<int> misread{0};

void* Run(void*) {
  const auto address = reinterpret_cast<std::uintptr_t>(touch());
  if (address % kPage == kMisreadOffset) ++misread;
  ++started;
  for (;;) pause();  // still alive when the leak check runs
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s LIBRARY\n", argv[0]);
    return 2;
  }
  void* library = dlopen(argv[1], RTLD_NOW);
  if (library == nullptr) {
    std::fprintf(stderr, "dlopen: %s\n", dlerror());
    return 2;
  }
  touch = reinterpret_cast<Touch>(dlsym(library, "TouchDynamicTls"));
  if (touch == nullptr) {
    std::fprintf(stderr, "dlsym: %s\n", dlerror());
    return 2;
  }
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, 256 * 1024);
  for (int i = 0; i < kThreads; ++i) {
    pthread_t thread;
    if (pthread_create(&thread, &attributes, Run, nullptr) != 0) {
      std::perror("pthread_create");
      return 2;
    }
    while (started.load() <= i) usleep(100);  // one block at a time: a predictable layout
  }
  std::printf("%d of %d dynamic TLS blocks at %lu past a page boundary\n", misread.load(),
              kThreads, static_cast<unsigned long>(kMisreadOffset));
  return misread.load() > 0 ? 0 : 3;
}
