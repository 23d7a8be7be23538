// One rule of a configuration struct, checked where the struct is taken up: a value that breaks
// it throws std::invalid_argument naming the struct, the field and the rule, e.g.
// "AccelBiasConfig.innovation_sigma_m must be > 0".
#pragma once

#include <stdexcept>
#include <string>

namespace nodlab::slam {

inline void RequireField(bool ok, const char* config, const std::string& field,
                         const std::string& rule) {
  if (!ok) throw std::invalid_argument(std::string(config) + "." + field + " must be " + rule);
}

}  // namespace nodlab::slam
