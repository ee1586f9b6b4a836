#include "tools/nudge/interrupt.h"

#include <cstdlib>

#include "core/util/demand.h"

namespace nudge::cli {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free,
              "the interrupt flag must be lock-free to be set from a signal handler");

std::atomic<bool> g_interrupted{false};
volatile std::sig_atomic_t g_signal = 0;
std::atomic<bool> g_installed{false};

extern "C" void OnInterrupt(int signal_number) {
  if (g_interrupted.load()) {
    // Second signal: die as the default action would.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_signal = signal_number;
  g_interrupted.store(true);
}

}  // namespace

InterruptHandlers::InterruptHandlers() {
  NUDGE_DEMAND(!g_installed.exchange(true), "InterruptHandlers installed twice (one per process)");
  g_interrupted.store(false);
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = &OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptHandlers::~InterruptHandlers() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_installed.store(false);
}

const std::atomic<bool>& InterruptHandlers::Flag() const { return g_interrupted; }

int InterruptHandlers::Signal() const { return static_cast<int>(g_signal); }

}  // namespace nudge::cli
