// EventList: one line per event, the event after or before a frame, a click asks for the
// event's frame.

#include "ui/event_list.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

namespace triact {
namespace {

std::vector<TrackingEvent> someEvents() {
  return {{4, TrackingEventKind::kJump, "hand jumped 90 mm since frame 3"},
          {4, TrackingEventKind::kReinit, "hand re-initialised on track 2"},
          {9, TrackingEventKind::kHandError, "hand error above 100 mm for 2 frames (max 130 mm)"},
          {15, TrackingEventKind::kTrackBorn, "track 3 born 40 mm from the hand"}};
}

TEST(EventListTest, ShowsALinePerEventWithItsFrame) {
  EventList list;
  list.setEvents(someEvents());
  ASSERT_EQ(list.count(), 4);
  EXPECT_TRUE(list.item(2)->text().contains("9")) << list.item(2)->text().toStdString();
  EXPECT_TRUE(list.item(2)->text().contains("hand error above 100 mm")) << list.item(2)->text().toStdString();
  EXPECT_EQ(list.item(3)->toolTip(), "track born: track 3 born 40 mm from the hand");  // the whole line
  list.clearEvents();
  EXPECT_EQ(list.count(), 0);
  EXPECT_TRUE(list.events().empty());
}

TEST(EventListTest, FindsTheEventAfterAndBeforeAFrame) {
  EventList list;
  EXPECT_EQ(list.nextEvent(0), -1);
  EXPECT_EQ(list.previousEvent(100), -1);
  list.setEvents(someEvents());
  EXPECT_EQ(list.nextEvent(0), 0);
  EXPECT_EQ(list.nextEvent(4), 2);  // strictly after: both events of frame 4 are passed
  EXPECT_EQ(list.nextEvent(14), 3);
  EXPECT_EQ(list.nextEvent(15), -1);
  EXPECT_EQ(list.previousEvent(4), -1);
  EXPECT_EQ(list.previousEvent(9), 1);
  EXPECT_EQ(list.previousEvent(100), 3);
}

TEST(EventListTest, AClickAsksForTheEventsFrame) {
  EventList list;
  list.resize(320, 200);
  list.setEvents(someEvents());
  list.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&list));
  QSignalSpy clicked(&list, &EventList::frameClicked);
  QTest::mouseClick(list.viewport(), Qt::LeftButton, Qt::NoModifier, list.visualItemRect(list.item(2)).center());
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 9);
  // Selecting from the code (N / P) asks for nothing.
  list.selectEvent(3);
  EXPECT_EQ(list.currentRow(), 3);
  EXPECT_EQ(clicked.count(), 1);
}

}  // namespace
}  // namespace triact
