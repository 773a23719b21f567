#include "core/util/error.h"

namespace triact {

Error fileError(const std::string& file, const std::string& message) {
  return Error(file + ": " + message);
}

Error lineError(const std::string& file, int line, const std::string& message) {
  return Error(file + ":" + std::to_string(line) + ": " + message);
}

Error keyError(const std::string& file, const std::string& key, const std::string& message) {
  return Error(file + ": key '" + key + "': " + message);
}

}  // namespace triact
