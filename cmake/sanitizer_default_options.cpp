// Linked into every executable of the sanitizer build (cmake/NudgeSanitizers.cmake), so
// the setting holds however the executable is started: by tools/sanitize, by ctest run by
// hand, or by a test that spawns `nudge`. ASAN_OPTIONS still overrides it.
//
// intercept_tls_get_addr=0: the sanitizer runtime of clang 14 (Debian 12) takes a dynamic
// TLS block whose address is 16 bytes past a page boundary for a pre-2.25 glibc block with
// a header, and reads the 16 bytes before it as that block's start and size. With glibc
// 2.36 those bytes are ASan's own chunk header, so LeakSanitizer's stop-the-world tracer
// then scans a made-up range at exit and dies ("Tracer caught signal 11 ... LeakSanitizer
// has encountered a fatal error"), failing a process that did nothing wrong. Whether a
// block lands there depends on the heap's layout, so it looked like a flake (CI failed on
// it once, in a `nudge plan` child process). Turned off, LeakSanitizer still finds what
// dynamic TLS points to: glibc allocates those blocks with malloc, and they are reachable
// from the thread's DTV. tests/cmake/dynamic_tls_probe.cpp reproduces both.
extern "C" __attribute__((visibility("default"))) const char* __asan_default_options() {
  return "intercept_tls_get_addr=0";
}
