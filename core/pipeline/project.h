#pragma once
// A project: the labelled sequences a recognition model is trained from and the model's
// folder, in a small JSON file that the workbench opens and saves (File menu):
//   { "format": "triact-project", "version": 1,
//     "sequences": ["seq/train_01", "/data/rec_07"], "model": "model" }
// Relative paths are relative to the project file's folder, so a project can be moved with
// its data; they are written back relative where they lie below that folder.

#include <string>
#include <vector>

namespace triact {

inline constexpr int kProjectVersion = 1;

struct Project {
  std::vector<std::string> sequences;  // absolute, or relative to the current directory
  std::string model;                   // the model folder
};

// Throws triact::Error naming the file and the key for a file that is not a project, of
// another version, or without sequences and model.
Project readProject(const std::string& path);
// Atomic write; paths below the file's folder are written relative to it.
void writeProject(const std::string& path, const Project& project);

}  // namespace triact
