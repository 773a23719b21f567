#include "core/io/label_edits.h"

#include <algorithm>

namespace triact {

namespace {

bool validIndex(const std::vector<Segment>& segments, int index) {
  return index >= 0 && index < static_cast<int>(segments.size());
}

}  // namespace

int segmentAt(const std::vector<Segment>& segments, int frame) {
  auto it = std::upper_bound(segments.begin(), segments.end(), frame,
                             [](int f, const Segment& s) { return f < s.begin_frame; });
  if (it == segments.begin()) return -1;
  --it;
  return frame <= it->end_frame ? static_cast<int>(it - segments.begin()) : -1;
}

std::vector<Segment> paintLabels(const std::vector<Segment>& segments, int begin, int end, const std::string& action) {
  if (begin > end) std::swap(begin, end);
  begin = std::max(begin, 0);
  if (end < 0) return segments;
  std::vector<Segment> out;
  out.reserve(segments.size() + 2);
  bool placed = false;
  auto place = [&] {
    if (!placed && !action.empty()) out.push_back({begin, end, action});
    placed = true;
  };
  for (const auto& s : segments) {
    if (s.end_frame < begin) {
      out.push_back(s);
      continue;
    }
    if (s.begin_frame > end) {
      place();
      out.push_back(s);
      continue;
    }
    // s overlaps the range: keep what lies outside it.
    if (s.begin_frame < begin) out.push_back({s.begin_frame, begin - 1, s.action});
    place();
    if (s.end_frame > end) out.push_back({end + 1, s.end_frame, s.action});
  }
  place();
  return out;
}

std::vector<Segment> moveBoundary(const std::vector<Segment>& segments, int index, SegmentSide side, int frame) {
  if (!validIndex(segments, index)) return segments;
  std::vector<Segment> out = segments;
  Segment& s = out[index];
  if (side == SegmentSide::kBegin) {
    Segment* prev = index > 0 ? &out[index - 1] : nullptr;
    const bool shared = prev && prev->end_frame + 1 == s.begin_frame;
    const int lo = prev ? (shared ? prev->begin_frame + 1 : prev->end_frame + 1) : 0;
    s.begin_frame = std::clamp(frame, lo, s.end_frame);
    if (shared) prev->end_frame = s.begin_frame - 1;
  } else {
    Segment* next = index + 1 < static_cast<int>(out.size()) ? &out[index + 1] : nullptr;
    const bool shared = next && s.end_frame + 1 == next->begin_frame;
    if (next) {
      const int hi = shared ? next->end_frame - 1 : next->begin_frame - 1;
      s.end_frame = std::clamp(frame, s.begin_frame, hi);
    } else {
      s.end_frame = std::max(frame, s.begin_frame);
    }
    if (shared) next->begin_frame = s.end_frame + 1;
  }
  return out;
}

std::vector<Segment> splitSegment(const std::vector<Segment>& segments, int index, int frame) {
  if (!validIndex(segments, index)) return segments;
  const Segment s = segments[index];
  if (frame <= s.begin_frame || frame > s.end_frame) return segments;
  std::vector<Segment> out = segments;
  out[index].end_frame = frame - 1;
  out.insert(out.begin() + index + 1, Segment{frame, s.end_frame, s.action});
  return out;
}

std::vector<Segment> mergeWithNext(const std::vector<Segment>& segments, int index) {
  if (!validIndex(segments, index) || !validIndex(segments, index + 1)) return segments;
  std::vector<Segment> out = segments;
  out[index].end_frame = out[index + 1].end_frame;
  out.erase(out.begin() + index + 1);
  return out;
}

std::vector<Segment> setSegmentAction(const std::vector<Segment>& segments, int index, const std::string& action) {
  if (!validIndex(segments, index) || action.empty()) return segments;
  std::vector<Segment> out = segments;
  out[index].action = action;
  return out;
}

std::vector<Segment> eraseSegment(const std::vector<Segment>& segments, int index) {
  if (!validIndex(segments, index)) return segments;
  std::vector<Segment> out = segments;
  out.erase(out.begin() + index);
  return out;
}

std::vector<int> segmentEdges(const std::vector<Segment>& segments) {
  std::vector<int> frames;
  frames.reserve(2 * segments.size());
  for (const auto& s : segments) {
    frames.push_back(segmentEdge(s, SegmentSide::kBegin));
    frames.push_back(segmentEdge(s, SegmentSide::kEnd));
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<Segment> LiveLabeller::press(const std::vector<Segment>& segments, const std::string& action, int frame) {
  std::vector<Segment> out = segments;
  if (open_ && frame > begin_) out = paintLabels(out, begin_, frame - 1, action_);
  // Pressed again on the open segment's first frame: the new action replaces it.
  open_ = true;
  action_ = action;
  begin_ = end_ = frame;
  return paintLabels(out, frame, frame, action);
}

std::vector<Segment> LiveLabeller::advance(const std::vector<Segment>& segments, int frame) {
  if (!open_) return segments;
  if (frame < begin_) {
    open_ = false;
    return segments;
  }
  if (frame <= end_) return segments;
  end_ = frame;
  return paintLabels(segments, begin_, end_, action_);
}

std::vector<Segment> LiveLabeller::finish(const std::vector<Segment>& segments, int frame) {
  if (!open_) return segments;
  std::vector<Segment> out = frame >= begin_ ? paintLabels(segments, begin_, std::max(frame, end_), action_) : segments;
  open_ = false;
  return out;
}

}  // namespace triact
