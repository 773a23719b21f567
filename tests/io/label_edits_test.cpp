#include "core/io/label_edits.h"

#include <gtest/gtest.h>

namespace triact {
namespace {

using Segments = std::vector<Segment>;

const Segments kThree = {{0, 9, "screw1"}, {10, 19, "transfer"}, {25, 30, "plug"}};

TEST(LabelEdits, SegmentAtFindsTheCoveringSegment) {
  EXPECT_EQ(segmentAt(kThree, 0), 0);
  EXPECT_EQ(segmentAt(kThree, 10), 1);
  EXPECT_EQ(segmentAt(kThree, 22), -1);
  EXPECT_EQ(segmentAt(kThree, 30), 2);
  EXPECT_EQ(segmentAt(kThree, 31), -1);
}

TEST(LabelEdits, PaintCutsWhatLiesUnderTheNewSegment) {
  // Into the middle of one segment: it is split around the new one.
  EXPECT_EQ(paintLabels(kThree, 3, 5, "clean"),
            (Segments{{0, 2, "screw1"}, {3, 5, "clean"}, {6, 9, "screw1"}, {10, 19, "transfer"}, {25, 30, "plug"}}));
  // Across two segments and the gap between them.
  EXPECT_EQ(paintLabels(kThree, 15, 27, "unknown"),
            (Segments{{0, 9, "screw1"}, {10, 14, "transfer"}, {15, 27, "unknown"}, {28, 30, "plug"}}));
  // Into a gap, and after the end.
  EXPECT_EQ(paintLabels(kThree, 21, 23, "clean")[2], (Segment{21, 23, "clean"}));
  EXPECT_EQ(paintLabels(kThree, 40, 41, "clean").back(), (Segment{40, 41, "clean"}));
  // An empty action unlabels.
  EXPECT_EQ(paintLabels(kThree, 5, 12, ""), (Segments{{0, 4, "screw1"}, {13, 19, "transfer"}, {25, 30, "plug"}}));
  // Covering everything.
  EXPECT_EQ(paintLabels(kThree, 0, 30, "clean"), (Segments{{0, 30, "clean"}}));
}

TEST(LabelEdits, MovingASharedBoundaryMovesBothSegments) {
  auto s = moveBoundary(kThree, 0, SegmentSide::kEnd, 12);
  EXPECT_EQ(s[0], (Segment{0, 12, "screw1"}));
  EXPECT_EQ(s[1], (Segment{13, 19, "transfer"}));
  s = moveBoundary(kThree, 1, SegmentSide::kBegin, 4);
  EXPECT_EQ(s[0], (Segment{0, 3, "screw1"}));
  EXPECT_EQ(s[1], (Segment{4, 19, "transfer"}));
  // The neighbour keeps one frame at least.
  s = moveBoundary(kThree, 0, SegmentSide::kEnd, 100);
  EXPECT_EQ(s[0], (Segment{0, 18, "screw1"}));
  EXPECT_EQ(s[1], (Segment{19, 19, "transfer"}));
}

TEST(LabelEdits, ABoundaryNextToAGapStopsAtTheNeighbour) {
  auto s = moveBoundary(kThree, 1, SegmentSide::kEnd, 28);
  EXPECT_EQ(s[1], (Segment{10, 24, "transfer"}));
  EXPECT_EQ(s[2], (Segment{25, 30, "plug"}));
  s = moveBoundary(kThree, 2, SegmentSide::kBegin, 21);
  EXPECT_EQ(s[2], (Segment{21, 30, "plug"}));
  EXPECT_EQ(s[1], (Segment{10, 19, "transfer"}));
  // A segment keeps one frame at least, and frames stay >= 0.
  EXPECT_EQ(moveBoundary(kThree, 2, SegmentSide::kBegin, 40)[2], (Segment{30, 30, "plug"}));
  EXPECT_EQ(moveBoundary(kThree, 0, SegmentSide::kBegin, -5)[0], (Segment{0, 9, "screw1"}));
  EXPECT_EQ(moveBoundary(kThree, 2, SegmentSide::kEnd, 99)[2], (Segment{25, 99, "plug"}));
  EXPECT_EQ(moveBoundary(kThree, 7, SegmentSide::kEnd, 99), kThree);
}

TEST(LabelEdits, SplitMergeRelabelAndErase) {
  EXPECT_EQ(splitSegment(kThree, 1, 15),
            (Segments{{0, 9, "screw1"}, {10, 14, "transfer"}, {15, 19, "transfer"}, {25, 30, "plug"}}));
  EXPECT_EQ(splitSegment(kThree, 1, 10), kThree);  // nothing before the split
  EXPECT_EQ(splitSegment(kThree, 1, 20), kThree);  // outside
  EXPECT_EQ(mergeWithNext(kThree, 1), (Segments{{0, 9, "screw1"}, {10, 30, "transfer"}}));
  EXPECT_EQ(mergeWithNext(kThree, 2), kThree);
  EXPECT_EQ(setSegmentAction(kThree, 2, "clean")[2], (Segment{25, 30, "clean"}));
  EXPECT_EQ(eraseSegment(kThree, 0), (Segments{{10, 19, "transfer"}, {25, 30, "plug"}}));
  // Edges: where a segment begins, or the frame after it ends (10 is both).
  EXPECT_EQ(segmentEdges(kThree), (std::vector<int>{0, 10, 20, 25, 31}));
  EXPECT_EQ(segmentEdge(kThree[1], SegmentSide::kBegin), 10);
  EXPECT_EQ(segmentEdge(kThree[1], SegmentSide::kEnd), 20);
}

TEST(LabelEdits, LiveLabellingFollowsTheFramesAndEndsTheOpenSegment) {
  LiveLabeller live;
  Segments s;
  s = live.press(s, "screw1", 2);
  EXPECT_EQ(s, (Segments{{2, 2, "screw1"}}));
  for (int f = 3; f <= 8; ++f) s = live.advance(s, f);
  EXPECT_EQ(s, (Segments{{2, 8, "screw1"}}));
  s = live.press(s, "transfer", 9);  // ends screw1 at 8, starts transfer at 9
  s = live.advance(s, 12);
  EXPECT_EQ(s, (Segments{{2, 8, "screw1"}, {9, 12, "transfer"}}));
  s = live.press(s, "clean", 12);  // pressed on the frame a segment began: the new one starts there
  EXPECT_EQ(s, (Segments{{2, 8, "screw1"}, {9, 11, "transfer"}, {12, 12, "clean"}}));
  s = live.finish(s, 14);
  EXPECT_FALSE(live.isOpen());
  EXPECT_EQ(s.back(), (Segment{12, 14, "clean"}));
  EXPECT_EQ(live.advance(s, 20), s);  // nothing open: frames going by change nothing
}

TEST(LabelEdits, LiveLabellingOverwritesOldLabelsAndStopsWhenGoingBack) {
  LiveLabeller live;
  Segments s = {{0, 20, "plug"}};
  s = live.press(s, "clean", 5);
  s = live.advance(s, 10);
  EXPECT_EQ(s, (Segments{{0, 4, "plug"}, {5, 10, "clean"}, {11, 20, "plug"}}));
  s = live.advance(s, 3);  // jumped back before the open segment: it ends where it was
  EXPECT_FALSE(live.isOpen());
  EXPECT_EQ(s, (Segments{{0, 4, "plug"}, {5, 10, "clean"}, {11, 20, "plug"}}));
}

}  // namespace
}  // namespace triact
