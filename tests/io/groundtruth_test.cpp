#include "core/io/groundtruth.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;
const std::string kHeader =
    "frame,fingertip_x,fingertip_y,fingertip_z,wrist_x,wrist_y,wrist_z,forearm_x,forearm_y,forearm_z\n";

TEST(GroundTruth, EmptyFieldsMeanUnknownPoints) {
  TempDir dir;
  test::writeText(dir.file("gt.csv"), kHeader + "3,1,2,3,4,5,6,7,8,9\n5,,,,4.5,5,6,,,\n");
  const GroundTruth gt = readGroundTruth(dir.file("gt.csv"));
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_EQ(gt.at(3).forearm, Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(gt.at(5).fingertip.allFinite());
  EXPECT_TRUE(gt.at(5).hasWrist());
  EXPECT_EQ(gt.at(5).wrist.x(), 4.5);
}

TEST(GroundTruth, RoundTrip) {
  TempDir dir;
  GroundTruth gt;
  gt[0].wrist = Eigen::Vector3d(1.25, -2.5, 2600.125);
  gt[7].fingertip = Eigen::Vector3d(0, 0, 1);
  writeGroundTruth(dir.file("gt.csv"), gt);
  const GroundTruth back = readGroundTruth(dir.file("gt.csv"));
  EXPECT_EQ(back.at(0).wrist, gt[0].wrist);
  EXPECT_FALSE(back.at(0).fingertip.allFinite());
  EXPECT_FALSE(back.at(7).hasWrist());
}

TEST(GroundTruth, MalformedRows) {
  TempDir dir;
  test::writeText(dir.file("gt.csv"), kHeader + "3,1,2,x,4,5,6,7,8,9\n");
  EXPECT_ERROR_WITH(readGroundTruth(dir.file("gt.csv")), "gt.csv:2:", "fingertip_z 'x' is not a number");
  test::writeText(dir.file("gt.csv"), kHeader + "3,1,2,3,4,5,6,7,8,9\n3,1,2,3,4,5,6,7,8,9\n");
  EXPECT_ERROR_WITH(readGroundTruth(dir.file("gt.csv")), "gt.csv:3:", "second row");
  test::writeText(dir.file("gt.csv"), "frame,x\n");
  EXPECT_ERROR_WITH(readGroundTruth(dir.file("gt.csv")), "gt.csv:1:", "expected the header");
}

}  // namespace
}  // namespace triact
