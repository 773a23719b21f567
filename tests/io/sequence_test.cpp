#include "core/io/sequence.h"
#include "core/io/sequence_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tiny_sequence.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

using test::TempDir;

TEST(Sequence, OpensAValidSequence) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {3, 4, 5, 7, 8});  // frame 6 dropped
  const auto seq = Sequence::open(dir.path());
  EXPECT_EQ(seq->frames(), (std::vector<int>{3, 4, 5, 7, 8}));
  EXPECT_EQ(seq->indexOf(7), 3);
  EXPECT_EQ(seq->indexOf(6), -1);
  EXPECT_DOUBLE_EQ(seq->timeMs(7), 7 * 71.0);
  EXPECT_TRUE(seq->hasTask());
  EXPECT_TRUE(seq->hasGroundTruth());
  EXPECT_EQ(seq->groundTruth().at(4).wrist, Eigen::Vector3d(12.5, 90.25, 2510.0));
  ASSERT_EQ(seq->labels().size(), 2u);
  EXPECT_TRUE(seq->hasDepth(5));
  EXPECT_TRUE(seq->warnings().empty());
  const cv::Mat im = seq->image(1, 7);
  EXPECT_EQ(im.type(), CV_8UC1);
  EXPECT_EQ(im.cols, 64);
  const cv::Mat again = seq->image(1, 7);
  EXPECT_EQ(im.data, again.data);  // served from the cache
  const cv::Mat d = seq->depth(3);
  ASSERT_EQ(d.type(), CV_16UC1);
  EXPECT_EQ(d.at<uint16_t>(10, 10), 2500);
  EXPECT_TRUE(seq->checkImages().empty());
  // Its name is the folder's, with or without a trailing '/'.
  const std::string folder = std::filesystem::path(dir.path()).filename().string();
  EXPECT_FALSE(folder.empty());
  EXPECT_EQ(seq->name(), folder);
  EXPECT_EQ(Sequence::open(dir.path() + "/")->name(), folder);
}

TEST(Sequence, DefaultTimesAndTaskWhenFilesAreAbsent) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2});
  fs::remove(dir.file("frames.csv"));
  fs::remove(dir.file("task.yaml"));
  const auto seq = Sequence::open(dir.path());
  EXPECT_DOUBLE_EQ(seq->timeMs(2), 142.0);
  EXPECT_FALSE(seq->hasTask());
  EXPECT_EQ(seq->task().cycle.size(), 4u);
  ASSERT_EQ(seq->warnings().size(), 1u);
  EXPECT_NE(seq->warnings()[0].find("default task"), std::string::npos);
}

TEST(Sequence, MismatchedFrameSetsNameTheFolderAndFrame) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2});
  fs::remove(dir.file("cam2/000001.png"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "cam2", "lacks frame 000001");
  test::writeTinySequence(dir.path(), {0, 1, 2});
  fs::copy_file(dir.file("cam1/000002.png"), dir.file("cam1/000009.png"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "cam1", "has frame 000009 that cam0 lacks");
}

TEST(Sequence, BadlyNamedImageIsRejected) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1});
  fs::copy_file(dir.file("cam0/000001.png"), dir.file("cam0/frame2.png"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "frame2.png", "6-digit frame number");
}

TEST(Sequence, MissingRigOrFolder) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1});
  fs::remove_all(dir.file("cam1"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "cam1", "is missing");
  fs::remove(dir.file("rig.yaml"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "rig.yaml", "missing");
  EXPECT_ERROR_WITH(Sequence::open(dir.file("nope")), "nope", "no such directory");
}

TEST(Sequence, CorruptAndWrongSizedImagesFailOnReadNotOnOpen) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2});
  test::writeText(dir.file("cam1/000001.png"), "\x89PNG\r\n\x1a\n garbage");
  cv::imwrite(dir.file("cam2/000002.png"), cv::Mat(10, 10, CV_8UC1, cv::Scalar(3)));
  cv::imwrite(dir.file("cam0/000000.png"), cv::Mat(48, 64, CV_16UC1, cv::Scalar(3)));
  const auto seq = Sequence::open(dir.path());  // lazy: images are not read yet
  EXPECT_ERROR_WITH(seq->image(1, 1), "cam1/000001.png", "corrupt");
  EXPECT_ERROR_WITH(seq->image(2, 2), "cam2/000002.png", "is 10x10", "64x48");
  EXPECT_ERROR_WITH(seq->image(0, 0), "cam0/000000.png", "8-bit");
  const auto problems = seq->checkImages();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("cam0/000000.png"), std::string::npos);
}

