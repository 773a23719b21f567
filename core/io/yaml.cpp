#include "core/io/yaml.h"

#include "core/util/error.h"

namespace triact {

cv::FileStorage openYaml(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML))
      throw fileError(path, "cannot be opened as an OpenCV YAML file");
  } catch (const cv::Exception& e) {
    throw fileError(path, "is not valid OpenCV YAML: " + std::string(e.err));
  }
  return fs;
}

}  // namespace triact
