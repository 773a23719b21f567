#pragma once
// Reading a JSON file (model.json, references.json, project files) with the file named in
// the error.

#include <nlohmann/json.hpp>
#include <string>

namespace triact {

// Throws triact::Error naming `path` when it cannot be read or is not valid JSON.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace triact
