#include "core/io/rig_io.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <regex>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tiny_sequence.h"

namespace triact {
namespace {

using test::TempDir;

// The rig of tinyRig() as text, to be edited by each test.
std::string rigText(const TempDir& dir) {
  writeRig(dir.file("rig.yaml"), test::tinyRig());
  return test::readText(dir.file("rig.yaml"));
}

// Replaces the first match of `pattern` in the rig text and reads the result.
Rig readEdited(const TempDir& dir, const std::string& pattern, const std::string& replacement) {
  const std::string text = std::regex_replace(rigText(dir), std::regex(pattern), replacement,
                                              std::regex_constants::format_first_only);
  test::writeText(dir.file("edited.yaml"), text);
  return readRig(dir.file("edited.yaml"));
}

TEST(RigIo, RoundTrip) {
  TempDir dir;
  Rig rig = test::tinyRig();
  rig.frame_interval_ms = 66.5;
  rig.cameras[2].dist << -0.1, 0.02, 0.001, -0.002, 0.003;
  rig.cameras[1].R = Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  writeRig(dir.file("rig.yaml"), rig);
  const Rig back = readRig(dir.file("rig.yaml"));
  EXPECT_EQ(back.frame_interval_ms, 66.5);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(back.cam(c).width, rig.cam(c).width);
    EXPECT_TRUE(back.cam(c).K.isApprox(rig.cam(c).K));
    EXPECT_TRUE(back.cam(c).R.isApprox(rig.cam(c).R, 1e-15));
    EXPECT_TRUE(back.cam(c).t.isApprox(rig.cam(c).t));
    EXPECT_EQ(back.cam(c).dist, rig.cam(c).dist);
  }
}

TEST(RigIo, ReadsTheExampleOfTheFormat) {
  TempDir dir;
  std::string cam = R"(
   image_width: 640
   image_height: 480
   K: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]
   dist: !!opencv-matrix
      rows: 1
      cols: 5
      dt: d
      data: [ 0., 0., 0., 0., 0. ]
   R: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
   t: !!opencv-matrix
      rows: 3
      cols: 1
      dt: d
      data: [ TX, TY, 0. ]
)";
  auto camWith = [&](const std::string& tx, const std::string& ty) {
    return std::regex_replace(std::regex_replace(cam, std::regex("TX"), tx), std::regex("TY"), ty);
  };
  test::writeText(dir.file("rig.yaml"), "%YAML:1.0\n---\nframe_interval_ms: 71\ncam0:" + camWith("0.", "0.") +
                                            "cam1:" + camWith("-150.", "0.") + "cam2:" + camWith("0.", "-150."));
  const Rig rig = readRig(dir.file("rig.yaml"));
  EXPECT_EQ(rig.frame_interval_ms, 71.0);
  EXPECT_NEAR(rig.baseline(0, 1), 150.0, 1e-12);
  EXPECT_NEAR(rig.cam(2).center().y(), 150.0, 1e-12);  // below cam0 (y down)
}

TEST(RigIo, MissingKeysAreNamed) {
  TempDir dir;
  EXPECT_ERROR_WITH(readEdited(dir, "frame_interval_ms: [^\\n]*\\n", ""), "edited.yaml", "frame_interval_ms",
                    "is missing");
  EXPECT_ERROR_WITH(readEdited(dir, "cam2:", "camX:"), "key 'cam2'", "is missing");
  EXPECT_ERROR_WITH(readEdited(dir, "image_height", "height"), "key 'cam0.image_height'", "is missing");
  EXPECT_ERROR_WITH(readEdited(dir, "   dist:", "   distortion:"), "key 'cam0.dist'", "is missing");
  EXPECT_ERROR_WITH(readEdited(dir, "   t:", "   T:"), "key 'cam0.t'", "is missing");
}

