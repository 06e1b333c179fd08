#pragma once
#include <stdexcept>
#include <string>

namespace aero::config {

/// A user-facing configuration error. The message names the file, line, key and value, and says
/// what to do; node mains print it as one line and exit non-zero.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aero::config
