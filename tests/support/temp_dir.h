#pragma once
// A fresh temporary folder for a test, removed when the test ends.

#include <string>

namespace triact::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Writes `content` to `path`, creating parent folders.
void writeText(const std::string& path, const std::string& content);
std::string readText(const std::string& path);

}  // namespace triact::test
