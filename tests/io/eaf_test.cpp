#include "core/io/eaf.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;

// 14 fps with frame 5 dropped and times that are not whole milliseconds.
FrameClock clock14() {
  std::vector<int> frames;
  std::vector<double> times;
  for (int f = 0; f < 40; ++f) {
    if (f == 5) continue;
    frames.push_back(f);
    times.push_back(f * 1000.0 / 14.0);
  }
  return FrameClock(frames, times);
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FrameClock, MapsFramesToTimesAndBack) {
  const auto clock = clock14();
  EXPECT_NEAR(clock.timeOf(3), 214.2857, 1e-3);
  EXPECT_NEAR(clock.timeOf(5), 357.1429, 1e-3);  // dropped: interpolated
  EXPECT_NEAR(clock.timeOf(40), 2857.1429, 1e-3);  // after the last: one period on
  for (int f = 0; f <= 45; ++f) EXPECT_EQ(clock.frameAt(std::round(clock.timeOf(f))), f) << f;
  EXPECT_EQ(clock.frameAt(-500), 0);
  EXPECT_ERROR_WITH(FrameClock({2, 1}, {0, 1}), "increase");
}

TEST(Eaf, ExportAndImportGiveBackTheSameTiers) {
  TempDir dir;
  const Task task = Task::defaultTask();
  const std::vector<EafTier> tiers = {
      {"labels", {{0, 4, "screw1"}, {5, 11, "transfer"}, {12, 20, "screw2"}, {25, 39, "unknown"}}},
      {"recognised", {{2, 10, "screw1"}, {11, 39, "clean"}}}};
  writeEaf(dir.file("a.eaf"), tiers, clock14(), task, "cam0.mp4");
  const std::string xml = readAll(dir.file("a.eaf"));
  EXPECT_NE(xml.find("TIME_UNITS=\"milliseconds\""), std::string::npos);
  EXPECT_NE(xml.find("TIER_ID=\"recognised\""), std::string::npos);
  EXPECT_NE(xml.find("TIME_VALUE=\"857\""), std::string::npos);  // frame 12 at 857.14 ms
  const auto back = readEaf(dir.file("a.eaf"), clock14(), task);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, "labels");
  EXPECT_EQ(back[0].segments, tiers[0].segments);
  EXPECT_EQ(back[1].segments, tiers[1].segments);
}

TEST(Eaf, ReadsWhatElanWrites) {
  TempDir dir;
  test::writeText(dir.file("elan.eaf"), R"(<?xml version="1.0" encoding="UTF-8"?>
<ANNOTATION_DOCUMENT AUTHOR="" DATE="2026-12-01T10:00:00+01:00" FORMAT="3.0" VERSION="3.0">
    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds"/>
    <TIME_ORDER>
        <TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="0"/>
        <TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="700"/>
        <TIME_SLOT TIME_SLOT_ID="ts3"/>
        <TIME_SLOT TIME_SLOT_ID="ts4" TIME_VALUE="1430"/>
    </TIME_ORDER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="actions">
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2">
                <ANNOTATION_VALUE> plug </ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a2" TIME_SLOT_REF1="ts2" TIME_SLOT_REF2="ts4">
                <ANNOTATION_VALUE>transfer</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
    </TIER>
    <LINGUISTIC_TYPE GRAPHIC_REFERENCES="false" LINGUISTIC_TYPE_ID="default-lt" TIME_ALIGNABLE="true"/>
</ANNOTATION_DOCUMENT>
)");
  const auto tiers = readEaf(dir.file("elan.eaf"), clock14(), Task::defaultTask());
  ASSERT_EQ(tiers.size(), 1u);
  // 700 ms is frame 9.8 -> 10: plug 0-9; 1430 ms is frame 20.02 -> 20: transfer 10-19.
  EXPECT_EQ(tiers[0].segments, (std::vector<Segment>{{0, 9, "plug"}, {10, 19, "transfer"}}));
}

TEST(Eaf, MalformedFilesNameTheFileAndTheLine) {
  TempDir dir;
  const Task task = Task::defaultTask();
  auto eaf = [&](const std::string& slots, const std::string& annotation) {
    test::writeText(dir.file("bad.eaf"),
                    "<?xml version=\"1.0\"?>\n<ANNOTATION_DOCUMENT>\n<TIME_ORDER>\n" + slots +
                        "</TIME_ORDER>\n<TIER TIER_ID=\"t\">\n" + annotation + "</TIER>\n</ANNOTATION_DOCUMENT>\n");
    return readEaf(dir.file("bad.eaf"), clock14(), task);
  };
  const std::string slots = "<TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\"/>\n<TIME_SLOT TIME_SLOT_ID=\"ts2\" TIME_VALUE=\"500\"/>\n";
  auto ann = [](const std::string& r1, const std::string& r2, const std::string& v) {
    return "<ANNOTATION><ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"" + r1 + "\" TIME_SLOT_REF2=\"" + r2 +
           "\"><ANNOTATION_VALUE>" + v + "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>\n";
  };
  EXPECT_NO_THROW(eaf(slots, ann("ts1", "ts2", "clean")));
  EXPECT_ERROR_WITH(eaf(slots, ann("ts1", "ts2", "hammer")), "bad.eaf:8:", "'hammer' is no action", "screw1");
  EXPECT_ERROR_WITH(eaf(slots, ann("ts1", "ts9", "clean")), "bad.eaf:8:", "TIME_SLOT_REF2 'ts9'");
  EXPECT_ERROR_WITH(eaf(slots, ann("ts2", "ts1", "clean")), "bad.eaf:8:", "before it begins");
  EXPECT_ERROR_WITH(eaf(slots, ann("ts1", "ts2", "clean") + ann("ts1", "ts2", "plug")), "bad.eaf:9:", "overlaps");
  EXPECT_ERROR_WITH(eaf("<TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"x\"/>\n", ""), "bad.eaf:4:", "TIME_VALUE 'x'");
  test::writeText(dir.file("bad.eaf"), "<ANNOTATION_DOCUMENT>\n<TIER>\n</ANNOTATION_DOCUMENT>\n");
  EXPECT_ERROR_WITH(readEaf(dir.file("bad.eaf"), clock14(), task), "bad.eaf:", "not well-formed");
  test::writeText(dir.file("bad.eaf"), "<html/>");
  EXPECT_ERROR_WITH(readEaf(dir.file("bad.eaf"), clock14(), task), "bad.eaf", "not an ELAN file");
  EXPECT_ERROR_WITH(readEaf(dir.file("none.eaf"), clock14(), task), "none.eaf", "cannot be read");
}

TEST(Eaf, ExportRejectsInvalidLabels) {
  TempDir dir;
  EXPECT_ERROR_WITH(writeEaf(dir.file("x.eaf"), {{"t", {{0, 5, "hammer"}}}}, clock14(), Task::defaultTask()),
                    "tier 't'", "hammer");
}

}  // namespace
}  // namespace triact
