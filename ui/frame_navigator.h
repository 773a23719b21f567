#pragma once
// A slider, a spin box and a label that choose one frame of a sequence and stay in step.
// Frames may have gaps (dropped frames), so the slider moves over frame indices while the
// spin box shows and accepts frame numbers: its arrows step to the next frame that exists,
// and a typed number that was dropped snaps to the nearest frame. The label shows the frame
// number, its time and its index. Play runs through the frames at their recorded times
// (frames.csv), scaled by a speed of 0.1x to 4x, and stops at the last one.

#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace triact {

class FrameNavigator : public QWidget {
  Q_OBJECT

 public:
  explicit FrameNavigator(QWidget* parent = nullptr);

  // `frames` increasing; `times_ms` one per frame. Selects index 0 (or nothing when empty)
  // without emitting indexChanged: a caller that sets frames shows the first frame itself.
  void setFrames(const std::vector<int>& frames, const std::vector<double>& times_ms);
  void clear() { setFrames({}, {}); }

  int count() const { return static_cast<int>(frames_.size()); }
  int index() const { return index_; }  // -1 when there are no frames
  int frame() const { return index_ < 0 ? -1 : frames_[index_]; }
  // Index of the frame nearest to frame number `frame` (the earlier one on a tie).
  int nearestIndex(int frame) const;

  QSlider* slider() const { return slider_; }
  QSpinBox* spinBox() const { return spin_box_; }
  QLabel* label() const { return label_; }
  QToolButton* playButton() const { return play_button_; }
  QComboBox* speedBox() const { return speed_box_; }

  bool isPlaying() const { return playing_; }
  double speed() const { return speed_; }
  // One of the speeds offered (0.1, 0.25, 0.5, 1, 2, 4); others snap to the nearest.
  void setSpeed(double speed);
  // The index whose time is nearest to the current frame's time plus `seconds`.
  int indexAfterSeconds(double seconds) const;

 public slots:
  // Selects `index`, clamped to the frames; emits indexChanged when it changes.
  void setIndex(int index);
  void step(int delta) { setIndex(index_ + delta); }
  void stepSeconds(double seconds) { setIndex(indexAfterSeconds(seconds)); }
  void toFirst() { setIndex(0); }
  void toLast() { setIndex(count() - 1); }
  // Plays from the current frame (from the first when at the last); stops at the end.
  void setPlaying(bool playing);
  void togglePlaying() { setPlaying(!playing_); }

 signals:
  void indexChanged(int index);
  void playingChanged(bool playing);

 private:
  void syncWidgets();
  void scheduleNext();

  std::vector<int> frames_;
  std::vector<double> times_ms_;
  int index_ = -1;
  QSlider* slider_;
  QSpinBox* spin_box_;
  QLabel* label_;
  QToolButton* play_button_;
  QComboBox* speed_box_;
  QTimer* timer_;
  bool playing_ = false;
  double speed_ = 1.0;
};

}  // namespace triact
