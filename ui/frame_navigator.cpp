#include "ui/frame_navigator.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <cmath>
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

constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};
constexpr double kDefaultFrameMs = 71.0;  // the sensor's rate, when a sequence has no times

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

  play_button_ = new QToolButton(this);
  play_button_->setObjectName("playButton");
  play_button_->setCheckable(true);
  play_button_->setText(QString::fromUtf8("\u25B6"));
  play_button_->setToolTip(tr("Play / pause (Space)"));
  speed_box_ = new QComboBox(this);
  speed_box_->setObjectName("speedBox");
  for (double v : kSpeeds) speed_box_->addItem(QString::number(v) + "x", v);
  speed_box_->setCurrentIndex(3);
  speed_box_->setToolTip(tr("Playback speed"));
  timer_ = new QTimer(this);
  timer_->setSingleShot(true);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(play_button_);
  layout->addWidget(speed_box_);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_box_);
  layout->addWidget(label_);

  connect(slider_, &QSlider::valueChanged, this, &FrameNavigator::setIndex);
  connect(play_button_, &QToolButton::toggled, this, &FrameNavigator::setPlaying);
  connect(speed_box_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setSpeed(speed_box_->itemData(i).toDouble()); });
  connect(timer_, &QTimer::timeout, this, [this] {
    if (!playing_) return;
    if (index_ + 1 >= count()) return setPlaying(false);
    setIndex(index_ + 1);
    if (index_ + 1 >= count()) return setPlaying(false);
    scheduleNext();
  });
  connect(spin_box_, qOverload<int>(&QSpinBox::valueChanged), this,
          [this](int frame) { setIndex(nearestIndex(frame)); });
  setFrames({}, {});
}

void FrameNavigator::setSpeed(double speed) {
  int best = 0;
  for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i)
    if (std::abs(std::log(kSpeeds[i] / std::max(speed, 1e-3))) < std::abs(std::log(kSpeeds[best] / std::max(speed, 1e-3))))
      best = i;
  speed_ = kSpeeds[best];
  const QSignalBlocker block(speed_box_);
  speed_box_->setCurrentIndex(best);
}

int FrameNavigator::indexAfterSeconds(double seconds) const {
  if (frames_.empty()) return -1;
  const double target = times_ms_[index_] + 1000.0 * seconds;
  int best = index_;
  for (int i = 0; i < count(); ++i)
    if (std::abs(times_ms_[i] - target) < std::abs(times_ms_[best] - target)) best = i;
  return best;
}

void FrameNavigator::setPlaying(bool playing) {
  playing = playing && count() > 1;
  if (playing && index_ + 1 >= count()) setIndex(0);  // at the end: play from the start
  if (playing != playing_) {
    playing_ = playing;
    emit playingChanged(playing_);
  }
  const QSignalBlocker block(play_button_);
  play_button_->setChecked(playing_);
  play_button_->setText(QString::fromUtf8(playing_ ? "\u23F8" : "\u25B6"));
  if (playing_) scheduleNext();
  else timer_->stop();
}

void FrameNavigator::scheduleNext() {
  // The recorded time to the next frame, scaled; without times, the sensor's rate.
  double ms = kDefaultFrameMs;
  if (index_ + 1 < count() && times_ms_[index_ + 1] > times_ms_[index_]) ms = times_ms_[index_ + 1] - times_ms_[index_];
  timer_->start(std::max(1, static_cast<int>(std::lround(ms / speed_))));
}

void FrameNavigator::setFrames(const std::vector<int>& frames, const std::vector<double>& times_ms) {
  setPlaying(false);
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
  play_button_->setEnabled(count() > 1);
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
