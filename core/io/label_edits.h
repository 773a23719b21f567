#pragma once
// Edits of a labels list (labels.csv: sorted, not overlapping, end_frame inclusive) as a
// labelling tool makes them. Each takes the list as it is and returns the edited list, so
// that a caller can keep both for undo; none of them leaves an invalid list behind. Frame
// numbers, not indices: a segment may span dropped frames.

#include <string>
#include <vector>

#include "core/io/labels.h"

namespace triact {

enum class SegmentSide { kBegin, kEnd };

// Index of the segment that covers `frame`, or -1.
int segmentAt(const std::vector<Segment>& segments, int frame);
// Labels frames begin..end (inclusive) with `action`, cutting away what other segments had
// there; an empty `action` unlabels them. A neighbour of the same action that touches the
// range is not joined: every segment the user made stays one.
std::vector<Segment> paintLabels(const std::vector<Segment>& segments, int begin, int end, const std::string& action);
// Moves one side of segment `index` to `frame`, clamped so that the segment keeps at least
// one frame and does not run into a neighbour. A neighbour that touches that side (no
// unlabelled frame between them) shares the boundary and moves with it, keeping one frame
// at least too.
std::vector<Segment> moveBoundary(const std::vector<Segment>& segments, int index, SegmentSide side, int frame);
// Splits segment `index` before `frame` (begin < frame <= end) into two of the same
// action; anything else leaves the list as it is.
std::vector<Segment> splitSegment(const std::vector<Segment>& segments, int index, int frame);
// Joins segment `index` with the next one into one segment of `index`'s action, covering
// any unlabelled frames between them.
std::vector<Segment> mergeWithNext(const std::vector<Segment>& segments, int index);
std::vector<Segment> setSegmentAction(const std::vector<Segment>& segments, int index, const std::string& action);
std::vector<Segment> eraseSegment(const std::vector<Segment>& segments, int index);
// The edge of a segment's side, as a frame: its begin frame, or the frame after its end (so
// that touching segments share one edge).
inline int segmentEdge(const Segment& s, SegmentSide side) {
  return side == SegmentSide::kBegin ? s.begin_frame : s.end_frame + 1;
}
// Every segment's edges, sorted, each once: where "jump to the previous/next boundary" goes.
std::vector<int> segmentEdges(const std::vector<Segment>& segments);

// Labelling with a key per action while the frames go by, as in ELAN's segmentation mode:
// press() starts a segment of an action at the current frame and ends the open one before
// it; advance() stretches the open segment to the current frame as playback or stepping
// moves forward; finish() ends it at the current frame. Moving backwards before the open
// segment's begin ends it where it was. What was labelled under the new segment is
// overwritten.
class LiveLabeller {
 public:
  std::vector<Segment> press(const std::vector<Segment>& segments, const std::string& action, int frame);
  std::vector<Segment> advance(const std::vector<Segment>& segments, int frame);
  std::vector<Segment> finish(const std::vector<Segment>& segments, int frame);
  bool isOpen() const { return open_; }
  const std::string& openAction() const { return action_; }
  int openBegin() const { return begin_; }
  void cancel() { open_ = false; }

 private:
  bool open_ = false;
  std::string action_;
  int begin_ = 0;
  int end_ = 0;
};

}  // namespace triact
