#pragma once
// Opening the OpenCV FileStorage YAML files of the format (rig.yaml, task.yaml).

#include <opencv2/core.hpp>
#include <string>

namespace triact {

// Opens `path` for reading; throws triact::Error naming the file when it cannot be read
// or is not valid OpenCV YAML.
cv::FileStorage openYaml(const std::string& path);

}  // namespace triact