TEST(Sequence, ColourImagesAreConvertedToGrey) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0});
  cv::imwrite(dir.file("cam0/000000.png"), cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 255)));
  const auto seq = Sequence::open(dir.path());
  const cv::Mat grey = seq->image(0, 0);
  EXPECT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.at<uint8_t>(0, 0), 76);  // 0.299 * 255
}

TEST(Sequence, FramesCsvRules) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2});
  test::writeText(dir.file("frames.csv"), "frame,time_ms\n0,0\n1,70\n2,70\n");
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "frames.csv:4:", "not after");
  test::writeText(dir.file("frames.csv"), "frame,time_ms\n0,0\n2,140\n");
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "frames.csv", "no row for frame 000001");
  test::writeText(dir.file("frames.csv"), "frame,time_ms\n0,0\n1,7x\n2,140\n");
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "frames.csv:3:", "time_ms '7x'");
  test::writeText(dir.file("frames.csv"), "frame,time_ms\n0,0\n1,66.6\n2,140\n");
  EXPECT_DOUBLE_EQ(Sequence::open(dir.path())->timeMs(1), 66.6);
}

TEST(Sequence, LabelsAreCheckedAgainstTheTask) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2});
  test::writeText(dir.file("labels.csv"), "begin_frame,end_frame,action\n0,1,screw1\n1,2,clean\n");
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "labels.csv:3:", "overlaps");
  test::writeText(dir.file("labels.csv"), "begin_frame,end_frame,action\n0,1,drill\n");
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "labels.csv:2:", "unknown action 'drill'");
}

TEST(Sequence, DepthOfAFrameWithoutImagesIsAnError) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1});
  fs::copy_file(dir.file("depth/cam0/000001.png"), dir.file("depth/cam0/000005.png"));
  EXPECT_ERROR_WITH(Sequence::open(dir.path()), "depth/cam0", "000005");
}

TEST(Sequence, ImagesAreEvictedFromTheCache) {
  // Seen through the files: a cached image does not see a change on disk, an evicted one does.
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 2, 3});
  SequenceOpenOptions o;
  o.cache_images = 2;
  const auto seq = Sequence::open(dir.path(), o);
  const cv::Mat first = seq->image(0, 0).clone();
  cv::imwrite(dir.file("cam0/000000.png"), cv::Mat(48, 64, CV_8UC1, cv::Scalar(77)));
  EXPECT_EQ(cv::norm(seq->image(0, 0), first, cv::NORM_INF), 0.0);  // still cached
  seq->image(0, 1);
  seq->image(0, 2);  // two newer images push frame 0 out
  EXPECT_EQ(seq->image(0, 0).at<uint8_t>(5, 5), 77);
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(Sequence, CamerasMayHaveTheirOwnImageSizes) {
  TempDir dir;
  Rig rig = test::tinyRig();
  rig.cameras[2].width = 32;
  rig.cameras[2].height = 24;
  SequenceWriter writer(dir.path(), rig);
  cv::Mat big(48, 64, CV_8UC1, cv::Scalar(10)), small(24, 32, CV_8UC1, cv::Scalar(20));
  writer.writeFrame(0, {big, big, small});
  const auto seq = Sequence::open(dir.path());
  EXPECT_EQ(seq->image(2, 0).cols, 32);
  EXPECT_TRUE(seq->checkImages().empty());
}

TEST(Sequence, FramesCsvMayListDroppedFrames) {
  TempDir dir;
  test::writeTinySequence(dir.path(), {0, 1, 3});
  test::writeText(dir.file("frames.csv"), "frame,time_ms\n0,0\n1,71\n2,142\n3,213.5\n");
  const auto seq = Sequence::open(dir.path());
  EXPECT_EQ(seq->numFrames(), 3u);
  EXPECT_DOUBLE_EQ(seq->timeMs(3), 213.5);
}

}  // namespace
}  // namespace triact