TEST(RigIo, NonOrthonormalRotationIsRejected) {
  TempDir dir;
  EXPECT_ERROR_WITH(readEdited(dir, "data: \\[ 1\\., 0\\., 0\\., 0\\., 1\\.", "data: [ 1.01, 0., 0., 0., 1."),
                    "key 'cam0.R'", "not orthonormal");
  EXPECT_ERROR_WITH(readEdited(dir, "data: \\[ 1\\., 0\\., 0\\., 0\\., 1\\., 0\\., 0\\., 0\\., 1\\. \\]",
                               "data: [ 1., 0., 0., 0., 1., 0., 0., 0., -1. ]"),
                    "key 'cam0.R'", "reflection");
}

TEST(RigIo, BadIntrinsicsAndSizes) {
  TempDir dir;
  EXPECT_ERROR_WITH(readEdited(dir, "data: \\[ 80\\.", "data: [ -80."), "cam0.K", "focal lengths");
  EXPECT_ERROR_WITH(readEdited(dir, "image_width: 64", "image_width: 0"), "cam0.image_width", "positive integer");
  EXPECT_ERROR_WITH(readEdited(dir, "cols: 5\\n( *)dt: d\\n( *)data: \\[ 0\\., 0\\., 0\\., 0\\., 0\\. \\]",
                               "cols: 4\n$1dt: d\n$2data: [ 0., 0., 0., 0. ]"),
                    "cam0.dist", "1x5", "found 1x4");
}

TEST(RigIo, UpIsOptionalReadNormalisedAndWritten) {
  TempDir dir;
  rigText(dir);
  EXPECT_FALSE(readRig(dir.file("rig.yaml")).up);
  const std::string up = "up: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ 0., -2., 0.5 ]\n";
  const Rig rig = readEdited(dir, "frame_interval_ms:", up + "frame_interval_ms:");
  ASSERT_TRUE(rig.up);
  EXPECT_TRUE(rig.up->isApprox(Eigen::Vector3d(0.0, -2.0, 0.5).normalized(), 1e-12));
  writeRig(dir.file("again.yaml"), rig);
  const Rig back = readRig(dir.file("again.yaml"));
  ASSERT_TRUE(back.up);
  EXPECT_TRUE(back.up->isApprox(*rig.up, 1e-12));
  // A row vector is accepted as well.
  EXPECT_TRUE(readEdited(dir, "frame_interval_ms:",
                         "up: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: d\n   data: [ 0., 0., 1. ]\n"
                         "frame_interval_ms:").up);
}

TEST(RigIo, BadUpIsRejectedNamingTheFile) {
  TempDir dir;
  auto withUp = [&](const std::string& data) {
    return readEdited(dir, "frame_interval_ms:",
                      "up: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: " + data +
                          "\nframe_interval_ms:");
  };
  EXPECT_ERROR_WITH(withUp("[ 0., 0., 0. ]"), "edited.yaml", "key 'up'", "non-zero");
  EXPECT_ERROR_WITH(withUp("[ .nan, 0., 1. ]"), "edited.yaml", "key 'up'", "not finite");
  EXPECT_ERROR_WITH(withUp("[ .inf, 0., 1. ]"), "edited.yaml", "key 'up'", "not finite");
  EXPECT_ERROR_WITH(withUp("[ 0., 1. ]"), "edited.yaml", "key 'up'", "expected 3 values", "found 2");
  EXPECT_ERROR_WITH(readEdited(dir, "frame_interval_ms:", "up: [ 0., 1., 0. ]\nframe_interval_ms:"), "edited.yaml",
                    "key 'up'", "opencv-matrix");
}

TEST(RigIo, PartnerAtCam0sCentreIsRejected) {
  TempDir dir;
  Rig rig = test::tinyRig();
  rig.cameras[2].t = rig.cameras[2].R * -rig.cam(0).center();
  EXPECT_ERROR_WITH(writeRig(dir.file("rig.yaml"), rig), "rig.yaml", "cam2.t", "no baseline");
}

TEST(RigIo, MalformedYamlAndMissingFile) {
  TempDir dir;
  test::writeText(dir.file("bad.yaml"), "%YAML:1.0\n---\ncam0: [ {\n");
  EXPECT_ERROR_WITH(readRig(dir.file("bad.yaml")), "bad.yaml", "YAML");
  EXPECT_ERROR_WITH(readRig(dir.file("nothing.yaml")), "nothing.yaml", "missing");
}

}  // namespace
}  // namespace triact
