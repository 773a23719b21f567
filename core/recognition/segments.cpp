#include "core/recognition/segments.h"

namespace triact {

std::vector<Segment> segmentsFromFrames(const std::vector<RecognitionFrame>& frames, int min_frames) {
  std::vector<Segment> runs;
  for (const auto& f : frames) {
    if (!runs.empty() && runs.back().action == f.action) {
      runs.back().end_frame = f.frame;
    } else {
      if (!runs.empty()) runs.back().end_frame = f.frame - 1;  // a run lasts until the next one starts
      runs.push_back({f.frame, f.frame, f.action});
    }
  }
  std::vector<Segment> out;
  for (const auto& r : runs) {
    const bool short_run = r.end_frame - r.begin_frame + 1 < min_frames;
    if (!out.empty() && (short_run || out.back().action == r.action)) {
      out.back().end_frame = r.end_frame;
    } else {
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace triact
