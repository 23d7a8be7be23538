// The error the simulator throws for bad user input (a missing world, a malformed model, an
// impossible mission): its message is one line a user can act on, naming the file or key.
#pragma once

#include <stdexcept>

namespace nodlab::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nodlab::sim
