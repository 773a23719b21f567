#include "ui/event_list.h"

#include <QListWidgetItem>
#include <QSignalBlocker>
#include <algorithm>

namespace triact {

EventList::EventList(QWidget* parent) : QListWidget(parent) {
  setSelectionMode(QAbstractItemView::SingleSelection);
  setUniformItemSizes(true);
  // Its height is the plot's beside it; its own wish for 200 px would push the views up.
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Ignored);
  setFixedWidth(320);
  setToolTip(tr("Events of the run: click one to show its frame; N / P: next / previous event"));
  auto emitFrame = [this](QListWidgetItem* item) {
    const int row = this->row(item);
    if (row >= 0 && row < static_cast<int>(events_.size())) emit frameClicked(events_[row].frame);
  };
  connect(this, &QListWidget::itemClicked, this, emitFrame);
  connect(this, &QListWidget::itemActivated, this, emitFrame);
}

void EventList::setEvents(const std::vector<TrackingEvent>& events) {
  events_ = events;
  const QSignalBlocker blocker(this);
  clear();
  for (const TrackingEvent& e : events_) {
    auto* item = new QListWidgetItem(tr("%1  %2").arg(e.frame, 5).arg(QString::fromStdString(e.text)));
    // The whole line, as a narrow list cuts it short.
    item->setToolTip(QString::fromStdString(trackingEventKindName(e.kind) + ": " + e.text));
    addItem(item);
  }
  if (shown_frame_) followFrame(*shown_frame_);
}

int EventList::nextEvent(int frame) const {
  auto it = std::upper_bound(events_.begin(), events_.end(), frame,
                             [](int f, const TrackingEvent& e) { return f < e.frame; });
  return it == events_.end() ? -1 : static_cast<int>(it - events_.begin());
}

int EventList::previousEvent(int frame) const {
  auto it = std::lower_bound(events_.begin(), events_.end(), frame,
                             [](const TrackingEvent& e, int f) { return e.frame < f; });
  return it == events_.begin() ? -1 : static_cast<int>(it - events_.begin()) - 1;
}

void EventList::selectEvent(int index) {
  if (index < 0 || index >= count()) return;
  const QSignalBlocker blocker(this);
  setCurrentRow(index);
  scrollToItem(item(index));
}

void EventList::followFrame(int frame) {
  shown_frame_ = frame;
  const int current = currentRow();
  if (current >= 0 && current < static_cast<int>(events_.size()) && events_[current].frame == frame) return;
  const int index = previousEvent(frame + 1);  // the last at or before it
  if (index >= 0) {
    selectEvent(index);
  } else {
    const QSignalBlocker blocker(this);
    setCurrentRow(-1);
  }
}

}  // namespace triact
