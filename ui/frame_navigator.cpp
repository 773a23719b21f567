#include "ui/frame_navigator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <algorithm>
#include <functional>
#include <utility>

#include "core/util/strings.h"

namespace triact {
namespace {

// A spin box of frame numbers whose arrows (and Up/Down, PageUp/PageDown) step over frame
// indices, so they never land in a gap of dropped frames.
class FrameSpinBox : public QSpinBox {
 public:
  FrameSpinBox(std::function<void(int)> step_indices, QWidget* parent)
      : QSpinBox(parent), step_indices_(std::move(step_indices)) {}

  void stepBy(int steps) override { step_indices_(steps); }

 protected:
  StepEnabled stepEnabled() const override {
    if (!isEnabled()) return StepNone;
    StepEnabled enabled = StepNone;
    if (value() > minimum()) enabled |= StepDownEnabled;
    if (value() < maximum()) enabled |= StepUpEnabled;
    return enabled;
  }

 private:
  std::function<void(int)> step_indices_;
};

}  // namespace

FrameNavigator::FrameNavigator(QWidget* parent) : QWidget(parent) {
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("frameSlider");
  slider_->setPageStep(10);
  spin_box_ = new FrameSpinBox([this](int steps) { step(steps); }, this);
  spin_box_->setObjectName("frameSpinBox");
  // Without this, typing "123" would jump to frames 1 and 12 on the way.
  spin_box_->setKeyboardTracking(false);
  spin_box_->setAccelerated(true);
  label_ = new QLabel(this);
  label_->setObjectName("frameLabel");
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance("frame 000000   00000.000 s   00000 / 00000"));

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_box_);
  layout->addWidget(label_);

  connect(slider_, &QSlider::valueChanged, this, &FrameNavigator::setIndex);
  connect(spin_box_, qOverload<int>(&QSpinBox::valueChanged), this,
          [this](int frame) { setIndex(nearestIndex(frame)); });
  setFrames({}, {});
}

void FrameNavigator::setFrames(const std::vector<int>& frames, const std::vector<double>& times_ms) {
  frames_ = frames;
  times_ms_ = times_ms;
  times_ms_.resize(frames_.size(), 0.0);
  index_ = frames_.empty() ? -1 : 0;
  syncWidgets();
}

int FrameNavigator::nearestIndex(int frame) const {
  if (frames_.empty()) return -1;
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), frame);
  if (it == frames_.begin()) return 0;
  if (it == frames_.end()) return count() - 1;
  const int after = static_cast<int>(it - frames_.begin());
  return (*it - frame < frame - *(it - 1)) ? after : after - 1;
}

void FrameNavigator::setIndex(int index) {
  if (frames_.empty()) return;
  index = std::clamp(index, 0, count() - 1);
  if (index == index_) {
    syncWidgets();  // e.g. a typed dropped frame that snapped back to the current one
    return;
  }
  index_ = index;
  syncWidgets();
  emit indexChanged(index_);
}

void FrameNavigator::syncWidgets() {
  // The widgets are set here from index_, so their own change signals must not echo back.
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_spin_box(spin_box_);
  const bool any = !frames_.empty();
  slider_->setEnabled(any);
  spin_box_->setEnabled(any);
  if (!any) {
    slider_->setRange(0, 0);
    spin_box_->setRange(0, 0);
    label_->setText(tr("no frames"));
    return;
  }
  slider_->setRange(0, count() - 1);
  slider_->setValue(index_);
  spin_box_->setRange(frames_.front(), frames_.back());
  spin_box_->setValue(frames_[index_]);
  label_->setText(tr("frame %1   %2 s   %3 / %4")
                      .arg(QString::fromStdString(frameFileStem(frames_[index_])))
                      .arg(times_ms_[index_] / 1000.0, 0, 'f', 3)
                      .arg(index_ + 1)
                      .arg(count()));
}

}  // namespace triact
