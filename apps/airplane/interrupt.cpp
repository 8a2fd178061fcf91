#include "interrupt.hpp"

#include <cstring>
#include <stdexcept>

namespace airplane::cli {
namespace {

// A signal handler can reach nothing but static storage: these two are the program's only
// globals, and only this file touches them. Lock-free atomics are safe to store from a handler.
std::atomic<bool> requested{false};
std::atomic<int> received{0};
std::atomic<bool> installed{false};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int sig) {
  if (requested.load()) {
    // The second request: end at once, as the signal would without the guard.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  // The signal first, so that whoever sees the flag also sees which signal set it.
  received.store(sig);
  requested.store(true);
}

void install(int sig, struct sigaction& old) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // blocking reads and writes go on after the handler
  sigaction(sig, &sa, &old);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  if (installed.exchange(true)) throw std::logic_error("only one InterruptGuard at a time");
  requested.store(false);
  received.store(0);
  install(SIGINT, old_int_);
  install(SIGTERM, old_term_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  installed.store(false);
}

const std::atomic<bool>& InterruptGuard::flag() const { return requested; }

int InterruptGuard::signal_number() const { return received.load(); }

const char* InterruptGuard::signal_name() const {
  switch (received.load()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "";
  }
}

int interrupt_exit_status(int signal_number) { return 128 + signal_number; }

}  // namespace airplane::cli
