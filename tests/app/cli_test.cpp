#include "app/cli/commands.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;

namespace triact::cli {
namespace {

struct Result {
  int status;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  args.insert(args.begin(), "triact");
  std::ostringstream out, err;
  const int status = runCommandLine(args, out, err);
  return {status, out.str(), err.str()};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A small generated sequence, shared by the tests of this file (copied before breaking it).
const std::string& generated() {
  static test::TempDir dir;
  static const std::string path = [] {
    const std::string p = dir.file("seq");
    const Result r = run({"synth", p, "--frames", "6", "--width", "160", "--height", "120", "--focal", "200"});
    EXPECT_EQ(r.status, 0) << r.err;
    return p;
  }();
  return path;
}

// Copies the generated sequence, applies `breakIt` and runs `triact info` on the copy.
Result infoOnBroken(const std::function<void(const std::string&)>& breakIt) {
  static test::TempDir dir;
  static int n = 0;
  const std::string copy = dir.file("broken" + std::to_string(n++));
  fs::copy(generated(), copy, fs::copy_options::recursive);
  breakIt(copy);
  return run({"info", copy});
}

void replaceInFile(const std::string& path, const std::string& pattern, const std::string& replacement) {
  test::writeText(path, std::regex_replace(test::readText(path), std::regex(pattern), replacement,
                                           std::regex_constants::format_first_only));
}

TEST(Cli, HelpAndUsage) {
  const Result help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* cmd : {"info", "synth", "synth-set"}) EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
  const Result synth_help = run({"synth", "--help"});
  EXPECT_EQ(synth_help.status, 0);
  EXPECT_NE(synth_help.out.find("--viewpoint"), std::string::npos);

  for (const auto& args : std::vector<std::vector<std::string>>{{}, {"frobnicate"}, {"info"}, {"synth", "x", "--frames", "many"}}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

TEST(Cli, InfoAcceptsAGeneratedSequence) {
  const Result r = run({"info", generated()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("frames:     6 (0-5, 0 dropped)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cam0-cam1 150.0 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("24 checked, all valid"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Cli, SynthRejectsBadOptions) {
  test::TempDir dir;
  const Result r = run({"synth", dir.file("x"), "--frames", "0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("x")));
}

TEST(Cli, InfoRejectsEachBrokenVariantWithTheRightMessage) {
  struct Case {
    const char* what;
    std::function<void(const std::string&)> breakIt;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"missing rig key", [](const std::string& d) { replaceInFile(d + "/rig.yaml", "image_height", "height"); },
       {"rig.yaml", "cam0.image_height", "missing"}},
      {"non-orthonormal R",
       [](const std::string& d) { replaceInFile(d + "/rig.yaml", "data: \\[ 1\\., 0\\., 0\\.", "data: [ 1.1, 0., 0."); },
       {"rig.yaml", "cam0.R", "not orthonormal"}},
      {"mismatched frames", [](const std::string& d) { fs::remove(d + "/cam2/000003.png"); },
       {"cam2", "lacks frame 000003"}},
      {"corrupt png", [](const std::string& d) { test::writeText(d + "/cam1/000002.png", "not a png"); },
       {"cam1/000002.png", "corrupt"}},
      {"malformed csv row",
       [](const std::string& d) { test::writeText(d + "/frames.csv", "frame,time_ms\n0,0\n1,71,3\n"); },
       {"frames.csv:3:", "expected 2 fields"}},
      {"overlapping labels",
       [](const std::string& d) {
         test::writeText(d + "/labels.csv", "begin_frame,end_frame,action\n0,3,transfer\n3,5,screw1\n");
       },
       {"labels.csv:3:", "overlaps"}},
      {"unknown action",
       [](const std::string& d) { test::writeText(d + "/labels.csv", "begin_frame,end_frame,action\n0,5,hammer\n"); },
       {"labels.csv:2:", "unknown action 'hammer'"}},
      {"wrong image size",
       [](const std::string& d) { fs::copy_file(generated() + "/depth/cam0/000001.png", d + "/cam0/000001.png",
                                                fs::copy_options::overwrite_existing); },
       {"cam0/000001.png", "8-bit"}},
  };
  for (const auto& c : cases) {
    const Result r = infoOnBroken(c.breakIt);
    EXPECT_EQ(r.status, 1) << c.what;
    EXPECT_EQ(lines(r.err), 1) << c.what << ": " << r.err;
    for (const auto& part : c.expected) EXPECT_NE(r.err.find(part), std::string::npos) << c.what << ": " << r.err;
  }
}

}  // namespace
}  // namespace triact::cli
