#include "core/io/labels.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;

std::vector<Segment> readText(const TempDir& dir, const std::string& body) {
  test::writeText(dir.file("labels.csv"), "begin_frame,end_frame,action\n" + body);
  return readLabels(dir.file("labels.csv"), Task::defaultTask());
}

TEST(Labels, ReadsSegmentsAndComments) {
  TempDir dir;
  const auto s = readText(dir, "# by hand\n0,9,screw1\n10,13,transfer\n20,25,unknown\n");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1], (Segment{10, 13, "transfer"}));
  EXPECT_EQ(labelAt(s, 9), "screw1");
  EXPECT_EQ(labelAt(s, 13), "transfer");
  EXPECT_EQ(labelAt(s, 15), "");  // unlabelled
  EXPECT_EQ(labelAt(s, 26), "");
}

TEST(Labels, OverlapOrderAndNamesAreChecked) {
  TempDir dir;
  EXPECT_ERROR_WITH(readText(dir, "0,9,screw1\n9,12,clean\n"), "labels.csv:3:", "overlaps the segment 0-9");
  EXPECT_ERROR_WITH(readText(dir, "10,19,screw1\n0,5,clean\n"), "labels.csv:3:", "not sorted");
  EXPECT_ERROR_WITH(readText(dir, "0,9,hammer\n"), "labels.csv:2:", "unknown action 'hammer'", "screw1");
  EXPECT_ERROR_WITH(readText(dir, "5,4,plug\n"), "labels.csv:2:", "before begin_frame");
  EXPECT_ERROR_WITH(readText(dir, "a,4,plug\n"), "labels.csv:2:", "begin_frame 'a' is not an integer");
  EXPECT_ERROR_WITH(readText(dir, "0,4\n"), "labels.csv:2:", "expected 3 fields");
}

TEST(Labels, WriteIsAtomicWithBackup) {
  TempDir dir;
  const std::vector<Segment> first{{0, 4, "plug"}}, second{{0, 2, "plug"}, {3, 7, "clean"}};
  writeLabels(dir.file("labels.csv"), first, true);
  writeLabels(dir.file("labels.csv"), second, true);
  EXPECT_EQ(readLabels(dir.file("labels.csv"), Task::defaultTask()), second);
  EXPECT_EQ(readLabels(dir.file("labels.csv.bak"), Task::defaultTask()), first);
  EXPECT_ERROR_WITH(checkLabels({{0, 4, "plug"}, {4, 5, "clean"}}, Task::defaultTask(), "edit"), "edit: segment 2",
                    "overlaps");
}

TEST(Labels, SegmentsUpToAFrameAreCutThereAndLaterOnesDropped) {
  const std::vector<Segment> labels = {{0, 9, "transfer"}, {10, 30, "screw1"}, {31, 40, "transfer"}};
  EXPECT_EQ(segmentsUpTo(labels, 40), labels);
  EXPECT_EQ(segmentsUpTo(labels, 20), (std::vector<Segment>{{0, 9, "transfer"}, {10, 20, "screw1"}}));
  EXPECT_EQ(segmentsUpTo(labels, 10), (std::vector<Segment>{{0, 9, "transfer"}, {10, 10, "screw1"}}));
  EXPECT_TRUE(segmentsUpTo(labels, -1).empty());
}

}  // namespace
}  // namespace triact
