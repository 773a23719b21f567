#include "core/io/json_file.h"

#include <fstream>

#include "core/util/error.h"

namespace triact {

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, "cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw fileError(path, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace triact
