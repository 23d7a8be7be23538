#include "cli/interrupt_watch.h"

#include <csignal>

namespace nodlab::cli {
namespace {

volatile std::sig_atomic_t caught_signal = 0;
struct sigaction previous_int, previous_term;

void OnSignal(int signal) { caught_signal = signal; }

}  // namespace

InterruptWatch::InterruptWatch() {
  caught_signal = 0;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptWatch::~InterruptWatch() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int InterruptWatch::received() const { return caught_signal; }

const char* SignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace nodlab::cli
