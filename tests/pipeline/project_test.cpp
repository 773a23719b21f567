#include "core/pipeline/project.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

TEST(Project, PathsAreRelativeToTheFileAndComeBackTheSame) {
  test::TempDir dir;
  const std::string base = fs::path(dir.path()).lexically_normal().string();
  Project p;
  p.sequences = {base + "/seq/a", "/elsewhere/b"};
  p.model = base + "/model";
  writeProject(dir.file("p.json"), p);
  const std::string text = test::readText(dir.file("p.json"));
  EXPECT_NE(text.find("\"seq/a\""), std::string::npos);
  EXPECT_NE(text.find("\"/elsewhere/b\""), std::string::npos);
  EXPECT_NE(text.find("\"triact-project\""), std::string::npos);
  const Project back = readProject(dir.file("p.json"));
  EXPECT_EQ(back.sequences, p.sequences);
  EXPECT_EQ(back.model, p.model);
}

TEST(Project, MalformedFilesAreRejectedWithTheKey) {
  test::TempDir dir;
  auto read = [&](const std::string& text) {
    test::writeText(dir.file("p.json"), text);
    return readProject(dir.file("p.json"));
  };
  EXPECT_ERROR_WITH(read("{"), "p.json", "not valid JSON");
  EXPECT_ERROR_WITH(read(R"({"format": "other"})"), "p.json", "format", "not a Triact project");
  EXPECT_ERROR_WITH(read(R"({"format": "triact-project", "version": 2, "sequences": [], "model": "m"})"), "version",
                    "expected 1");
  EXPECT_ERROR_WITH(read(R"({"format": "triact-project", "version": 1, "sequences": [3], "model": "m"})"),
                    "sequences", "strings");
  EXPECT_ERROR_WITH(read(R"({"format": "triact-project", "version": 1, "sequences": []})"), "model");
  EXPECT_ERROR_WITH(readProject(dir.file("none.json")), "none.json", "cannot be read");
}

}  // namespace
}  // namespace triact
