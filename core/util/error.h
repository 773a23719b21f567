#pragma once
// The one exception type of the core. Its message names the file, the line or key
// of bad input, and what was expected; the command line prints it as one line.

#include <stdexcept>
#include <string>

namespace triact {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "FILE: message" / "FILE:LINE: message" / "FILE: key 'KEY': message".
Error fileError(const std::string& file, const std::string& message);
Error lineError(const std::string& file, int line, const std::string& message);
Error keyError(const std::string& file, const std::string& key, const std::string& message);

}  // namespace triact
