// Ctrl-C (SIGINT) or a kill (SIGTERM) during a run: the first asks the run to stop where it is
// and keep what it has recorded, as after a crash, rather than die with its files cut mid-line;
// a second ends the process at once (the handler resets itself after one signal).
#pragma once

namespace nodlab::cli {

// While it lives, SIGINT and SIGTERM are caught. The flag behind it is process-wide, because a
// signal handler can reach nothing else, so only one watch may live at a time.
class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();  // the previous handlers back
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  // The signal caught, or 0.
  int received() const;
};

// "SIGINT", "SIGTERM", or "a signal".
const char* SignalName(int signal);

}  // namespace nodlab::cli
