#pragma once
// The events of a run (core/eval/tracking_events.h) as a list, one line per event by
// frame: the hand's large errors, its re-initialisations and jumps, tracks born or
// deleted near it, and where cam0 did not see the true hand. A line's tooltip holds all of
// it. A click on an event asks to show its frame; nextEvent/previousEvent find the event
// after or before a frame for the window's N / P keys; the current line follows the frame
// shown.

#include <QListWidget>
#include <optional>
#include <vector>

#include "core/eval/tracking_events.h"

namespace triact {

class EventList : public QListWidget {
  Q_OBJECT

 public:
  explicit EventList(QWidget* parent = nullptr);

  // `events` by frame (as trackingEvents returns them).
  void setEvents(const std::vector<TrackingEvent>& events);
  void clearEvents() { setEvents({}); }
  const std::vector<TrackingEvent>& events() const { return events_; }

  // The index of the first event after frame `frame`, or of the last one before it; -1
  // when there is none.
  int nextEvent(int frame) const;
  int previousEvent(int frame) const;
  // Makes event `index` the current line and scrolls to it (emits nothing).
  void selectEvent(int index);
  // The frame shown is `frame`: the current line becomes the last event at or before it (none
  // before the first), unless the current one is of that frame already (clicked, or N / P);
  // and so again whenever setEvents fills the list anew.
  void followFrame(int frame);

 signals:
  // A person clicked (or activated with Enter) an event of frame `frame`.
  void frameClicked(int frame);

 private:
  std::vector<TrackingEvent> events_;
  std::optional<int> shown_frame_;  // the frame followed (followFrame)
};

}  // namespace triact
