#include "core/pipeline/project.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/csv.h"
#include "core/io/json_file.h"
#include "core/util/error.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

constexpr const char* kFormat = "triact-project";

std::string resolved(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base / path).lexically_normal().string();
}

std::string relativeTo(const fs::path& base, const std::string& p) {
  const fs::path abs = fs::absolute(p).lexically_normal();
  const fs::path rel = abs.lexically_relative(base);
  // Below the project's folder: relative; elsewhere: as it is, absolute.
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return abs.generic_string();
}

}  // namespace

Project readProject(const std::string& path) {
  const nlohmann::json j = readJsonFile(path);
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw keyError(path, "format", std::string("expected \"") + kFormat + "\"; this is not a Triact project");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != kProjectVersion)
    throw keyError(path, "version", "expected " + std::to_string(kProjectVersion) + " (this Triact reads version " +
                                        std::to_string(kProjectVersion) + ")");
  const fs::path base = fs::absolute(path).parent_path();
  Project p;
  if (!j.contains("sequences") || !j["sequences"].is_array())
    throw keyError(path, "sequences", "expected an array of sequence folders");
  for (const auto& s : j["sequences"]) {
    if (!s.is_string() || s.get<std::string>().empty())
      throw keyError(path, "sequences", "expected folder names as strings");
    p.sequences.push_back(resolved(base, s.get<std::string>()));
  }
  if (!j.contains("model") || !j["model"].is_string() || j["model"].get<std::string>().empty())
    throw keyError(path, "model", "expected the model folder as a string");
  p.model = resolved(base, j["model"].get<std::string>());
  return p;
}

void writeProject(const std::string& path, const Project& project) {
  const fs::path base = fs::absolute(path).parent_path().lexically_normal();
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kProjectVersion;
  j["sequences"] = nlohmann::json::array();
  for (const auto& s : project.sequences) j["sequences"].push_back(relativeTo(base, s));
  j["model"] = relativeTo(base, project.model);
  writeFileAtomic(path, j.dump(2) + "\n");
}

}  // namespace triact
