#include "episervo/app/interrupt.h"

#include <signal.h>

#include <atomic>

namespace episervo {
namespace app {

namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void onInterrupt(int) { g_interrupted.store(true, std::memory_order_relaxed); }

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: system calls under way (writes, waitpid) go on; SA_RESETHAND: a
  // second signal takes the default action and ends the process at once (its
  // temporary folder is then left).
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interruptRequested() { return g_interrupted.load(std::memory_order_relaxed); }

void throwIfInterrupted() {
  if (interruptRequested()) throw Interrupted{};
}

}  // namespace app
}  // namespace episervo
